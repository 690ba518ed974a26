// The counts of the run search (run_search.hpp) against a brute-force count: the sweep that the
// canonical order's sorted 1-D path counts with (count_sorted_1d) and the candidate test it
// replaces there (run_count_body), over whole sets and over ranges of them, on particles in
// increasing x with pairs at exactly the cutoff, coincident particles, gaps wider than a cell
// and a large offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "exact_radius.hpp"
#include "grid_layout.hpp"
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

// Both counts of `s` with the cubic spline's support 2h, against the brute force, over the
// whole set and over ranges that start and end anywhere.
void check(const Line& s, const std::string& what) {
  SCOPED_TRACE(what);
  const auto n = static_cast<std::int64_t>(s.x.size());
  Bounds b;
  b.lo[0] = s.x.front();
  b.hi[0] = s.x.back();
  b.max_abs = std::max(std::fabs(b.lo[0]), std::fabs(b.hi[0]));
  const double radius = bgrid::detail::support_radius(2.0, s.h);
  RunGrid g;
  ASSERT_TRUE(bgrid::detail::plan_run_grid(
      1, b, bgrid::detail::conservative_reach(radius, b.max_abs), std::int64_t{1} << 30, g));
  bgrid::detail::build_run_grid<1>(s.x.data(), nullptr, n, b, {}, 1, true, g);
  ASSERT_TRUE(g.in_place) << "the sweep needs the particles where they are";
  SearchInput in;
  in.axis[0] = g.xs.data();
  in.run_cell = g.sorted_cell.data();
  in.run_perm = g.perm.data();
  in.start = g.start.data();
  in.filter.x = s.x.data();
  in.filter.h = &s.h;
  in.filter.scale = 2.0;
  in.filter.threshold = bgrid::detail::sqrt_threshold(radius);
  in.h0 = s.h;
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

}  // namespace
