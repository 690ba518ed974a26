// The exact Riemann solver against the values of references.md section 1 (the Liu & Liu shock
// tube, its free ends), Sod's classic problem, and Toro's test 2 ("123"). A value given to k
// decimals is rounded, so it is within half a unit of the k-th decimal of the exact one: that
// is the tolerance (5e-8 for 7 decimals, about 1e-7 relative; 5e-12 for 11 decimals), plus
// 1e-15 for the solver's own round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "riemann.hpp"
#include "tube_error.hpp"

namespace {

using accuracy::FreeEndTube;
using accuracy::GasState;
using accuracy::RiemannProblem;

constexpr double k7 = 5e-8 + 1e-15;
constexpr double k11 = 5e-12 + 1e-15;

TEST(Riemann, LiuShockTubeStarStates) {
  const RiemannProblem r(GasState{1.0, 0.0, 1.0}, GasState{0.25, 0.0, 0.1795}, 1.4);
  EXPECT_NEAR(r.p_star(), 0.4293461, k7);
  EXPECT_NEAR(r.u_star(), 0.6731027, k7);
  EXPECT_NEAR(r.rho_star_left(), 0.5466630, k7);
  EXPECT_NEAR(r.rho_star_right(), 0.4573279, k7);
  EXPECT_FALSE(r.left_is_shock());
  EXPECT_TRUE(r.right_is_shock());
  EXPECT_NEAR(r.right_head(), 1.4847429, k7);  // the shock speed
}

TEST(Riemann, LiuShockTubeWavesAtTimeZeroPointTwo) {
  const FreeEndTube tube = accuracy::tube_case("sod");
  const RiemannProblem& r = tube.membrane();
  const double t = 0.2;
  EXPECT_NEAR(r.u_star() * t, 0.1346205, k7);                         // contact
  EXPECT_NEAR(r.left_head() * t, -0.2366432, k7);                     // rarefaction head
  EXPECT_NEAR(r.left_tail() * t, -0.0750985, k7);                     // rarefaction tail
  EXPECT_NEAR(r.right_head() * t, 0.2969486, k7);                     // shock
  EXPECT_NEAR(-0.6 + tube.left_end().fastest() * t, -0.3633568, k7);  // end-fan heads
  EXPECT_NEAR(0.6 + tube.right_end().slowest() * t, 0.3994807, k7);
  EXPECT_GT(tube.valid_until(), 0.2);
}

TEST(Riemann, ClassicSodSelfCheck) {
  const RiemannProblem r(GasState{1.0, 0.0, 1.0}, GasState{0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(r.p_star(), 0.30313017805, k11);
  EXPECT_NEAR(r.u_star(), 0.92745262005, k11);
  EXPECT_NEAR(r.rho_star_left(), 0.42631942818, k11);
  EXPECT_NEAR(r.rho_star_right(), 0.26557371171, k11);
  EXPECT_LE(r.iterations(), 10);
}

// Toro, table 4.3, test 2 (to the 5 decimals printed there): two rarefactions, a near vacuum.
TEST(Riemann, Toro123) {
  const RiemannProblem r(GasState{1.0, -2.0, 0.4}, GasState{1.0, 2.0, 0.4}, 1.4);
  EXPECT_NEAR(r.p_star(), 0.00189, 5e-6);
  EXPECT_NEAR(r.u_star(), 0.0, 1e-14);
  EXPECT_NEAR(r.rho_star_left(), 0.02185, 5e-6);
  EXPECT_NEAR(r.rho_star_right(), 0.02185, 5e-6);
  EXPECT_FALSE(r.left_is_shock());
  EXPECT_FALSE(r.right_is_shock());
}

// The state is continuous across a rarefaction's head and tail and matches the star state.
TEST(Riemann, FanIsContinuous) {
  const RiemannProblem r(GasState{1.0, 0.0, 1.0}, GasState{0.25, 0.0, 0.1795}, 1.4);
  const double e = 1e-12;
  const GasState head = r.sample(r.left_head() + e), tail = r.sample(r.left_tail() - e);
  EXPECT_NEAR(head.rho, 1.0, 1e-10);
  EXPECT_NEAR(head.p, 1.0, 1e-10);
  EXPECT_NEAR(tail.rho, r.rho_star_left(), 1e-10);
  EXPECT_NEAR(tail.p, r.p_star(), 1e-10);
  EXPECT_NEAR(tail.v, r.u_star(), 1e-10);
}

// Rankine-Hugoniot across the shock: mass and momentum fluxes in the shock's frame are equal.
TEST(Riemann, ShockJumpConditions) {
  const RiemannProblem r(GasState{1.0, 0.0, 1.0}, GasState{0.25, 0.0, 1e-4}, 1.4);
  ASSERT_TRUE(r.right_is_shock());
  const double s = r.right_head();
  const double m_ahead = 0.25 * (0.0 - s), m_behind = r.rho_star_right() * (r.u_star() - s);
  EXPECT_NEAR(m_ahead, m_behind, 1e-12);
  const double f_ahead = 0.25 * s * s + 1e-4;
  const double f_behind = r.rho_star_right() * (r.u_star() - s) * (r.u_star() - s) + r.p_star();
  EXPECT_NEAR(f_ahead, f_behind, 1e-12);
  EXPECT_GE(1.0 / 1e-4, 1e4);  // the strong tube's pressure ratio
}

// Gas expanding into vacuum (Toro, section 4.6): the front moves at u + 2c/(gamma - 1), and the
// fan reaches zero density there.
TEST(Riemann, FanIntoVacuum) {
  const double c = std::sqrt(1.4);
  const RiemannProblem r(GasState{1.0, 0.0, 1.0}, GasState{}, 1.4);
  EXPECT_NEAR(r.left_tail(), 2.0 * c / 0.4, 1e-14);
  EXPECT_NEAR(r.left_head(), -c, 1e-14);
  EXPECT_EQ(r.sample(r.left_tail() + 1e-9).rho, 0.0);
  EXPECT_LT(r.sample(r.left_tail() - 1e-6).rho, 1e-9);
  const RiemannProblem l(GasState{}, GasState{1.0, 0.5, 1.0}, 1.4);
  EXPECT_NEAR(l.right_tail(), 0.5 - 2.0 * c / 0.4, 1e-14);
  EXPECT_NEAR(l.right_head(), 0.5 + c, 1e-14);
}

// Velocities that pull the gas apart faster than it can follow leave a vacuum in the middle.
TEST(Riemann, GeneratedVacuum) {
  const RiemannProblem r(GasState{1.0, -5.0, 0.4}, GasState{1.0, 5.0, 0.4}, 1.4);
  EXPECT_EQ(r.p_star(), 0.0);
  EXPECT_EQ(r.sample(0.0).rho, 0.0);
  EXPECT_GT(r.sample(-5.0).rho, 0.0);
}

// The free-end tube: the membrane's solution in the middle, the end fans at the ends, vacuum
// beyond the fronts.
TEST(Riemann, FreeEndTubeRegions) {
  const FreeEndTube tube = accuracy::tube_case("sod");
  const double t = 0.2;
  EXPECT_NEAR(tube.at(0.1, t).rho, 0.5466630, k7);  // between tail and contact
  EXPECT_NEAR(tube.at(0.2, t).rho, 0.4573279, k7);  // between contact and shock
  EXPECT_EQ(tube.at(-0.3, t).rho, 1.0);             // undisturbed left plateau
  EXPECT_EQ(tube.at(0.35, t).rho, 0.25);            // undisturbed right plateau
  EXPECT_LT(tube.at(-0.5, t).rho, 1.0);             // inside the left end fan
  EXPECT_GT(tube.at(-0.5, t).v, -1e9);
  EXPECT_LT(tube.at(-0.5, t).v, 0.0);    // the gas there moves outwards
  EXPECT_EQ(tube.at(-2.0, t).rho, 0.0);  // beyond the vacuum front
  EXPECT_EQ(tube.at(0.5, 0.0).rho, 0.25);
  EXPECT_THROW(FreeEndTube(0.0, 0.0, 1.0, GasState{1, 0, 1}, GasState{1, 0, 1}, 1.4),
               std::invalid_argument);
}

TEST(Riemann, BadInputThrows) {
  EXPECT_THROW(RiemannProblem(GasState{1, 0, 1}, GasState{1, 0, 1}, 1.0), std::invalid_argument);
  EXPECT_THROW(RiemannProblem(GasState{}, GasState{}, 1.4), std::invalid_argument);
  EXPECT_THROW(RiemannProblem(GasState{1, 0, 0}, GasState{1, 0, 1}, 1.4), std::invalid_argument);
  EXPECT_THROW(accuracy::tube_case("none"), std::invalid_argument);
}

}  // namespace
