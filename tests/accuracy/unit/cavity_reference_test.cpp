// The cavity reference solver: Stokes symmetry, Picard convergence, second-order convergence on
// coarse grids (the full check with --check on 80/160/320 runs as its own test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cavity_reference.hpp"

namespace {

using accuracy::CavitySolution;

// Stokes flow is symmetric about x = 1/2: psi(x, y) = psi(1 - x, y), so u(1/2 + d) = u(1/2 - d)
// and v changes sign.
TEST(CavityReference, StokesIsSymmetric) {
  const CavitySolution s(40, 0.0);
  for (int j = 1; j < 40; ++j) {
    for (int i = 1; i < 20; ++i) {
      EXPECT_NEAR(s.psi(i, j), s.psi(40 - i, j), 1e-13);
    }
  }
  EXPECT_NEAR(s.x_centre(), 0.5, 1e-12);
  EXPECT_EQ(s.picard_steps(), 1);
}

// At Re = 1 the vortex moves a little in the lid's direction and Picard converges.
TEST(CavityReference, ReOneConvergesAndShifts) {
  const CavitySolution s(40, 1.0);
  EXPECT_LT(s.picard_change(), 1e-14);
  EXPECT_LT(s.picard_steps(), 20);
  EXPECT_GT(s.x_centre(), 0.5);
  EXPECT_LT(s.x_centre(), 0.51);
}

TEST(CavityReference, BoundaryValues) {
  const CavitySolution s(20, 1.0);
  EXPECT_EQ(s.u(10, 20), 1.0);
  EXPECT_EQ(s.u(10, 0), 0.0);
  EXPECT_EQ(s.v(0, 10), 0.0);
  EXPECT_EQ(s.psi(0, 7), 0.0);
  EXPECT_LT(s.u(10, 5), 0.0);  // the return flow at the bottom
  EXPECT_GT(s.u(10, 19), 0.5);
}

// Three grids: the differences of the centreline velocities at the common nodes shrink by about
// 4 per halving of h. (psi_min converges at second order too, but its refined place jumps with
// the nearest node, so its observed order scatters on coarse grids: 2.6 from 20/40/80.)
double largest_change(const CavitySolution& coarse, const CavitySolution& fine) {
  double d = 0.0;
  const int r = fine.n() / coarse.n();
  for (int k = 1; k < coarse.n(); ++k) {
    d = std::max(d, std::abs(coarse.u(coarse.n() / 2, k) - fine.u(fine.n() / 2, r * k)));
    d = std::max(d, std::abs(coarse.v(k, coarse.n() / 2) - fine.v(r * k, fine.n() / 2)));
  }
  return d;
}

TEST(CavityReference, SecondOrder) {
  const CavitySolution a(20, 1.0), b(40, 1.0), c(80, 1.0);
  const double order = std::log2(largest_change(a, b) / largest_change(b, c));
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.2);
  EXPECT_NEAR(c.psi_min(), -0.1, 2e-3);
}

TEST(CavityReference, BadGridThrows) {
  EXPECT_THROW(CavitySolution(7, 1.0), std::invalid_argument);
  EXPECT_THROW(CavitySolution(2, 1.0), std::invalid_argument);
  EXPECT_THROW(CavitySolution(10, -1.0), std::invalid_argument);
}

}  // namespace
