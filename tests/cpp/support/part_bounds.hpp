// The bounds of a point set, whole (grid_layout.hpp: Bounds) and per work part as the finder's
// input scan computes them for the grids' builds (PartBounds).
#ifndef BGRID_TESTS_CPP_SUPPORT_PART_BOUNDS_HPP
#define BGRID_TESTS_CPP_SUPPORT_PART_BOUNDS_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grid_layout.hpp"
#include "pair_list.hpp"
#include "parallel.hpp"

namespace bgrid_test {

/// The bounding box of s and its largest |coordinate|.
inline bgrid::detail::Bounds bounds_of(const PointSet& s) {
  bgrid::detail::Bounds b;
  for (int d = 0; d < s.dim; ++d) {
    b.lo[d] = b.hi[d] = s.x[d];
    for (int k = 0; k < s.n; ++k) {
      b.lo[d] = std::min(b.lo[d], s.x[static_cast<std::size_t>(k) * s.dim + d]);
      b.hi[d] = std::max(b.hi[d], s.x[static_cast<std::size_t>(k) * s.dim + d]);
    }
    b.max_abs = std::max({b.max_abs, std::fabs(b.lo[d]), std::fabs(b.hi[d])});
  }
  return b;
}

/// The bounds of s's particles in each of `parts` parts of the split the builds use: lo and hi
/// of part p at [p * 2 * dim] and [p * 2 * dim + dim].
inline std::vector<double> part_bounds(const PointSet& s, int parts) {
  const int dim = s.dim;
  std::vector<double> b(static_cast<std::size_t>(parts) * 2 * dim);
  for (int p = 0; p < parts; ++p) {
    std::int64_t j0, j1;
    bgrid::detail::split_range(s.n, parts, p, j0, j1);
    for (int d = 0; d < dim; ++d) {
      double lo = s.x[static_cast<std::size_t>(std::min<std::int64_t>(j0, s.n - 1)) * dim + d];
      double hi = lo;
      for (std::int64_t j = j0; j < j1; ++j) {
        lo = std::min(lo, s.x[static_cast<std::size_t>(j) * dim + d]);
        hi = std::max(hi, s.x[static_cast<std::size_t>(j) * dim + d]);
      }
      b[static_cast<std::size_t>(p) * 2 * dim + d] = lo;
      b[static_cast<std::size_t>(p) * 2 * dim + dim + d] = hi;
    }
  }
  return b;
}

/// The view of part_bounds() that the builds take.
inline bgrid::detail::PartBounds view_of(const std::vector<double>& b, int dim) {
  bgrid::detail::PartBounds v;
  v.lo = b.data();
  v.hi = b.data() + dim;
  v.step = 2 * dim;
  return v;
}

}  // namespace bgrid_test

#endif  // BGRID_TESTS_CPP_SUPPORT_PART_BOUNDS_HPP
