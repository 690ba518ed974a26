// The run grid's sort (run_grid.hpp) against a stable sort of the particles by cell: the same
// permutation, cells, cell starts and copies of x and h, bit for bit, in one work part or
// several, for numberings that follow space (the one-pass counting sort) and numberings that do
// not (the two-pass sort by buckets of cells). The one-pass sort, given each part's bounds,
// writes each part's counts only in the rows of cells its particles are in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "run_grid.hpp"
#include "support/pair_list.hpp"
#include "support/part_bounds.hpp"

namespace {

using bgrid::detail::Bounds;
using bgrid::detail::RunGrid;
using bgrid_test::PointSet;
using bgrid_test::shuffled;

using bgrid_test::bounds_of;

// The sort the finder chooses (one pass where the numbering follows space, two otherwise),
// with each part's bounds as the finder passes them; returns whether it was the one pass.
template <int Dim>
bool build(const PointSet& s, const Bounds& b, int parts, RunGrid& g) {
  const bool local = bgrid::detail::index_order_is_local<Dim>(s.x.data(), s.n, b, g);
  const std::vector<double> pb = bgrid_test::part_bounds(s, parts);
  bgrid::detail::build_run_grid<Dim>(s.x.data(), s.h.size() > 1 ? s.h.data() : nullptr, s.n, b,
                                     bgrid_test::view_of(pb, Dim), parts, local, g);
  return local;
}

// The one-pass sort writes no count outside each part's slab: with the counts set to a mark,
// the same sort again leaves the mark everywhere else.
template <int Dim>
void expect_counts_within_slabs(const PointSet& s, const Bounds& b, int parts, RunGrid& g) {
  constexpr std::int32_t kMark = 0x5a5a5a5a;
  std::int32_t* counts = g.counts.data();
  const std::size_t room = g.counts.bytes() / sizeof(std::int32_t);
  std::fill(counts, counts + room, kMark);
  ASSERT_TRUE(build<Dim>(s, b, parts, g));
  const std::int64_t* slab = g.slabs.data();
  std::int64_t touched = 0;
  for (int p = 0; p < parts; ++p) {
    ASSERT_LE(0, slab[2 * p]);
    ASSERT_LE(slab[2 * p], slab[2 * p + 1]);
    ASSERT_LE(slab[2 * p + 1], g.cells);
    for (std::int64_t c = 0; c < g.cells; ++c) {
      if (c >= slab[2 * p] && c < slab[2 * p + 1]) continue;
      touched += counts[p * g.cells + c] != kMark ? 1 : 0;
    }
  }
  for (std::size_t k = static_cast<std::size_t>(parts * g.cells); k < room; ++k)
    touched += counts[k] != kMark ? 1 : 0;
  EXPECT_EQ(touched, 0) << "counts written outside the slabs";
}

std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// The grid of `s` with cells at least `reach` wide, in `parts` parts, against the oracle.
template <int Dim>
void check(const PointSet& s, double reach, int parts, const std::string& what) {
  SCOPED_TRACE(what + ", " + std::to_string(parts) + " part(s)");
  const Bounds b = bounds_of(s);
  RunGrid g;
  ASSERT_TRUE(bgrid::detail::plan_run_grid(Dim, b, reach, std::int64_t{1} << 30, g));
  if (build<Dim>(s, b, parts, g)) expect_counts_within_slabs<Dim>(s, b, parts, g);
  // The oracle: each particle's cell by the grid's mapping, then a stable sort by cell.
  std::vector<std::int32_t> cell(s.n);
  for (int j = 0; j < s.n; ++j) {
    std::int64_t c = 0;
    for (int d = 0; d < Dim; ++d) {
      const double inv = g.n[d] > 1 ? g.n[d] / (b.hi[d] - b.lo[d]) : 0.0;
      const int k = bgrid::detail::cell_of(s.x[static_cast<std::size_t>(j) * Dim + d], b.lo[d], inv,
                                           g.n[d] - 1.0);
      c += (k + 1) * g.stride[d];
    }
    cell[j] = static_cast<std::int32_t>(c);
  }
  std::vector<std::int32_t> want(s.n);
  std::iota(want.begin(), want.end(), 0);
  std::stable_sort(want.begin(), want.end(),
                   [&cell](std::int32_t a, std::int32_t c) { return cell[a] < cell[c]; });
  const std::int32_t* perm = g.perm.data();
  const std::int32_t* sorted_cell = g.sorted_cell.data();
  const std::int64_t* start = g.start.data();
  ASSERT_TRUE(std::equal(want.begin(), want.end(), perm)) << "not the stable sort by cell";
  for (int a = 0; a < s.n; ++a) {
    ASSERT_EQ(sorted_cell[a], cell[perm[a]]) << "new number " << a;
    for (int d = 0; d < Dim; ++d) {
      ASSERT_EQ(bits(g.xs.data()[static_cast<std::size_t>(d) * s.n + a]),
                bits(s.x[static_cast<std::size_t>(perm[a]) * Dim + d]))
          << "new number " << a << ", axis " << d;
    }
    if (s.h.size() > 1) {
      ASSERT_EQ(bits(g.hs.data()[a]), bits(s.h[perm[a]])) << "new number " << a;
    }
  }
  // start[c] is the first new number of cell c, start[cells] = n.
  for (std::int64_t c = 0, a = 0; c <= g.cells; ++c) {
    while (a < s.n && sorted_cell[a] < c) ++a;
    ASSERT_EQ(start[c], a) << "cell " << c;
  }
}

template <int Dim>
void check_both_numberings(PointSet s, double reach, const std::string& what) {
  for (int parts : {1, 2, 3}) {
    check<Dim>(s, reach, parts, what + ", in order");
    check<Dim>(shuffled(s, 7 + parts), reach, parts, what + ", shuffled");
  }
}

TEST(RunGrid, SortMatchesAStableSortByCell) {
  check_both_numberings<1>(bgrid_test::lattice(1, 5000, 0.125, 0.125), 0.25, "1-D lattice");
  check_both_numberings<2>(bgrid_test::lattice(2, 120, 0.125, 0.125), 0.25, "2-D lattice");
  check_both_numberings<3>(bgrid_test::lattice(3, 25, 0.125, 0.125), 0.3, "3-D lattice");
  // Many particles in few cells and many empty cells, with one h per particle.
  PointSet box = bgrid_test::random_box(2, 20000, 1.0, 0.01, 3);
  for (int j = 0; j < 5000; ++j) box.x[2 * j] = box.x[2 * j + 1] = 0.5;
  bgrid_test::vary_h(box, 0.5, 1.5, 4);
  check_both_numberings<2>(box, 0.02, "2-D box with a clump, h per particle");
  check_both_numberings<3>(bgrid_test::random_box(3, 30000, 1.0, 0.01, 5), 0.01, "3-D sparse box");
}

// in_place (which lets the canonical order come from the search in cell order) only when the
// sort kept every particle's number: particles in increasing x, in one part or several, and
// two of them swapped within their cell (the sort keeps the caller's order within a cell); not
// once two particles of different cells swap, and never after the two-pass sort.
TEST(RunGrid, InPlaceOnlyWhenNoParticleMoves) {
  PointSet s = bgrid_test::lattice(1, 30000, 0.125, 0.125);
  for (int j = 5; j < s.n; j += 9) s.x[j] = s.x[j - 1];  // equal x keep their order
  const Bounds b = bounds_of(s);
  for (int parts : {1, 2, 3}) {
    SCOPED_TRACE(std::to_string(parts) + " part(s)");
    RunGrid g;
    ASSERT_TRUE(bgrid::detail::plan_run_grid(1, b, 0.25, std::int64_t{1} << 30, g));
    bgrid::detail::build_run_grid<1>(s.x.data(), nullptr, s.n, b, {}, parts, true, g);
    EXPECT_TRUE(g.in_place);
    // Two neighbours with different x in one cell, near the middle.
    const double inv = g.n[0] / (b.hi[0] - b.lo[0]);
    const auto cell = [&](double v) {
      return bgrid::detail::cell_of(v, b.lo[0], inv, g.n[0] - 1.0);
    };
    int k = s.n / 2;
    while (!(s.x[k] < s.x[k + 1] && cell(s.x[k]) == cell(s.x[k + 1]))) ++k;
    PointSet t = s;
    std::swap(t.x[k], t.x[k + 1]);
    bgrid::detail::build_run_grid<1>(t.x.data(), nullptr, t.n, b, {}, parts, true, g);
    EXPECT_TRUE(g.in_place) << "swapped within a cell";
    for (const int at : {0, 14999, 29900}) {
      t = s;
      std::swap(t.x[at], t.x[at + 99]);
      bgrid::detail::build_run_grid<1>(t.x.data(), nullptr, t.n, b, {}, parts, true, g);
      EXPECT_FALSE(g.in_place) << "swapped at " << at;
    }
    bgrid::detail::build_run_grid<1>(s.x.data(), nullptr, s.n, b, {}, parts, false, g);
    EXPECT_FALSE(g.in_place) << "two passes";
  }
}

}  // namespace
