// Named edge cases of the pair finder, each against the brute-force oracle or its documented
// status and message.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bgrid/pair_finder.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid::Status;
using bgrid_test::brute_force;
using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;
using bgrid_test::run_finder;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PointSet points(int dim, std::vector<double> x, std::vector<double> h) {
  PointSet s;
  s.dim = dim;
  s.n = static_cast<int>(x.size()) / dim;
  s.x = std::move(x);
  s.h = std::move(h);
  return s;
}

// The oracle's pair list for every kernel and a few divisions, including 1.
void expect_oracle(const PointSet& s, const std::string& what) {
  bgrid::PairFinder finder;
  for (int skf = 1; skf <= 3; ++skf) {
    const PairListData want = brute_force(s, skf);
    for (int divisions : {0, 1, 4, 1000}) {
      const std::array<int, 3> div{divisions, divisions, divisions};
      finder.set_divisions(s.dim, div.data());
      expect_same_pairs(
          want, run_finder(finder, s, skf, want.niac + 1),
          what + ", skf " + std::to_string(skf) + ", divisions " + std::to_string(divisions));
    }
  }
}

std::string find_error(const PointSet& s, Status expect) {
  bgrid::PairFinder finder;
  run_finder(finder, s, 1, 100, true, expect);
  return finder.last_error();
}

TEST(EdgeCases, NoParticles) {
  bgrid::PairFinder finder;
  const double h = 1.0;
  bgrid::Particles p{2, 0, nullptr, 1, &h};
  bgrid::PairList out;
  out.niac = 99;
  ASSERT_EQ(finder.find(p, 1, out), Status::kOk) << finder.last_error();
  EXPECT_EQ(out.niac, 0);
  p.h = nullptr;
  p.nh = 0;  // nh == n is the per-particle form
  out.niac = 99;
  ASSERT_EQ(finder.find(p, 1, out), Status::kOk) << finder.last_error();
  EXPECT_EQ(out.niac, 0);
}

TEST(EdgeCases, OneParticle) {
  const PointSet s = points(3, {0.5, 0.5, 0.5}, {1.0});
  bgrid::PairFinder finder;
  const PairListData got = run_finder(finder, s, 1, 0);
  EXPECT_EQ(got.niac, 0);
  EXPECT_EQ(got.countiac, std::vector<int>{0});
}

TEST(EdgeCases, TwoParticles) {
  expect_oracle(points(2, {0.0, 0.0, 0.3, 0.4}, {0.3}), "two particles in reach");
  expect_oracle(points(2, {0.0, 0.0, 3.0, 4.0}, {0.3}), "two particles out of reach");
  bgrid::PairFinder finder;
  const PairListData got = run_finder(finder, points(1, {1.0, 2.5}, {1.0}), 1, 1);
  ASSERT_EQ(got.niac, 1);
  EXPECT_EQ(got.pair_i[0], 1);
  EXPECT_EQ(got.pair_j[0], 2);
  EXPECT_EQ(got.countiac, (std::vector<int>{1, 1}));
}

TEST(EdgeCases, AllParticlesCoincident) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = points(dim, std::vector<double>(300 * dim, 0.25), {0.1});
    expect_oracle(s, "coincident, dim " + std::to_string(dim));
    bgrid::PairFinder finder;
    const PairListData got = run_finder(finder, s, 1, 300 * 299 / 2);
    EXPECT_EQ(got.niac, 300 * 299 / 2);
    EXPECT_TRUE(std::isfinite(got.w[0]));
  }
}

// Coordinates that are exact multiples of the cell width fall on cell faces, where the cell
// index is decided by rounding.
TEST(EdgeCases, PointsExactlyOnCellFaces) {
  std::vector<double> x1;
  for (int k = 0; k <= 400; ++k) x1.push_back(0.25 * k);
  const PointSet line = points(1, x1, {0.125});
  bgrid::PairFinder finder;
  const PairListData want = brute_force(line, 1);
  for (int divisions : {400, 200, 100, 800, 401, 399}) {
    const std::array<int, 3> div{divisions, 1, 1};
    finder.set_divisions(1, div.data());
    expect_same_pairs(want, run_finder(finder, line, 1, want.niac), "faces 1-D");
  }
  std::vector<double> x2;
  for (int a = 0; a <= 40; ++a)
    for (int b = 0; b <= 40; ++b) {
      x2.push_back(0.1 * a);
      x2.push_back(0.1 * b);
    }
  const PointSet sheet = points(2, x2, {0.05});
  const PairListData want2 = brute_force(sheet, 1);
  for (int divisions : {40, 20, 10, 80, 41}) {
    const std::array<int, 3> div{divisions, divisions, 1};
    finder.set_divisions(2, div.data());
    expect_same_pairs(want2, run_finder(finder, sheet, 1, want2.niac), "faces 2-D");
  }
}

// The test is strict: a pair at exactly scale_k * h is rejected, one a double closer accepted.
TEST(EdgeCases, PairExactlyAtCutoff) {
  bgrid::PairFinder finder;
  EXPECT_EQ(run_finder(finder, points(1, {0.0, 2.0}, {1.0}), 1, 1).niac, 0);
  EXPECT_EQ(run_finder(finder, points(1, {0.0, std::nextafter(2.0, 0.0)}, {1.0}), 1, 1).niac, 1);
  EXPECT_EQ(run_finder(finder, points(1, {0.0, 3.0}, {1.0}), 2, 1).niac, 0);
  EXPECT_EQ(run_finder(finder, points(1, {0.0, std::nextafter(3.0, 0.0)}, {1.0}), 3, 1).niac, 1);
  // hbar = (0.5 + 1.5)/2 = 1 exactly: the per-particle form has the same cutoff.
  EXPECT_EQ(run_finder(finder, points(1, {0.0, 2.0}, {0.5, 1.5}), 1, 1).niac, 0);
  // r2 rounds: 0.3^2 + 0.4^2 is not 0.25, and only the legacy arithmetic knows on which side.
  expect_oracle(points(2, {0.0, 0.0, 0.3, 0.4}, {0.25}), "rounded r2 at the cutoff");
  expect_oracle(points(3, {0.1, 0.2, 0.3, 0.2, 0.4, 0.1}, {0.15}), "3-D near the cutoff");
}

TEST(EdgeCases, ZeroExtentInOneAxis) {
  PointSet s = bgrid_test::random_box(2, 400, 1.0, 0.01, 5);
  for (int k = 0; k < s.n; ++k) s.x[2 * k + 1] = 0.5;
  expect_oracle(s, "2-D, all y equal");
  PointSet t = bgrid_test::random_box(3, 400, 1.0, 0.05, 6);
  for (int k = 0; k < t.n; ++k) t.x[3 * k] = -2.0;
  expect_oracle(t, "3-D, all x equal");
}

TEST(EdgeCases, CoordinatesOffsetBy1e8) {
  PointSet s = bgrid_test::random_box(2, 600, 1.0, 0.02, 7);
  for (double& v : s.x) v += 1e8;
  expect_oracle(s, "offset 1e8");
  PointSet t = bgrid_test::lattice(2, 20, 0.01, 0.01);
  for (double& v : t.x) v -= 1e8;
  expect_oracle(t, "lattice offset -1e8");
}

TEST(EdgeCases, HugeSmoothingLength) {
  expect_oracle(bgrid_test::random_box(2, 200, 1.0, 1e300, 8), "h = 1e300");
  // h + h overflows: hbar = Inf, so every pair is accepted with the kernel at h = Inf.
  PointSet s = bgrid_test::random_box(3, 100, 1.0, 1e308, 9);
  bgrid_test::per_particle_h(s);
  expect_oracle(s, "h = 1e308 per particle");
  // Coordinates far apart with a huge radius: r2 overflows to Inf, which is never accepted.
  expect_oracle(points(1, {-1e200, 1e200, 0.0}, {1e250}), "r2 = Inf");
}

TEST(EdgeCases, TinySmoothingLength) {
  expect_oracle(bgrid_test::random_box(2, 300, 1e-300, 1e-302, 10), "subnormal distances");
  // dx^2 underflows to 0, so sqrt(r2) = 0 < 2h accepts pairs far beyond 2h: the grid margin
  // must keep them together.
  std::vector<double> x;
  for (int k = 0; k < 60; ++k) x.push_back(1e-170 * k);
  expect_oracle(points(1, x, {1e-300}), "dx^2 underflows");
  expect_oracle(bgrid_test::random_box(2, 300, 1.0, 1e-9, 11), "no pairs");
}

TEST(EdgeCases, NonFiniteCoordinateNamesParticleAndAxis) {
  PointSet s = bgrid_test::random_box(3, 40, 1.0, 0.1, 12);
  s.x[16 * 3 + 1] = kNaN;
  EXPECT_EQ(find_error(s, Status::kNonFiniteCoordinate), "particle 17: x(2) is NaN");
  s.x[16 * 3 + 1] = 0.5;
  s.x[29 * 3 + 2] = kInf;
  s.x[35 * 3 + 0] = -kInf;
  EXPECT_EQ(find_error(s, Status::kNonFiniteCoordinate), "particle 30: x(3) is +Inf");
  s.x[29 * 3 + 2] = 0.5;
  EXPECT_EQ(find_error(s, Status::kNonFiniteCoordinate), "particle 36: x(1) is -Inf");
}

TEST(EdgeCases, InvalidSmoothingLengthNamesParticle) {
  PointSet s = bgrid_test::random_box(2, 40, 1.0, 0.1, 13);
  bgrid_test::per_particle_h(s);
  s.h[4] = -1.0;
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength), "particle 5: h = -1 is not positive");
  s.h[4] = 0.1;
  s.h[9] = 0.0;
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength), "particle 10: h = 0 is not positive");
  s.h[9] = kNaN;
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength), "particle 10: h is NaN");
  s.h[9] = kInf;
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength), "particle 10: h is +Inf");
  s.h = {0.0};
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength),
            "h (one for all particles) = 0 is not positive");
  s.h = {-kInf};
  EXPECT_EQ(find_error(s, Status::kInvalidSmoothingLength), "h (one for all particles) is -Inf");
}

// On overflow: the required count, nothing past the capacity, and a retry that succeeds. Both the
// serial path and the parallel one.
// Overflow with `capacity` pairs of room on 1 and 2 threads: the status and the required count,
// nothing written into a guard past the capacity, then a retry with room that gives `want`.
void expect_overflow_then_retry(const PointSet& s, const PairListData& want, int capacity) {
  for (int threads : {1, 2}) {
    bgrid::PairFinder finder;
    finder.set_threads(threads);
    const int guard = 64;
    const std::size_t room = static_cast<std::size_t>(capacity) + guard;
    std::vector<int> pi(room, -7), pj(room, -7), count(s.n);
    std::vector<double> w(room, -7.0), dwdx(room * s.dim, -7.0);
    bgrid::Particles p{s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data()};
    bgrid::PairList out;
    out.capacity = capacity;
    out.pair_i = pi.data();
    out.pair_j = pj.data();
    out.w = w.data();
    out.dwdx = dwdx.data();
    out.countiac = count.data();
    ASSERT_EQ(finder.find(p, 1, out), Status::kCapacityExceeded);
    EXPECT_EQ(out.niac, want.niac);
    EXPECT_EQ(finder.required_pairs(), want.niac);
    EXPECT_NE(std::string(finder.last_error()).find(std::to_string(want.niac)), std::string::npos)
        << finder.last_error();
    for (std::size_t k = capacity; k < room; ++k) {
      ASSERT_EQ(pi[k], -7);
      ASSERT_EQ(pj[k], -7);
      ASSERT_EQ(w[k], -7.0);
    }
    for (std::size_t k = static_cast<std::size_t>(capacity) * s.dim; k < room * s.dim; ++k)
      ASSERT_EQ(dwdx[k], -7.0);
    expect_same_pairs(want, run_finder(finder, s, 1, want.niac),
                      "retry, threads " + std::to_string(threads));
    EXPECT_STREQ(finder.last_error(), "");
  }
}

TEST(EdgeCases, OverflowThenRetry) {
  // 145^2 particles: enough for the parallel search.
  const PointSet s = bgrid_test::lattice(2, 145, 1.0, 1.0);
  const PairListData want = brute_force(s, 1);
  expect_overflow_then_retry(s, want, want.niac / 3);
}

// From 2^17 particles on, the pair list is written with streaming stores: the overflow there
// too writes nothing past the capacity, and the retry gives the pairs of a finder that never
// overflowed. On a 1-D lattice at h = spacing the pairs are (k, k+1), the neighbours at 2h being
// exactly at the cutoff and out.
TEST(EdgeCases, OverflowThenRetryWithStreamingStores) {
  const PointSet s = bgrid_test::lattice(1, (1 << 17) + 999, 1.0, 1.0);
  bgrid::PairFinder fresh;
  const PairListData want = run_finder(fresh, s, 1, s.n);
  ASSERT_EQ(want.niac, s.n - 1);
  for (int k = 0; k < want.niac; ++k) {
    ASSERT_EQ(want.pair_i[k], k + 1);
    ASSERT_EQ(want.pair_j[k], k + 2);
  }
  expect_overflow_then_retry(s, want, want.niac - 1000);
}

TEST(EdgeCases, ZeroCapacityWithPairsReportsTheRequiredCount) {
  const PointSet s = bgrid_test::lattice(1, 50, 1.0, 1.0);
  bgrid::PairFinder finder;
  const PairListData got = run_finder(finder, s, 1, 0, true, Status::kCapacityExceeded);
  EXPECT_EQ(got.niac, brute_force(s, 1).niac);
}

TEST(EdgeCases, InvalidArgumentsAreRejectedWithAMessage) {
  const PointSet s = bgrid_test::random_box(2, 10, 1.0, 0.3, 14);
  std::vector<int> pi(100), pj(100), count(10);
  std::vector<double> w(100), dwdx(200);
  auto call = [&](int dim, int n, const double* x, int nh, const double* h, int skf, int cap,
                  int* pair_i, double* wp, int* c) {
    bgrid::PairFinder finder;
    bgrid::Particles p{dim, n, x, nh, h};
    bgrid::PairList out;
    out.capacity = cap;
    out.pair_i = pair_i;
    out.pair_j = pj.data();
    out.w = wp;
    out.dwdx = dwdx.data();
    out.countiac = c;
    const Status st = finder.find(p, skf, out);
    EXPECT_NE(std::string(finder.last_error()), "");
    return st;
  };
  const double* x = s.x.data();
  const double* h = s.h.data();
  EXPECT_EQ(call(0, 10, x, 1, h, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(4, 10, x, 1, h, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, -1, x, 1, h, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 3, h, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 0, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 4, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 1, -1, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, nullptr, 1, h, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, nullptr, 1, 100, pi.data(), w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 1, 100, nullptr, w.data(), count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 1, 100, pi.data(), nullptr, count.data()),
            Status::kInvalidArgument);
  EXPECT_EQ(call(2, 10, x, 1, h, 1, 100, pi.data(), w.data(), nullptr), Status::kInvalidArgument);
}

}  // namespace
