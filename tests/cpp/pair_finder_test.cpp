// The finder against the brute-force oracle: pair lists equal in order, w/dwdx/countiac to the
// bit, for every dimension, kernel, h form and division count.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include "bgrid/pair_finder.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid_test::brute_force;
using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;
using bgrid_test::run_finder;

std::string label(const PointSet& s, int skf, int divisions) {
  return "dim " + std::to_string(s.dim) + ", skf " + std::to_string(skf) + ", nh " +
         std::to_string(s.h.size()) + ", divisions " +
         (divisions == 0 ? std::string("auto") : std::to_string(divisions));
}

// Every kernel and a sweep of divisions from 1 to more than the particles, against the oracle.
// The finder may use fewer divisions than asked, to keep memory O(n) (at most 4n + 65536 cells,
// and a bounded number of outer cells per particle); it never uses more, and in 1-D the
// request of n + 13 keeps more cells than particles.
void check_against_brute_force(const PointSet& s) {
  bgrid::PairFinder finder;
  for (int skf = 1; skf <= 3; ++skf) {
    const PairListData want = brute_force(s, skf);
    ASSERT_GT(want.niac, 0);
    for (int divisions : {0, 1, 2, 3, 7, 16, 50, s.n + 13, 100000}) {
      std::array<int, 3> div{divisions, divisions, divisions};
      ASSERT_EQ(finder.set_divisions(s.dim, div.data()), bgrid::Status::kOk);
      expect_same_pairs(want, run_finder(finder, s, skf, want.niac + 5), label(s, skf, divisions));
      const std::array<int, 3> used = finder.divisions_used();
      for (int d = 0; d < s.dim && divisions >= 1; ++d) {
        EXPECT_GE(used[d], 1) << label(s, skf, divisions);
        EXPECT_LE(used[d], divisions) << label(s, skf, divisions);
      }
      if (s.dim == 1 && divisions == s.n + 13) {
        EXPECT_GT(used[0], s.n) << label(s, skf, divisions);
      }
    }
  }
}

TEST(PairFinder, MatchesBruteForce1D) {
  check_against_brute_force(bgrid_test::random_box(1, 700, 10.0, 0.05, 11));
}

TEST(PairFinder, MatchesBruteForce2D) {
  check_against_brute_force(bgrid_test::random_box(2, 900, 1.0, 0.02, 12));
}

TEST(PairFinder, MatchesBruteForce3D) {
  check_against_brute_force(bgrid_test::random_box(3, 900, 1.0, 0.05, 13));
}

TEST(PairFinder, MatchesBruteForceVariableH1D) {
  PointSet s = bgrid_test::random_box(1, 700, 10.0, 0.05, 21);
  bgrid_test::vary_h(s, 0.5, 1.5, 22);
  check_against_brute_force(s);
}

TEST(PairFinder, MatchesBruteForceVariableH2D) {
  PointSet s = bgrid_test::random_box(2, 900, 1.0, 0.02, 23);
  bgrid_test::vary_h(s, 0.5, 1.5, 24);
  check_against_brute_force(s);
}

TEST(PairFinder, MatchesBruteForceVariableH3D) {
  PointSet s = bgrid_test::random_box(3, 900, 1.0, 0.05, 25);
  bgrid_test::vary_h(s, 0.2, 3.0, 26);
  check_against_brute_force(s);
}

// A per-particle h whose values are all equal takes the uniform path; it must still be the
// direct_find result.
TEST(PairFinder, MatchesBruteForceEqualPerParticleH) {
  PointSet s = bgrid_test::random_box(2, 900, 1.0, 0.02, 27);
  bgrid_test::per_particle_h(s);
  check_against_brute_force(s);
}

// On a lattice with h = spacing, neighbours at 2h and 3h sit exactly at the cutoff, where only
// the exact legacy arithmetic decides. Both h forms, every kernel.
TEST(PairFinder, MatchesBruteForceOnLatticeWithPairsAtTheCutoff) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int per_axis = dim == 1 ? 400 : (dim == 2 ? 30 : 9);
    for (double spacing : {2.5e-5, 0.0075, 0.1}) {
      PointSet s = bgrid_test::lattice(dim, per_axis, spacing, spacing);
      for (int form = 0; form < 2; ++form) {
        if (form == 1) bgrid_test::per_particle_h(s);
        bgrid::PairFinder finder;
        for (int skf = 1; skf <= 3; ++skf) {
          const PairListData want = brute_force(s, skf);
          expect_same_pairs(want, run_finder(finder, s, skf, want.niac), label(s, skf, 0));
        }
      }
    }
  }
}

TEST(PairFinder, PairsOnlyModeFillsPairsAndLeavesKernelArraysAlone) {
  const PointSet s = bgrid_test::random_box(2, 800, 1.0, 0.02, 31);
  const PairListData want = brute_force(s, 1, false);
  bgrid::PairFinder finder;
  finder.set_pairs_only(true);
  // Null w and dwdx are allowed in this mode.
  expect_same_pairs(want, run_finder(finder, s, 1, want.niac, false), "pairs only, null w");
  // Non-null ones are not touched.
  std::vector<double> w(want.niac, 7.0), dwdx(2 * want.niac, 7.0);
  std::vector<int> pi(want.niac), pj(want.niac), count(s.n);
  bgrid::Particles p{2, s.n, s.x.data(), 1, s.h.data()};
  bgrid::PairList out;
  out.capacity = want.niac;
  out.pair_i = pi.data();
  out.pair_j = pj.data();
  out.w = w.data();
  out.dwdx = dwdx.data();
  out.countiac = count.data();
  ASSERT_EQ(finder.find(p, 1, out), bgrid::Status::kOk);
  EXPECT_TRUE(std::all_of(w.begin(), w.end(), [](double v) { return v == 7.0; }));
  EXPECT_TRUE(std::all_of(dwdx.begin(), dwdx.end(), [](double v) { return v == 7.0; }));
  EXPECT_EQ(pi, want.pair_i);
  EXPECT_EQ(pj, want.pair_j);
}

// Large enough for the parallel grid and search paths; every thread count gives the same bits,
// also counts that do not match the cores (the pipelined split then has more ranges).
TEST(PairFinder, SameResultForOneAndTwoThreads) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int per_axis = dim == 1 ? 120000 : (dim == 2 ? 260 : 42);
    PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, dim == 3 ? 1.0 : 1.3);
    for (int variable = 0; variable < 2; ++variable) {
      if (variable == 1) bgrid_test::vary_h(s, 0.8, 1.2, 41);
      bgrid::PairFinder one;
      one.set_threads(1);
      const PairListData a = run_finder(one, s, 1, 16 * s.n);
      ASSERT_GT(a.niac, s.n);
      for (int threads : {2, 3, 5}) {
        bgrid::PairFinder many;
        many.set_threads(threads);
        expect_same_pairs(
            a, run_finder(many, s, 1, 16 * s.n),
            "dim " + std::to_string(dim) + ", 1 vs " + std::to_string(threads) + " threads");
      }
    }
  }
}

// The pipelined split of the canonical search learns each thread's speed and the cost of counting
// from its last calls, so that successive calls split the particles differently (most of all
// with more threads than cores); every call still gives the one-thread bits.
TEST(PairFinder, RepeatedCallsGiveTheSameBitsAsTheSplitLearns) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int per_axis = dim == 1 ? 120000 : (dim == 2 ? 260 : 42);
    const PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, dim == 3 ? 1.0 : 1.3);
    bgrid::PairFinder one;
    one.set_threads(1);
    const PairListData a = run_finder(one, s, 1, 16 * s.n);
    for (int threads : {2, 3}) {
      bgrid::PairFinder many;
      many.set_threads(threads);
      for (int call = 0; call < 6; ++call)
        expect_same_pairs(a, run_finder(many, s, 1, 16 * s.n),
                          "dim " + std::to_string(dim) + ", " + std::to_string(threads) +
                              " threads, call " + std::to_string(call));
    }
  }
}

// The same, checked against the oracle on a size the oracle can afford, with divisions chosen so
// that many particles sit near cell faces.
TEST(PairFinder, ParallelPathMatchesBruteForce) {
  PointSet s = bgrid_test::random_box(2, 25000, 1.0, 0.002, 43);
  bgrid::PairFinder finder;
  finder.set_threads(2);
  const PairListData want = brute_force(s, 2);
  expect_same_pairs(want, run_finder(finder, s, 2, want.niac), "2 threads vs brute force");
}

// A cluster plus far outliers: the grid drops the empty rows between them instead of making
// the cells huge; the pairs are the oracle's either way.
TEST(PairFinder, ClusterWithFarOutliersMatchesBruteForce) {
  PointSet s = bgrid_test::random_box(2, 3000, 1.0, 0.01, 51);
  for (double far : {1e4, -3e4}) {
    s.x.push_back(far);
    s.x.push_back(far);
    s.x.push_back(far + 0.005);
    s.x.push_back(far);
    s.n += 2;
  }
  bgrid::PairFinder finder;
  for (int skf = 1; skf <= 3; ++skf) {
    const PairListData want = brute_force(s, skf);
    expect_same_pairs(want, run_finder(finder, s, skf, want.niac), "cluster with outliers");
    const std::array<int, 3> used = finder.divisions_used();
    EXPECT_GT(used[0], 1000) << "the cluster should keep small cells";
  }
}

// Particles on a diagonal line fill every row of a fine grid, so the grid must coarsen to stay
// O(n); the pairs do not change.
TEST(PairFinder, DiagonalLineCoarsensWithoutLosingPairs) {
  PointSet s;
  s.dim = 3;
  s.n = 3000;
  for (int k = 0; k < s.n; ++k)
    for (int d = 0; d < 3; ++d) s.x.push_back(0.001 * k);
  s.h = {0.001};
  bgrid::PairFinder finder;
  const std::array<int, 3> huge{1000000, 1000000, 1000000};
  finder.set_divisions(3, huge.data());
  const PairListData want = brute_force(s, 1);
  expect_same_pairs(want, run_finder(finder, s, 1, want.niac), "diagonal line");
  const std::array<int, 3> used = finder.divisions_used();
  EXPECT_LT(static_cast<double>(used[0]) * used[1] * used[2], 4.0 * s.n + 65536);
}

TEST(PairFinder, DivisionsAreCappedButFollowTheRequest) {
  const PointSet s = bgrid_test::random_box(2, 2000, 1.0, 0.01, 61);
  bgrid::PairFinder finder;
  const std::array<int, 3> small{5, 9, 0};
  finder.set_divisions(2, small.data());
  const PairListData want = brute_force(s, 1);
  expect_same_pairs(want, run_finder(finder, s, 1, want.niac), "5 x 9 divisions");
  EXPECT_EQ(finder.divisions_used()[0], 5);
  EXPECT_EQ(finder.divisions_used()[1], 9);
  EXPECT_EQ(finder.divisions_used()[2], 1);
  // Cells narrower than a quarter of the support radius (2-D) are not used.
  const std::array<int, 3> fine{100000, 100000, 0};
  finder.set_divisions(2, fine.data());
  expect_same_pairs(want, run_finder(finder, s, 1, want.niac), "capped divisions");
  EXPECT_LE(finder.divisions_used()[0], 4.0 / (2 * 0.01) + 1);
}

TEST(PairFinder, DivisionSettingIsPerDimension) {
  bgrid::PairFinder finder;
  const std::array<int, 3> three{3, 3, 3};
  ASSERT_EQ(finder.set_divisions(3, three.data()), bgrid::Status::kOk);
  const PointSet s = bgrid_test::random_box(2, 500, 1.0, 0.02, 71);
  const PairListData want = brute_force(s, 1);
  expect_same_pairs(want, run_finder(finder, s, 1, want.niac), "2-D with a 3-D setting");
  EXPECT_NE(finder.divisions_used()[0], 3);  // 2-D calls stay automatic
}

TEST(PairFinder, RejectsBadDivisions) {
  bgrid::PairFinder finder;
  const std::array<int, 3> mixed{0, 4, 4}, negative{4, -1, 4};
  EXPECT_EQ(finder.set_divisions(3, mixed.data()), bgrid::Status::kInvalidArgument);
  EXPECT_EQ(finder.set_divisions(3, negative.data()), bgrid::Status::kInvalidArgument);
  EXPECT_NE(std::string(finder.last_error()).find("divisions(2) = -1"), std::string::npos);
  EXPECT_EQ(finder.set_divisions(0, mixed.data()), bgrid::Status::kInvalidArgument);
  EXPECT_EQ(finder.set_divisions(4, mixed.data()), bgrid::Status::kInvalidArgument);
  EXPECT_EQ(finder.set_divisions(2, nullptr), bgrid::Status::kInvalidArgument);
  EXPECT_EQ(finder.set_threads(-1), bgrid::Status::kInvalidArgument);
}

TEST(PairFinder, ReportsMemoryAndRequiredPairs) {
  const PointSet s = bgrid_test::random_box(2, 2000, 1.0, 0.01, 81);
  bgrid::PairFinder finder;
  EXPECT_EQ(finder.memory_bytes(), 0.0);
  const PairListData got = run_finder(finder, s, 1, 100000);
  EXPECT_GT(finder.memory_bytes(), 0.0);
  EXPECT_EQ(finder.required_pairs(), got.niac);
}

}  // namespace
