// The grid of the any-order search: cells at least one reach wide, and the particles sorted by
// cell with their coordinates copied in that order, one array per axis.
//
// With cells that wide, every partner of a particle lies in its own cell or in a neighbouring
// one, and the cells of a row are consecutive in the sorted order. The candidates after a
// particle in a half stencil are then a few runs of consecutive particles (run_search.hpp): the
// rest of its own cell and the next cell, and three cells of each following row. The search
// tests them with plain vector loads, and the grid costs one counting sort: no outer lists to
// fill. The bounding grid (bounding_grid.hpp) stays the search of the canonical order where the
// caller's numbering follows space: its outer lists give each particle its partners already
// sorted. Where it does not, the canonical order comes from this grid's search and a sort of
// each row (canonical_rows.hpp); and where the sort leaves every particle in place (in 1-D,
// particles numbered in increasing x), from this grid's search as it is.
#ifndef BGRID_SRC_RUN_GRID_HPP
#define BGRID_SRC_RUN_GRID_HPP

#include <array>
#include <cstdint>

#include "buffer.hpp"
#include "grid_layout.hpp"

namespace bgrid::detail {

/// The storage of a run grid; it persists in the finder so that calls reuse it.
struct RunGrid {
  std::array<int, 3> n{1, 1, 1};  // divisions per axis (the coordinate axes, in order)
  std::array<std::int64_t, 3> stride{1, 1, 1};  // of the grid with one empty border layer
  std::int64_t cells = 0;                       // cells, border included
  Buffer<std::int32_t> cell;                    // per caller's particle: its cell
  Buffer<std::int32_t> sorted_cell;             // per new number: its cell
  Buffer<std::int64_t> start;                   // cells + 1: the first new number of each cell
  Buffer<std::int32_t> counts;                  // per part and cell (or bucket): particles, then
                                                // cursors
  Buffer<std::int64_t> bucket_start;            // the two-pass sort's first record per bucket
  Buffer<double> records;                       // the two-pass sort's particles, by bucket
  Buffer<std::int64_t> part_sums;               // the one-pass sort's per-thread sums
  Buffer<std::int64_t> slabs;                   // the one-pass sort's per part: the first and
                                                // end cell its counts cover
  Buffer<std::int32_t> perm;                    // new number -> caller's index
  bool in_place = false;                        // perm is known to be the identity
  Buffer<double> xs;                            // Dim * n: axis d of new number a at xs[d * n + a]
  Buffer<double> hs;                            // per new number: h (variable h only)

  double bytes() const {
    return static_cast<double>(cell.bytes() + sorted_cell.bytes() + start.bytes() + counts.bytes() +
                               bucket_start.bytes() + records.bytes() + part_sums.bytes() +
                               slabs.bytes() + perm.bytes() + xs.bytes() + hs.bytes());
  }
};

/**
 * The divisions of a run grid for particles in `bounds` whose partners are at most `reach`
 * (conservative_reach()) apart per axis: cells at least reach * (1 + 2^-20) wide. Returns false
 * when that grid, with its border, would have more than max_cells cells: the caller then uses
 * the bounding grid, which stays O(n) for any spread.
 */
bool plan_run_grid(int dim, const Bounds& bounds, double reach, std::int64_t max_cells, RunGrid& g);

/**
 * Whether the caller's numbering of the n particles x(Dim, n) follows space on the planned grid
 * `g`: whether, in a sample of a few thousand, most particles lie in the same cell as the next
 * one or in a neighbouring cell. Decides between the canonical searches (in the caller's order
 * on the bounding grid, or in any order and then by rows: canonical_rows.hpp).
 */
template <int Dim>
bool index_order_is_local(const double* x, std::int64_t n, const Bounds& bounds, const RunGrid& g);

/**
 * Sorts the n particles x(Dim, n) (and h, unless null) into the cells of the planned grid `g`,
 * stably, in `parts` work parts: g.perm, g.sorted_cell, g.start, g.xs and g.hs. Where the
 * caller's numbering follows space (`local`: index_order_is_local) this is one counting sort by
 * cell; otherwise two, by buckets of cells and then by cell within each, so that neither reads
 * or writes at random in arrays larger than the caches. The result is the same either way.
 * `part_bounds` (or none) are where each of the `parts` parts' particles lie; the one-pass
 * sort's counts of each part then cover only the rows of cells they are in.
 * g.in_place tells whether the one-pass sort left every particle where it was (then perm is the
 * identity); after the two-pass sort it is false.
 *
 * May throw std::bad_alloc.
 */
template <int Dim>
void build_run_grid(const double* x, const double* h, std::int64_t n, const Bounds& bounds,
                    const PartBounds& part_bounds, int parts, bool local, RunGrid& g);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_RUN_GRID_HPP
