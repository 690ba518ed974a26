// The bounding grid of one call: inner cells, and for each cell its outer list (the particles
// registered in the cell's outer, widened cell), in particle order.
#ifndef BGRID_SRC_BOUNDING_GRID_HPP
#define BGRID_SRC_BOUNDING_GRID_HPP

#include <array>
#include <cstdint>

#include "buffer.hpp"

namespace bgrid::detail {

/// Where the inner cells lie: divisions, origin and inverse width per axis, and the reach by
/// which an inner cell is widened into its outer cell.
struct GridLayout {
  std::array<int, 3> n{1, 1, 1};             ///< divisions per axis (>= 1)
  std::array<double, 3> lo{0.0, 0.0, 0.0};   ///< lower corner of the bounding box
  std::array<double, 3> inv{0.0, 0.0, 0.0};  ///< n / extent per axis (0 when n == 1)
  double reach = 0.0;  ///< the conservative support radius R' (see grid_layout.hpp)
  /// The axes from the fastest-varying cell index to the slowest: cells are numbered along
  /// the axis that consecutive particles move along, so that their registrations stay local.
  std::array<int, 3> order{0, 1, 2};
};

/**
 * The inner cell of coordinate v along one axis: floor((v - lo) * inv), clamped to [0, last]
 * (last = n - 1, as a double).
 *
 * It is monotone (non-decreasing) in v, which is all the correctness argument needs: the cells
 * in which a particle is registered are those from cell_of(x - R') to cell_of(x + R'), so a
 * particle i with x - R' <= x_i <= x + R' always finds it in the outer list of its own cell.
 * NaN (from 0 * Inf when inv overflows) and negative values map to cell 0.
 */
inline int cell_of(double v, double lo, double inv, double last) {
  double t = (v - lo) * inv;
  t = t > 0.0 ? t : 0.0;  // also NaN -> 0
  t = t < last ? t : last;
  return static_cast<int>(t);
}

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

  std::int64_t cells = 0;  // number of cells, including one empty border layer per axis
  double bytes() const {
    return static_cast<double>(inner.bytes() + pos.bytes() + span.bytes() + coord.bytes() +
                               axis_map.bytes() + end.bytes() + outer.bytes() + counts.bytes() +
                               part_sums.bytes());
  }
};

/**
 * Builds the grid of n particles x(Dim, n) for the given layout, in `parts` work parts (threads).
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
                int parts, GridStorage& g, double& cells_needed);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_BOUNDING_GRID_HPP
