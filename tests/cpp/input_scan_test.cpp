// The input scan's test of a 1-D numbering in increasing x (input_scan.hpp), which sends the
// canonical order to the run grid's search in cell order and its one-sweep count: against
// std::is_sorted on ranges of every length around the vector width, with one descent at every
// place (the vectors, the scalar tail, the value before the range), with equal neighbours, and
// for every instruction set the machine has; and the finder's pairs with a descent at the
// boundary of two threads' parts of the scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "bgrid/pair_finder.hpp"
#include "input_scan.hpp"
#include "simd_isa.hpp"

namespace {

using bgrid::detail::Isa;

// Whether x[j - 1] <= x[j] for every j in [max(j0, 1), j1): what the scan must say.
bool oracle(const std::vector<double>& x, std::int64_t j0, std::int64_t j1) {
  const std::int64_t from = std::max<std::int64_t>(j0, 1) - 1;
  return from >= j1 || std::is_sorted(x.begin() + from, x.begin() + j1);
}

void check_every_range(const std::vector<double>& x, Isa isa, const std::string& what) {
  const auto n = static_cast<std::int64_t>(x.size());
  for (std::int64_t j0 = 0; j0 <= std::min<std::int64_t>(n, 6); ++j0)
    for (std::int64_t j1 = j0; j1 <= n; ++j1) {
      double lo[1], hi[1];
      bool increasing = false;
      ASSERT_TRUE(bgrid::detail::coordinate_bounds<1>(isa, x.data(), j0, j1, lo, hi, increasing));
      ASSERT_EQ(increasing, oracle(x, j0, j1)) << what << ", range [" << j0 << ", " << j1
                                               << "), instruction set " << static_cast<int>(isa);
    }
}

std::vector<Isa> instruction_sets() {
  std::vector<Isa> sets{Isa::kGeneric};
  if (bgrid::detail::detected_isa() >= Isa::kAvx2) sets.push_back(Isa::kAvx2);
  if (bgrid::detail::detected_isa() >= Isa::kAvx512) sets.push_back(Isa::kAvx512);
  return sets;
}

TEST(InputScan, IncreasingXOnEveryRangeAndDescent) {
  for (Isa isa : instruction_sets()) {
    for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 12, 17, 23}) {
      std::vector<double> rising(n);
      std::iota(rising.begin(), rising.end(), -3.0);
      check_every_range(rising, isa, "rising, n = " + std::to_string(n));
      std::vector<double> flat(n, 2.5);
      check_every_range(flat, isa, "all equal, n = " + std::to_string(n));
      // Equal neighbours in pairs: still increasing (x[j - 1] <= x[j]).
      std::vector<double> steps(n);
      for (int j = 0; j < n; ++j) steps[j] = j / 2;
      check_every_range(steps, isa, "steps, n = " + std::to_string(n));
      for (int at = 1; at < n; ++at) {
        std::vector<double> dip = rising;
        std::swap(dip[at - 1], dip[at]);
        check_every_range(dip, isa,
                          "one descent at " + std::to_string(at) + ", n = " + std::to_string(n));
        std::vector<double> tiny = rising;
        tiny[at] = std::nextafter(tiny[at - 1], -1e300);
        if (at + 1 < n) tiny[at + 1] = std::max(tiny[at + 1], tiny[at]);
        check_every_range(
            tiny, isa,
            "a descent of one ulp at " + std::to_string(at) + ", n = " + std::to_string(n));
      }
    }
  }
}

// A descent only across the boundary of the two threads' parts of the scan (n >= 20,000 scans
// in parallel), which only the value before a part shows: the automatic finder's pairs, in
// order, against the bounding grid's with divisions set, on one thread and on two.
TEST(InputScan, DescentAtThePartBoundaryOfTheParallelScan) {
  const int n = 60000;
  std::vector<double> x(n), h(1, 1.0);
  for (int j = 0; j < n; ++j) x[j] = 0.5 * j;
  // The two threads' parts split at n / 2: swap the particles on either side of it.
  std::swap(x[n / 2 - 1], x[n / 2]);
  for (int threads : {1, 2}) {
    bgrid::PairFinder automatic, bounding;
    ASSERT_EQ(automatic.set_threads(threads), bgrid::Status::kOk);
    ASSERT_EQ(bounding.set_threads(threads), bgrid::Status::kOk);
    const int divisions[1] = {n / 4};
    ASSERT_EQ(bounding.set_divisions(1, divisions), bgrid::Status::kOk);
    std::vector<int> pi(3 * n), pj(3 * n), ci(n), pi2(3 * n), pj2(3 * n), ci2(n);
    std::vector<double> w(3 * n), dw(3 * n), w2(3 * n), dw2(3 * n);
    bgrid::PairList a{3 * n, pi.data(), pj.data(), w.data(), dw.data(), ci.data(), 0};
    bgrid::PairList b{3 * n, pi2.data(), pj2.data(), w2.data(), dw2.data(), ci2.data(), 0};
    const bgrid::Particles p{1, n, x.data(), 1, h.data()};
    ASSERT_EQ(automatic.find(p, 1, a), bgrid::Status::kOk) << automatic.last_error();
    ASSERT_EQ(bounding.find(p, 1, b), bgrid::Status::kOk) << bounding.last_error();
    ASSERT_EQ(a.niac, b.niac) << threads << " thread(s)";
    ASSERT_GT(a.niac, n);
    for (int k = 0; k < a.niac; ++k) {
      ASSERT_EQ(pi[k], pi2[k]) << "pair " << k;
      ASSERT_EQ(pj[k], pj2[k]) << "pair " << k;
      ASSERT_EQ(w[k], w2[k]) << "pair " << k;
    }
    EXPECT_EQ(ci, ci2);
  }
}

}  // namespace
