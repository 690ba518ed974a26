// The inner cells: their layout (where they lie, and which cell holds a coordinate), the
// conservative reach, the automatic divisions, the caps that keep memory O(n), and coarsening.
#ifndef BGRID_SRC_GRID_LAYOUT_HPP
#define BGRID_SRC_GRID_LAYOUT_HPP

#include <array>
#include <cstdint>

namespace bgrid::detail {

/// Where the inner cells lie: divisions, origin and inverse width per axis, and the reach by
/// which an inner cell is widened into its outer cell.
struct GridLayout {
  std::array<int, 3> n{1, 1, 1};             ///< divisions per axis (>= 1)
  std::array<double, 3> lo{0.0, 0.0, 0.0};   ///< lower corner of the bounding box
  std::array<double, 3> inv{0.0, 0.0, 0.0};  ///< n / extent per axis (0 when n == 1)
  double reach = 0.0;  ///< the conservative support radius R' (conservative_reach())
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

/// The particles' bounding box.
struct Bounds {
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  std::array<double, 3> hi{0.0, 0.0, 0.0};
  double max_abs = 0.0;     ///< the largest |coordinate| over all axes
  bool increasing = false;  ///< 1-D: x[j - 1] <= x[j] for every j (the scan finds it)
};

/// Where each work part's particles lie: the bounds of their coordinates, over the split of the
/// particles into parts that a grid's build uses (split_range), such as the input scan's. Axis d
/// of part p: lo[p * step + d] and hi[p * step + d]. They let each part's counts per cell cover
/// only the rows its particles reach; with lo null, every part's cover the whole grid. Bounds
/// that do not contain a part's coordinates corrupt the grid.
struct PartBounds {
  const double* lo = nullptr;
  const double* hi = nullptr;
  int step = 0;
};

/// Cells [c, end) walked against per-part slabs (part p's cells are [slab[2p], slab[2p + 1])):
/// the end of the piece from c within which each of the `parts` slabs holds every cell or none.
inline std::int64_t slab_piece_end(std::int64_t c, std::int64_t end, const std::int64_t* slab,
                                   int parts) {
  for (int p = 0; p < parts; ++p) {
    if (slab[2 * p] > c && slab[2 * p] < end) end = slab[2 * p];
    if (slab[2 * p + 1] > c && slab[2 * p + 1] < end) end = slab[2 * p + 1];
  }
  return end;
}

/// Whether part p's slab holds cell c.
inline bool in_slab(const std::int64_t* slab, int p, std::int64_t c) {
  return slab[2 * p] <= c && c < slab[2 * p + 1];
}

/**
 * The reach R' by which inner cells are widened: the largest support radius R, enlarged so that
 * rounding can never hide a pair.
 *
 * An accepted pair has sqrt(r2) < R, hence every computed |dx(d)| <= sqrt(r2) (the terms of r2
 * are non-negative and rounding is monotone), and the exact coordinate difference exceeds R by
 * at most a few relative ulps, plus an absolute 2^-537 when dx(d)^2 underflows. The registration
 * also rounds x -/+ R', which costs up to one ulp of the largest coordinate. R' covers all of
 * that with a wide margin: R' = R (1 + 2^-40) + max|x| 2^-40 + 2^-520.
 */
double conservative_reach(double radius, double max_abs);

/// scale * h, or +Inf where that would overflow (the layout treats both alike).
double support_radius(double scale, double h);

/// The most cells a grid may have for n particles (dense storage stays O(n)).
std::int64_t max_cells(std::int64_t n);

/**
 * The layout for n particles in `bounds` with support radius `radius` (the largest
 * scale_k * h). `requested` holds dim divisions, or is null for the automatic choice. The
 * divisions are capped as documented in pair_finder.hpp.
 */
GridLayout plan_layout(int dim, std::int64_t n, const Bounds& bounds, double radius,
                       const int* requested);

/**
 * Orders the axes of the layout by how often consecutive particles (in their numbering) change
 * cell along them, most often first, from a sample of the particles. Only speed depends on it.
 */
void choose_axis_order(int dim, const double* x, std::int64_t n, GridLayout& layout);

/// Makes the cells coarser after build_grid() refused the layout (too many cells, or a reach
/// of more than 255 cells). `cells` is the cell count that was too large (0 if unknown).
void coarsen_layout(int dim, const Bounds& bounds, double cells, std::int64_t max_cells,
                    GridLayout& layout);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_GRID_LAYOUT_HPP
