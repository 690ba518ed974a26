// The counts of the run search (run_search.hpp) against a brute-force count: the sweep that the
// canonical order's sorted 1-D path counts with (count_sorted_1d) and the candidate test it
// replaces there (run_count_body), over whole sets and over ranges of them, on particles in
// increasing x with pairs at exactly the cutoff, coincident particles, gaps wider than a cell
// and a large offset. And the search in parts (search_runs_in_parts) against the brute force,
// with its ranges split by the threads' paces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "exact_radius.hpp"
#include "grid_layout.hpp"
#include "pipelined_search.hpp"
#include "run_grid.hpp"
#include "run_search.hpp"

namespace {

using bgrid::detail::Bounds;
using bgrid::detail::RunGrid;
using bgrid::detail::SearchInput;

// A sorted 1-D set and its one h.
struct Line {
  std::vector<double> x;
  double h = 1.0;
};

// n particles dx apart from `offset`, each moved by up to jitter * dx, with every `twin`-th
// one doubled (0: none), in increasing x.
Line line(int n, double dx, double jitter, int twin, double offset, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Line s;
  s.h = dx;
  for (int i = 0; i < n; ++i) {
    const double v = offset + dx * i + jitter * dx * u(rng);
    s.x.push_back(v);
    if (twin > 0 && i % twin == 0) s.x.push_back(v);
  }
  std::sort(s.x.begin(), s.x.end());
  return s;
}

// The pairs (a, p), a < p, with (x_a - x_p)^2 < threshold, for a in [i0, i1): the test of the
// search, on every later particle.
std::int64_t brute_force(const std::vector<double>& x, double threshold, std::int64_t i0,
                         std::int64_t i1) {
  std::int64_t total = 0;
  for (std::int64_t a = i0; a < i1; ++a)
    for (std::size_t p = a + 1; p < x.size(); ++p) {
      const double d = x[a] - x[p];
      total += d * d < threshold ? 1 : 0;
    }
  return total;
}

// The run grid of `s` for the cubic spline's support 2h, and the search's input on it.
void prepare(const Line& s, RunGrid& g, SearchInput& in) {
  const auto n = static_cast<std::int64_t>(s.x.size());
  Bounds b;
  b.lo[0] = s.x.front();
  b.hi[0] = s.x.back();
  b.max_abs = std::max(std::fabs(b.lo[0]), std::fabs(b.hi[0]));
  const double radius = bgrid::detail::support_radius(2.0, s.h);
  ASSERT_TRUE(bgrid::detail::plan_run_grid(
      1, b, bgrid::detail::conservative_reach(radius, b.max_abs), std::int64_t{1} << 30, g));
  bgrid::detail::build_run_grid<1>(s.x.data(), nullptr, n, b, 1, true, g);
  ASSERT_TRUE(g.in_place) << "the sweep needs the particles where they are";
  in.axis[0] = g.xs.data();
  in.run_cell = g.sorted_cell.data();
  in.run_perm = g.perm.data();
  in.start = g.start.data();
  in.filter.x = s.x.data();
  in.filter.h = &s.h;
  in.filter.scale = 2.0;
  in.filter.threshold = bgrid::detail::sqrt_threshold(radius);
  in.h0 = s.h;
}

// Both counts of `s` with the cubic spline's support 2h, against the brute force, over the
// whole set and over ranges that start and end anywhere.
void check(const Line& s, const std::string& what) {
  SCOPED_TRACE(what);
  const auto n = static_cast<std::int64_t>(s.x.size());
  RunGrid g;
  SearchInput in;
  prepare(s, g, in);
  if (testing::Test::HasFatalFailure()) return;
  using bgrid::detail::count_sorted_1d;
  using bgrid::detail::Isa;
  const auto tested = [&in](std::int64_t i0, std::int64_t i1) {
    return bgrid::detail::run_count_body<Isa::kGeneric, 1, true>(in, i0, i1);
  };
  const std::int64_t all = brute_force(s.x, in.filter.threshold, 0, n);
  ASSERT_GT(all, 0);
  EXPECT_EQ(count_sorted_1d(in, 0, n), all);
  EXPECT_EQ(tested(0, n), all);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::int64_t> at(0, n);
  for (int k = 0; k < 40; ++k) {
    std::int64_t i0 = at(rng), i1 = at(rng);
    if (i0 > i1) std::swap(i0, i1);
    const std::int64_t want = brute_force(s.x, in.filter.threshold, i0, i1);
    ASSERT_EQ(count_sorted_1d(in, i0, i1), want) << "[" << i0 << ", " << i1 << ")";
    ASSERT_EQ(tested(i0, i1), want) << "[" << i0 << ", " << i1 << ")";
  }
  EXPECT_EQ(count_sorted_1d(in, n, n), 0);
}

TEST(RunSearch, SortedSweepCountsWhatTheTestAccepts) {
  // A lattice with h = dx = 1/8: the second neighbours lie at exactly the cutoff 2h, which the
  // test rejects (sqrt(r2) < 2h fails), so the sweep must stop on a tie.
  check(line(3000, 0.125, 0.0, 0, 0.0, 1), "lattice, ties at the cutoff");
  check(line(3000, 0.1, 0.3, 0, 0.0, 2), "jittered lattice");
  check(line(3000, 0.1, 0.3, 5, 0.0, 3), "jittered, coincident twins");
  check(line(3000, 0.125, 0.0, 3, 0.0, 4), "lattice, coincident twins");
  check(line(2000, 0.01, 0.45, 0, 1.0e6, 5), "jittered, offset by 10^6");
  // Clumps with gaps of many cells between them.
  Line clumps = line(400, 0.1, 0.2, 0, 0.0, 6);
  for (int c = 1; c < 6; ++c) {
    const Line more = line(400, 0.05, 0.4, 7, 100.0 * c, 6 + c);
    clumps.x.insert(clumps.x.end(), more.x.begin(), more.x.end());
  }
  std::sort(clumps.x.begin(), clumps.x.end());
  check(clumps, "clumps with gaps");
}

// The search in parts on two threads, with thread 1 taken as three times slower than thread
// 0 and then as fast: the slow thread's part holds fewer pairs, and either way the parts
// together hold every pair of the brute force once, and countiac counts them.
TEST(RunSearch, PartsFollowThePaces) {
  const Line s = line(60000, 0.01, 0.3, 9, 0.0, 21);
  const auto n = static_cast<std::int64_t>(s.x.size());
  RunGrid g;
  SearchInput in;
  prepare(s, g, in);
  if (HasFatalFailure()) return;
  std::vector<std::pair<int, int>> want;
  std::vector<int> want_counts(n, 0);
  for (std::int64_t a = 0; a < n; ++a)
    for (std::int64_t p = a + 1; p < n; ++p) {
      const double d = s.x[a] - s.x[p];
      if (!(d * d < in.filter.threshold)) break;  // increasing x: no later partner
      want.emplace_back(static_cast<int>(a + 1), static_cast<int>(p + 1));
      ++want_counts[a];
      ++want_counts[p];
    }
  ASSERT_GT(want.size(), 100000u);
  bgrid::detail::SearchOptions options;
  options.uniform = true;
  options.pairs_only = true;
  options.threads = 2;
  bgrid::detail::SearchScratch scratch;
  std::vector<int> pi[2], pj[2];
  bgrid::detail::SearchOutput outs[2];
  for (int u = 0; u < 2; ++u) {
    pi[u].resize(want.size());
    pj[u].resize(want.size());
    outs[u].capacity = static_cast<std::int64_t>(want.size());
    outs[u].pair_i = pi[u].data();
    outs[u].pair_j = pj[u].data();
  }
  for (const double slow : {3.0, 1.0}) {
    SCOPED_TRACE("thread 1 " + std::to_string(slow) + " times as slow");
    // The paces of a team of two, as an earlier call would have left them.
    bgrid::detail::SearchPace& pace = scratch.pace;
    pace.team = 2;
    pace.pace = {2.0 / (1.0 + slow), 2.0 * slow / (1.0 + slow)};
    pace.count_time.assign(2, 0.0);
    pace.fill_time.assign(2, 0.0);
    std::vector<int> counts(n, 0);
    std::int64_t totals[2] = {0, 0};
    const int parts = bgrid::detail::search_runs_in_parts<1>(in, n, outs, totals, counts.data(),
                                                             options, scratch);
    ASSERT_EQ(parts, 2) << "the test needs a team of two threads";
    std::vector<std::pair<int, int>> got;
    for (int u = 0; u < parts; ++u)
      for (std::int64_t k = 0; k < totals[u]; ++k) got.emplace_back(pi[u][k], pj[u][k]);
    std::sort(got.begin(), got.end());
    EXPECT_TRUE(got == want) << "the parts do not hold each pair once";
    EXPECT_TRUE(counts == want_counts) << "countiac differs";
    const double share =
        static_cast<double>(totals[1]) / static_cast<double>(totals[0] + totals[1]);
    if (slow > 1.0) {
      EXPECT_GT(share, 0.15) << "the slow thread got almost nothing";
      EXPECT_LT(share, 0.35) << "the slow thread got more than its pace allows";
    } else {
      EXPECT_GT(share, 0.4);
      EXPECT_LT(share, 0.6);
    }
  }
}

}  // namespace
