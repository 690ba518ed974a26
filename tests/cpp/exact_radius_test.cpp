// The exact replacement of sqrt(r2) < R by r2 < t(R).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "exact_radius.hpp"

namespace {

using bgrid::detail::sqrt_threshold;

void expect_threshold_property(double R) {
  const double t = sqrt_threshold(R);
  EXPECT_GE(std::sqrt(t), R) << R;
  if (t > 0.0) {
    EXPECT_LT(std::sqrt(std::nextafter(t, 0.0)), R) << R;
  }
  // Around t and around R*R, both tests agree.
  for (double c : {t, R * R}) {
    double r2 = c;
    for (int s = 0; s < 8 && r2 > 0.0; ++s) r2 = std::nextafter(r2, 0.0);
    for (int s = 0; s < 17; ++s, r2 = std::nextafter(r2, 1e308))
      EXPECT_EQ(std::sqrt(r2) < R, r2 < t) << "R = " << R << ", r2 = " << r2;
  }
}

TEST(ExactRadius, ThresholdIsTheSmallestSquareWithSqrtAtLeastR) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1070, 1020);
  for (int k = 0; k < 20000; ++k)
    expect_threshold_property(std::ldexp(mantissa(rng), exponent(rng)));
  for (double R : {2.0, 3.0, 5e-5, 0.03, 0.045, 7.5e-5, 4.94e-324, 1e-160, 1.3407807929942596e154,
                   1.35e154, 1e300, std::numeric_limits<double>::max()})
    expect_threshold_property(R);
}

TEST(ExactRadius, DegenerateRadii) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sqrt_threshold(kInf), kInf);
  EXPECT_EQ(sqrt_threshold(0.0), 0.0);
  EXPECT_EQ(sqrt_threshold(-1.0), 0.0);
  EXPECT_EQ(sqrt_threshold(std::numeric_limits<double>::quiet_NaN()), 0.0);
  // With R = Inf every finite r2 passes and r2 = Inf does not, as with sqrt.
  EXPECT_TRUE(1e308 < sqrt_threshold(kInf));
  EXPECT_FALSE(kInf < sqrt_threshold(kInf));
}

}  // namespace
