// The bounding grid of one call: inner cells, and for each cell its outer list (the particles
// registered in the cell's outer, widened cell), in particle order.
#ifndef BGRID_SRC_BOUNDING_GRID_HPP
#define BGRID_SRC_BOUNDING_GRID_HPP

#include <array>
#include <cstdint>

#include "buffer.hpp"
#include "grid_layout.hpp"

namespace bgrid::detail {

/// The particle numbering of a grid's outer lists and per-particle arrays.
enum class GridOrder {
  kIndex,  ///< the caller's particle indices
  kCell,   ///< cell order: particles renumbered by inner cell (see GridStorage::perm)
  kAuto    ///< cell order when the caller's index order is not local in space, else kIndex
};

/// The storage of a bounding grid; it persists in the finder so that calls reuse it.
struct GridStorage {
  Buffer<std::int32_t> inner;     // per particle: its inner cell
  Buffer<std::int64_t> pos;       // per particle: its position in its own cell's outer list
  Buffer<std::uint8_t> span;      // per particle and axis: cells reached below and above
  Buffer<std::int32_t> coord;     // per particle and axis: cell coordinate (compressed grids)
  Buffer<std::int32_t> axis_map;  // per axis: used cell rows -> compressed row
  Buffer<std::int64_t> end;       // per cell: one past the end of its outer list
  Buffer<std::int32_t> outer;     // the outer lists, concatenated
  Buffer<std::int64_t> counts;    // per work part and cell: registrations, then cursors
  Buffer<std::int64_t> part_sums;
  Buffer<std::int64_t> slabs;  // per work part: the first and end cell its counts can touch
  // Cell order only: the particles renumbered by inner cell (stably, so that each cell keeps
  // index order). Every per-particle array above, and the ids in the outer lists, then use the
  // new numbers; the outer lists stay sorted by the caller's index.
  Buffer<std::int32_t> perm;         // new number -> caller's index
  Buffer<std::int32_t> rank;         // caller's index -> new number
  Buffer<std::int32_t> cell_counts;  // per cell: particles, then the counting sort's cursors
  bool cell_ordered = false;

  std::int64_t cells = 0;  // number of cells, including one empty border layer per axis
  double bytes() const {
    return static_cast<double>(inner.bytes() + pos.bytes() + span.bytes() + coord.bytes() +
                               axis_map.bytes() + end.bytes() + outer.bytes() + counts.bytes() +
                               part_sums.bytes() + slabs.bytes() + perm.bytes() + rank.bytes() +
                               cell_counts.bytes());
  }
};

/**
 * Builds the grid of n particles x(Dim, n) for the given layout, in `parts` work parts (threads),
 * with the parts' coordinate bounds (or none).
 *
 * With `order` kCell, or kAuto when the index order is not local in space, the particles are
 * renumbered in cell order (g.cell_ordered, g.perm, g.rank): g.inner and g.pos are indexed by the
 * new numbers and the outer lists hold new numbers, still sorted by the caller's index. A
 * search in that order reads the coordinates of nearby particles from nearby memory, whatever
 * order the caller's particles are in.
 *
 * Cells are stored densely. When the full grid has more than max_cells cells, the rows (along
 * each axis) that no particle reaches are dropped first; if that is still too many, or if a
 * particle reaches more than 255 cells along an axis, the function returns false and sets
 * `cells_needed` to the cell count it would have needed (0 for a too wide reach), and the caller
 * coarsens the layout.
 *
 * May throw std::bad_alloc.
 */
template <int Dim>
bool build_grid(const double* x, std::int64_t n, const GridLayout& layout, std::int64_t max_cells,
                int parts, const PartBounds& bounds, GridOrder order, GridStorage& g,
                double& cells_needed);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_BOUNDING_GRID_HPP
