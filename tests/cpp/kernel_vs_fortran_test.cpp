// The C++ kernel against the legacy Fortran kernel(r, dx, hsml, w, dwdx), bit for bit, over the
// whole q range. Built once per (dim, skf), with BGRID_TEST_DIM and BGRID_TEST_SKF and the
// Fortran routine compiled from legacy_sph/src/kernel.f with a matching param.inc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bgrid/kernel.hpp"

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

}  // namespace
