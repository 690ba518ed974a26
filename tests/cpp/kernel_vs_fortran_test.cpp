// The C++ kernel against the legacy Fortran kernel(r, dx, hsml, w, dwdx), bit for bit, over the
// whole q range: the scalar kernel directly, and the finder's own (vector) kernels through the
// pair lists it returns, on every instruction set of its hot loop. Built once per (dim, skf), with
// BGRID_TEST_DIM and BGRID_TEST_SKF and the Fortran routine compiled from legacy_sph/src/kernel.f
// with a matching param.inc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bgrid/kernel.hpp"
#include "simd_isa.hpp"
#include "support/pair_list.hpp"

extern "C" void legacy_kernel(const double* r, const double* dx, const double* hsml, double* w,
                              double* dwdx);

namespace {

constexpr int kDim = BGRID_TEST_DIM;
constexpr int kSkf = BGRID_TEST_SKF;
constexpr int kScale = kSkf == 1 ? 2 : 3;

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Compares one evaluation; returns false (after reporting) on the first mismatch.
bool compare(double r, const double* dx, double h) {
  double wf = -1.0, wc = -1.0;
  double gf[3] = {-1.0, -1.0, -1.0}, gc[3] = {-1.0, -1.0, -1.0};
  legacy_kernel(&r, dx, &h, &wf, gf);
  EXPECT_TRUE(bgrid::kernel(kDim, kSkf, r, dx, h, &wc, gc));
  bool same = same_bits(wf, wc);
  for (int d = 0; d < kDim; ++d) same = same && same_bits(gf[d], gc[d]);
  if (!same) {
    std::string msg = "r = " + hex(r) + ", h = " + hex(h) + ", q = " + std::to_string(r / h) +
                      ": w " + hex(wc) + " (Fortran " + hex(wf) + ")";
    for (int d = 0; d < kDim; ++d)
      msg +=
          ", dwdx(" + std::to_string(d + 1) + ") " + hex(gc[d]) + " (Fortran " + hex(gf[d]) + ")";
    ADD_FAILURE() << msg;
  }
  return same;
}

// A separation of length about r in a random direction (any dx is a valid kernel input).
void random_dx(std::mt19937_64& rng, double r, double* dx) {
  std::normal_distribution<double> n(0.0, 1.0);
  double v[3], len2 = 0.0;
  for (int d = 0; d < kDim; ++d) {
    v[d] = n(rng);
    len2 += v[d] * v[d];
  }
  const double len = std::sqrt(len2);
  for (int d = 0; d < kDim; ++d) dx[d] = r * (v[d] / len);
}

// Smoothing lengths: powers of two (so that r = q*h is exact), the legacy single-precision
// literals, and arbitrary values.
const std::vector<double> kH = {1.0,    0.5, 0x1p-10, 0.015f,  0.0075f, 2.5000001187436283e-05,
                                2.5e-5, 3.7, 1e-3,    123.456, 1e-200,  1e200};

TEST(KernelVsFortran, DenseSweepOverTheWholeSupport) {
  std::mt19937_64 rng(2024);
  const int steps = 20000;
  for (double h : kH) {
    for (int k = 0; k <= steps; ++k) {
      const double q = (kScale + 0.5) * k / steps;
      const double r = q * h;
      double dx[3];
      random_dx(rng, r, dx);
      if (!compare(r, dx, h)) return;
    }
  }
}

TEST(KernelVsFortran, RandomDistancesAndSeparations) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> uq(0.0, kScale * 1.1);
  std::uniform_real_distribution<double> uh(-8.0, 8.0);
  for (int k = 0; k < 200000; ++k) {
    const double h = std::pow(10.0, uh(rng));
    const double r = uq(rng) * h;
    double dx[3];
    random_dx(rng, r * (1.0 + 0.01 * (uq(rng) - 1.0)), dx);
    if (!compare(r, dx, h)) return;
  }
}

// q = 0, 1, 2, 3 and the neighbouring doubles, where the branches switch.
TEST(KernelVsFortran, BranchBoundariesAndTheirNeighbours) {
  std::mt19937_64 rng(5);
  for (double h : kH) {
    for (int b = 0; b <= 3; ++b) {
      double r = b * h;
      for (int s = 0; s < 16; ++s) r = std::nextafter(r, 0.0);
      for (int s = 0; s <= 32; ++s, r = std::nextafter(r, 1e308)) {
        double dx[3];
        random_dx(rng, r, dx);
        if (!compare(r, dx, h)) return;
      }
    }
  }
}

TEST(KernelVsFortran, ZeroDistanceAndSpecialValues) {
  const double zero[3] = {0.0, 0.0, 0.0};
  const double neg_zero[3] = {-0.0, -0.0, -0.0};
  const double some[3] = {0.3, -0.4, 0.5};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (double h : kH) {
    compare(0.0, zero, h);
    compare(0.0, neg_zero, h);
    compare(-0.0, zero, h);
    compare(-h, some, h);
    compare(kInf, some, h);
    compare(kNaN, some, h);
    compare(100.0 * h, some, h);
  }
}

// The kernels the finder evaluates in its hot loop (vectors of 4 or 8 pairs, per instruction
// set), against the Fortran: isolated two-particle clusters, 10 supports apart, whose separations
// sweep q over the whole support in random directions. Each pair's w and dwdx must be the
// Fortran's kernel(r, dx, hbar) with dx = x_i - x_j, r = sqrt(sum dx**2) and hbar as direct_find
// forms them, for one h and for per-particle h.
void expect_finder_matches_fortran(const bgrid_test::PointSet& s, const std::string& what) {
  const int best = static_cast<int>(bgrid::detail::detected_isa());
  for (int isa = 0; isa <= best; ++isa) {
    bgrid::detail::force_isa(isa);
    bgrid::PairFinder finder;
    const bgrid_test::PairListData got = bgrid_test::run_finder(finder, s, kSkf, s.n);
    bgrid::detail::force_isa(-1);
    ASSERT_EQ(got.niac, s.n / 2) << what << ", isa " << isa;
    for (int k = 0; k < got.niac; ++k) {
      const int i = got.pair_i[k] - 1, j = got.pair_j[k] - 1;
      ASSERT_EQ(j, i + 1) << what << ", isa " << isa;
      double dx[3] = {0.0, 0.0, 0.0}, r2 = 0.0;
      for (int d = 0; d < kDim; ++d) {
        dx[d] = s.x[static_cast<std::size_t>(i) * kDim + d] -
                s.x[static_cast<std::size_t>(j) * kDim + d];
        r2 = r2 + dx[d] * dx[d];
      }
      const double r = std::sqrt(r2);
      const double hbar = s.h.size() == 1 ? s.h[0] : (s.h[i] + s.h[j]) / 2;
      double wf = -1.0, gf[3] = {-1.0, -1.0, -1.0};
      legacy_kernel(&r, dx, &hbar, &wf, gf);
      bool same = same_bits(wf, got.w[k]);
      for (int d = 0; d < kDim; ++d)
        same = same && same_bits(gf[d], got.dwdx[static_cast<std::size_t>(k) * kDim + d]);
      ASSERT_TRUE(same) << what << ", isa " << isa << ", pair " << k + 1 << ": q = " << r / hbar
                        << ", w " << hex(got.w[k]) << " (Fortran " << hex(wf) << ")";
    }
  }
}

TEST(KernelVsFortran, FinderKernelsOverTheWholeSupportOnEveryInstructionSet) {
  const int clusters = 20000;
  const double h = 0.015f;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  bgrid_test::PointSet s;
  s.dim = kDim;
  s.n = 2 * clusters;
  s.x.assign(static_cast<std::size_t>(kDim) * s.n, 0.0);
  std::vector<double> hs(s.n);
  const int side = kDim == 1 ? clusters : kDim == 2 ? 142 : 28;  // side^dim >= clusters
  for (int c = 0; c < clusters; ++c) {
    // q in (0, scale_k), just short of the cutoff so that every pair is found at every h.
    const double q = kScale * (c + 0.5) / clusters * (1.0 - 1e-9);
    double dx[3];
    random_dx(rng, q * h, dx);
    int rest = c;
    for (int d = 0; d < kDim; ++d) {
      const double centre = 10.0 * kScale * h * (rest % side);
      rest /= side;
      s.x[static_cast<std::size_t>(2 * c) * kDim + d] = centre;
      s.x[static_cast<std::size_t>(2 * c + 1) * kDim + d] = centre - dx[d];
    }
    // Per-particle h: two values whose mean is h to within a few ulps (the pair stays inside).
    const double a = h * jitter(rng);
    hs[2 * c] = a;
    hs[2 * c + 1] = 2.0 * h - a;
  }
  s.h = {h};
  expect_finder_matches_fortran(s, "one h");
  s.h = hs;
  expect_finder_matches_fortran(s, "per-particle h");
}

}  // namespace
