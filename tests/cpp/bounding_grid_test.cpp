// The bounding grid's build in work parts (bounding_grid.hpp). Each part counts its
// registrations in a difference array of its own; given where the parts' particles lie
// (PartBounds), each part's array covers only the rows those particles reach. Whatever the
// number of parts, and with or without the bounds, the grid must be the one-part grid element for
// element: the same cells, outer lists, own-list positions, inner cells and cell order, in 1-,
// 2- and 3-D, in index order and in cell order, with one h and with h per particle, and on a
// grid compressed because of far outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bounding_grid.hpp"
#include "exact_radius.hpp"
#include "grid_layout.hpp"
#include "support/pair_list.hpp"
#include "support/part_bounds.hpp"

namespace {

using bgrid::detail::GridOrder;
using bgrid::detail::GridStorage;
using bgrid_test::PointSet;

// The grid of s (support radius 2 hmax) in `parts` parts, with the parts' bounds or without,
// coarsened as the finder coarsens until the build accepts the layout.
void build(const PointSet& s, int parts, bool with_bounds, GridOrder order, GridStorage& g) {
  const int dim = s.dim;
  const bgrid::detail::Bounds b = bgrid_test::bounds_of(s);
  const double hmax = *std::max_element(s.h.begin(), s.h.end());
  const double radius = bgrid::detail::support_radius(2.0, hmax);
  bgrid::detail::GridLayout layout = bgrid::detail::plan_layout(dim, s.n, b, radius, nullptr);
  const std::int64_t max_cells = bgrid::detail::max_cells(s.n);
  const std::vector<double> pb = bgrid_test::part_bounds(s, parts);
  const bgrid::detail::PartBounds bounds =
      with_bounds ? bgrid_test::view_of(pb, dim) : bgrid::detail::PartBounds{};
  for (;;) {
    bgrid::detail::choose_axis_order(dim, s.x.data(), s.n, layout);
    double needed = 0.0;
    const double* x = s.x.data();
    const bool ok = dim == 1   ? bgrid::detail::build_grid<1>(x, s.n, layout, max_cells, parts,
                                                            bounds, order, g, needed)
                    : dim == 2 ? bgrid::detail::build_grid<2>(x, s.n, layout, max_cells, parts,
                                                              bounds, order, g, needed)
                               : bgrid::detail::build_grid<3>(x, s.n, layout, max_cells, parts,
                                                              bounds, order, g, needed);
    if (ok) break;
    bgrid::detail::coarsen_layout(dim, b, needed, max_cells, layout);
  }
}

template <class T>
std::vector<T> copy(const bgrid::detail::Buffer<T>& buffer, std::int64_t count) {
  return std::vector<T>(buffer.data(), buffer.data() + count);
}

void expect_same_grid(const PointSet& s, const GridStorage& want, const GridStorage& got,
                      const std::string& what) {
  ASSERT_EQ(want.cells, got.cells) << what;
  ASSERT_EQ(want.cell_ordered, got.cell_ordered) << what;
  const std::int64_t cells = want.cells;
  EXPECT_EQ(copy(want.end, cells), copy(got.end, cells)) << what << ": list ends";
  const std::int64_t regs = want.end.data()[cells - 1];
  EXPECT_EQ(copy(want.outer, regs), copy(got.outer, regs)) << what << ": outer lists";
  EXPECT_EQ(copy(want.pos, s.n), copy(got.pos, s.n)) << what << ": own-list positions";
  EXPECT_EQ(copy(want.inner, s.n), copy(got.inner, s.n)) << what << ": inner cells";
  if (want.cell_ordered) {
    EXPECT_EQ(copy(want.perm, s.n), copy(got.perm, s.n)) << what << ": cell order";
  }
}

// Jitters every coordinate of s by up to `amount` times the spacing.
void jitter(PointSet& s, double amount, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (double& v : s.x) v += u(rng);
}

// The build in `parts` parts with bounds writes no count outside each part's slab: with the
// whole count buffer set to a mark, the same build again leaves the mark everywhere else. Returns
// the share of the parts' arrays that their slabs cover.
double check_slabs(const PointSet& s, int parts, GridOrder order, GridStorage& g,
                   const std::string& what) {
  constexpr std::int64_t kMark = 0x5a5a5a5a5a5a5a5a;
  std::int64_t* counts = g.counts.data();
  const std::size_t room = g.counts.bytes() / sizeof(std::int64_t);
  std::fill(counts, counts + room, kMark);
  const std::int64_t cells = g.cells;
  build(s, parts, true, order, g);
  EXPECT_EQ(cells, g.cells) << what;
  const std::int64_t* slab = g.slabs.data();
  std::int64_t outside = 0, touched = 0, covered = 0;
  for (int p = 0; p < parts; ++p) {
    EXPECT_LE(0, slab[2 * p]) << what;
    EXPECT_LE(slab[2 * p], slab[2 * p + 1]) << what;
    EXPECT_LE(slab[2 * p + 1], cells) << what;
    covered += slab[2 * p + 1] - slab[2 * p];
    for (std::int64_t c = 0; c < cells; ++c) {
      if (c >= slab[2 * p] && c < slab[2 * p + 1]) continue;
      ++outside;
      touched += counts[p * cells + c] != kMark ? 1 : 0;
    }
  }
  for (std::size_t k = static_cast<std::size_t>(parts * cells); k < room; ++k)
    touched += counts[k] != kMark ? 1 : 0;
  EXPECT_EQ(touched, 0) << what << ": counts written outside the slabs (" << outside
                        << " cells outside)";
  return static_cast<double>(covered) / static_cast<double>(parts * cells);
}

// Compares the grid in 2, 3 and 5 parts, with and without bounds, and in one part with bounds,
// against the one-part grid without them; the same storage is reused from call to call, as the
// finder reuses it, so that stale counts outside a slab would show. Where the numbering follows
// space (`local`), two parts' slabs must cover well under all of their arrays (on these sets,
// whose slabs are a few rows deep, up to about three quarters).
void check_parts(const PointSet& s, GridOrder order, bool local, const std::string& name) {
  GridStorage want;
  build(s, 1, false, order, want);
  ASSERT_GT(want.end.data()[want.cells - 1], s.n) << name;
  GridStorage got;
  for (int parts : {2, 1, 3, 5, 2}) {
    for (bool with_bounds : {true, false}) {
      const std::string what =
          name + ", " + std::to_string(parts) + " parts" + (with_bounds ? " with bounds" : "");
      build(s, parts, with_bounds, order, got);
      expect_same_grid(s, want, got, what);
      if (!with_bounds) continue;
      const double share = check_slabs(s, parts, order, got, what);
      expect_same_grid(s, want, got, what + ", again");
      if (local && parts == 2) {
        EXPECT_LT(share, 0.8) << what;
      }
    }
  }
}

TEST(BoundingGrid, PartsWithTheirBoundsGiveTheOnePartGrid) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int per_axis = dim == 1 ? 30000 : (dim == 2 ? 170 : 30);
    PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, 1.2);
    jitter(s, 0.3, 7 + dim);
    const std::string name = std::to_string(dim) + "-D jittered lattice";
    check_parts(s, GridOrder::kIndex, true, name + ", index order");
    check_parts(s, GridOrder::kCell, true, name + ", cell order");
    bgrid_test::vary_h(s, 0.7, 1.3, 11 + dim);
    check_parts(s, GridOrder::kIndex, true, name + ", h per particle");
    // Numbered at random, every part reaches nearly every row.
    check_parts(bgrid_test::shuffled(s, 13 + dim), GridOrder::kAuto, false, name + ", shuffled");
  }
}

// Far outliers make the full grid too large, so the build drops the rows no particle reaches;
// the slabs are then in the kept rows' numbering.
TEST(BoundingGrid, PartsWithTheirBoundsGiveTheOnePartCompressedGrid) {
  for (int dim = 2; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 30000, 1.0, dim == 2 ? 0.004 : 0.02, 17);
    // Sorted along the last axis, so that the parts hold different rows.
    std::vector<std::vector<double>> points(s.n);
    for (int k = 0; k < s.n; ++k)
      points[k].assign(s.x.begin() + static_cast<std::ptrdiff_t>(k) * dim,
                       s.x.begin() + static_cast<std::ptrdiff_t>(k + 1) * dim);
    std::sort(points.begin(), points.end(),
              [dim](const auto& a, const auto& b) { return a[dim - 1] < b[dim - 1]; });
    s.x.clear();
    for (const auto& p : points) s.x.insert(s.x.end(), p.begin(), p.end());
    for (double far : {-3e4, 1e4}) {
      for (int d = 0; d < dim; ++d) s.x.push_back(far);
      ++s.n;
    }
    GridStorage probe;
    build(s, 1, false, GridOrder::kIndex, probe);
    ASSERT_GT(probe.axis_map.bytes(), 0u) << "the grid should be compressed";
    check_parts(s, GridOrder::kIndex, true, std::to_string(dim) + "-D cluster with outliers");
  }
}

}  // namespace
