// Every instruction-set variant of the hot loop (baseline, AVX2, AVX-512, as the CPU allows)
// gives the same pairs and the same bits.
#include <gtest/gtest.h>

#include <string>

#include "simd_isa.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;

// Restores the automatic choice when a test ends, also on failure.
struct IsaScope {
  explicit IsaScope(int isa) { bgrid::detail::force_isa(isa); }
  ~IsaScope() { bgrid::detail::force_isa(-1); }
};

void expect_all_isas_agree(const PointSet& s, const std::string& what) {
  const int best = static_cast<int>(bgrid::detail::detected_isa());
  for (int skf = 1; skf <= 3; ++skf) {
    const PairListData want = bgrid_test::brute_force(s, skf);
    for (int isa = 0; isa <= best; ++isa) {
      IsaScope scope(isa);
      ASSERT_EQ(static_cast<int>(bgrid::detail::active_isa()), isa);
      for (int threads : {1, 2}) {
        bgrid::PairFinder finder;
        finder.set_threads(threads);
        const std::string where = what + ", skf " + std::to_string(skf) + ", isa " +
                                  std::to_string(isa) + ", threads " + std::to_string(threads);
        expect_same_pairs(want, bgrid_test::run_finder(finder, s, skf, want.niac), where);
        finder.set_order(bgrid::PairFinder::Order::kAny);
        expect_same_pairs(want,
                          bgrid_test::sorted_into_canonical_order(
                              bgrid_test::run_finder(finder, s, skf, want.niac), s.dim),
                          where + ", any order");
      }
    }
  }
}

TEST(Simd, EveryInstructionSetMatchesBruteForce) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 1500, 1.0, dim == 1 ? 0.002 : 0.03, 100 + dim);
    expect_all_isas_agree(s, "dim " + std::to_string(dim) + " uniform h");
    bgrid_test::vary_h(s, 0.5, 1.5, 200 + dim);
    expect_all_isas_agree(s, "dim " + std::to_string(dim) + " variable h");
  }
}

// A lattice with many pairs exactly at the cutoff, big enough for the parallel paths.
TEST(Simd, EveryInstructionSetMatchesOnALatticeAtTheCutoff) {
  const PointSet s = bgrid_test::lattice(2, 160, 2.5e-5, 2.5e-5);
  expect_all_isas_agree(s, "lattice");
}

// Random positions (an index order unrelated to space, so the canonical order comes from the
// any-order search and a sort of each row) with about 20 partners a particle: rows of every
// length from 0 to past 16, the longest a vector register sorts.
TEST(Simd, EveryInstructionSetMatchesOnADenseSetInRandomOrder) {
  PointSet s = bgrid_test::random_box(2, 1500, 1.0, 0.035, 300);
  expect_all_isas_agree(s, "dense 2-D uniform h");
  bgrid_test::vary_h(s, 0.8, 1.2, 301);
  expect_all_isas_agree(s, "dense 2-D variable h");
}

// The AVX-512 variant runs only where the CPU has it; elsewhere this says so in the test log
// (a skipped test) instead of passing in silence.
TEST(Simd, TheAvx512VariantRanHere) {
  if (bgrid::detail::detected_isa() < bgrid::detail::Isa::kAvx512)
    GTEST_SKIP() << "this CPU has no AVX-512: the AVX-512 variant of the hot loop was not run";
  SUCCEED();
}

TEST(Simd, ForcingAnUnsupportedSetRestoresTheAutomaticChoice) {
  const bgrid::detail::Isa best = bgrid::detail::detected_isa();
  {
    IsaScope scope(99);
    EXPECT_EQ(bgrid::detail::active_isa(), best);
  }
  {
    IsaScope scope(0);
    EXPECT_EQ(bgrid::detail::active_isa(), bgrid::detail::Isa::kGeneric);
  }
  EXPECT_EQ(bgrid::detail::active_isa(), best);
}

}  // namespace
