// Properties of the C++ kernels that hold whatever the Fortran says: dispatch, support, r = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bgrid/kernel.hpp"

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <int Dim, bgrid::KernelType Kind>
void expect_dispatch_matches_template(double r, double h) {
  const double dx[3] = {0.6 * r, -0.8 * r, 0.0};
  double w1, w2, g1[3], g2[3];
  using K = bgrid::LiuKernel<Dim, Kind>;
  K::evaluate(r, dx, K::factors(h), w1, g1);
  ASSERT_TRUE(bgrid::kernel(Dim, static_cast<int>(Kind), r, dx, h, &w2, g2));
  EXPECT_TRUE(same_bits(w1, w2));
  for (int d = 0; d < Dim; ++d) EXPECT_TRUE(same_bits(g1[d], g2[d]));
}

TEST(Kernel, RuntimeDispatchMatchesTheTemplates) {
  for (double r : {0.0, 0.3, 1.0, 1.7, 2.5}) {
    expect_dispatch_matches_template<1, bgrid::KernelType::kCubicSpline>(r, 1.1);
    expect_dispatch_matches_template<2, bgrid::KernelType::kGaussian>(r, 1.1);
    expect_dispatch_matches_template<3, bgrid::KernelType::kQuinticSpline>(r, 1.1);
  }
}

TEST(Kernel, RejectsBadDimensionOrKernel) {
  const double dx[3] = {0.1, 0.1, 0.1};
  double w = 5.0, g[3] = {5.0, 5.0, 5.0};
  EXPECT_FALSE(bgrid::kernel(0, 1, 0.1, dx, 1.0, &w, g));
  EXPECT_FALSE(bgrid::kernel(4, 1, 0.1, dx, 1.0, &w, g));
  EXPECT_FALSE(bgrid::kernel(2, 0, 0.1, dx, 1.0, &w, g));
  EXPECT_FALSE(bgrid::kernel(2, 4, 0.1, dx, 1.0, &w, g));
  EXPECT_EQ(w, 5.0);
}

// Outside the support the Fortran leaves its 0.e0: +0, never -0.
TEST(Kernel, PositiveZeroOutsideTheSupport) {
  const double dx[3] = {-3.5, -0.1, -0.2};
  for (int dim = 1; dim <= 3; ++dim) {
    for (int skf = 1; skf <= 3; ++skf) {
      const double r = (skf == 1 ? 2.0 : 3.0) * 1.0001;
      double w, g[3];
      ASSERT_TRUE(bgrid::kernel(dim, skf, r, dx, 1.0, &w, g));
      EXPECT_TRUE(same_bits(w, 0.0));
      for (int d = 0; d < dim; ++d) EXPECT_TRUE(same_bits(g[d], 0.0));
    }
  }
}

TEST(Kernel, FiniteAtZeroDistance) {
  const double dx[3] = {0.0, 0.0, 0.0};
  for (int dim = 1; dim <= 3; ++dim) {
    for (int skf = 1; skf <= 3; ++skf) {
      double w, g[3];
      ASSERT_TRUE(bgrid::kernel(dim, skf, 0.0, dx, 0.7, &w, g));
      EXPECT_TRUE(std::isfinite(w));
      EXPECT_GT(w, 0.0);
      for (int d = 0; d < dim; ++d) EXPECT_EQ(g[d], 0.0);
    }
  }
}

TEST(Kernel, SupportScaleIsTheLegacyScaleK) {
  EXPECT_EQ(bgrid::support_scale(bgrid::KernelType::kCubicSpline), 2);
  EXPECT_EQ(bgrid::support_scale(bgrid::KernelType::kGaussian), 3);
  EXPECT_EQ(bgrid::support_scale(bgrid::KernelType::kQuinticSpline), 3);
}

// The cubic spline in 1-D integrates to 1 (a sanity check of the normalisation constants).
TEST(Kernel, CubicSplineIsNormalisedIn1D) {
  double sum = 0.0;
  const int steps = 200000;
  const double h = 0.5, dxs = 4.0 * h / steps;
  for (int k = 0; k < steps; ++k) {
    const double x = -2.0 * h + (k + 0.5) * dxs;
    double w, g;
    bgrid::kernel(1, 1, std::fabs(x), &x, h, &w, &g);
    sum += w * dxs;
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

}  // namespace
