// Registration of the particles in the outer cells: the paper's grid, built as a CSR structure
// with a counting pass, a prefix sum and a filling pass, so that it is deterministic in parallel.
//
// Cells are numbered on a grid with one extra (always empty) layer above each axis. The extra
// layer lets the registrations be counted with a difference array: a particle adds +-1 at the
// 2^dim corners of the box of cells it reaches, and prefix sums along every axis turn those into
// counts, which costs 2^dim updates per particle instead of one per registration.
#include "bounding_grid.hpp"

#include <algorithm>

#include "cell_assignment.hpp"
#include "parallel.hpp"
#include "simd_isa.hpp"

namespace bgrid::detail {
namespace {

using Strides = std::array<std::int64_t, 3>;

// Appends `id` to the outer lists of L consecutive cells: all cursors are read before any list
// is written. As a loop of `outer[cur[k]++] = id` of run-time length, the registration took
// about 30 ns per 2-D particle even with everything in cache; unrolled like this, for the short
// runs that the divisions' caps make common, it takes about half of that.
template <int L>
inline void append_run(std::int32_t id, std::int64_t* cur, std::int32_t* outer) {
  std::int64_t c[L];
  for (int k = 0; k < L; ++k) c[k] = cur[k];
  for (int k = 0; k < L; ++k) outer[c[k]] = id;
  for (int k = 0; k < L; ++k) cur[k] = c[k] + 1;
}

// Registers particle `id`, with inner cell `base` and the reach `sp` (cells below and above its
// own, per axis), in every outer cell that contains it: appends it at the cursor of each of those
// cells. The cells form runs along axis 0, one per row; the reach is copied into locals first,
// since the bytes may alias the stores.
template <int Dim>
inline void register_particle(std::int32_t id, std::int64_t base, const std::uint8_t* sp,
                              const Strides& stride, std::int64_t* cursor, std::int32_t* outer) {
  const std::int64_t below0 = sp[0], len = below0 + sp[1] + 1;
  const auto run = [&](std::int64_t row) {
    std::int64_t* cur = cursor + (row - below0);
    switch (len) {
      case 1:
        return append_run<1>(id, cur, outer);
      case 2:
        return append_run<2>(id, cur, outer);
      case 3:
        return append_run<3>(id, cur, outer);
      case 4:
        return append_run<4>(id, cur, outer);
      case 5:
        return append_run<5>(id, cur, outer);
      default:
        for (std::int64_t k = 0; k < len; ++k) outer[cur[k]++] = id;
    }
  };
  if constexpr (Dim == 1) {
    run(base);
  } else {
    const std::int64_t s1 = stride[1];
    const std::int64_t first1 = base - sp[2] * s1, rows1 = sp[2] + sp[3] + 1;
    if constexpr (Dim == 2) {
      for (std::int64_t r = 0; r < rows1; ++r) run(first1 + r * s1);
    } else {
      const std::int64_t s2 = stride[2];
      const std::int64_t first2 = first1 - sp[4] * s2, planes = sp[4] + sp[5] + 1;
      for (std::int64_t q = 0; q < planes; ++q)
        for (std::int64_t r = 0; r < rows1; ++r) run(first2 + q * s2 + r * s1);
    }
  }
}

// Inclusive prefix sums along every axis: the difference array becomes per-cell counts.
template <int Dim>
void integrate(std::int64_t* a, const Strides& extent, std::int64_t cells) {
  const std::int64_t e0 = extent[0];
  for (std::int64_t row = 0; row < cells; row += e0)
    for (std::int64_t x = 1; x < e0; ++x) a[row + x] += a[row + x - 1];
  if constexpr (Dim >= 2) {
    const std::int64_t plane = e0 * extent[1];
    for (std::int64_t p = 0; p < cells; p += plane)
      for (std::int64_t y = 1; y < extent[1]; ++y) {
        std::int64_t* row = a + p + y * e0;
        const std::int64_t* below = row - e0;
        for (std::int64_t x = 0; x < e0; ++x) row[x] += below[x];
      }
  }
  if constexpr (Dim == 3) {
    const std::int64_t plane = e0 * extent[1];
    for (std::int64_t z = 1; z < extent[2]; ++z) {
      std::int64_t* cur = a + z * plane;
      const std::int64_t* prev = cur - plane;
      for (std::int64_t k = 0; k < plane; ++k) cur[k] += prev[k];
    }
  }
}

// Drops, along each axis, the rows of cells that no particle reaches, so that a cluster with far
// outliers keeps the cells of the cluster alone. Returns the number of rows left per axis in m.
// Every row in a particle's reach is kept, so its offsets (span) stay valid in the new numbering.
template <int Dim>
void compress_axes(std::int64_t n, const std::array<int, 3>& n_of, const std::int32_t* coord,
                   const std::uint8_t* span, std::int32_t* map, Strides& m) {
  std::int32_t* axis = map;
  for (int d = 0; d < Dim; ++d) {
    const int nd = n_of[d];
    std::fill(axis, axis + nd + 1, 0);
    for (std::int64_t j = 0; j < n; ++j) {
      const int k = coord[j * Dim + d];
      ++axis[k - span[j * 2 * Dim + 2 * d]];
      --axis[k + span[j * 2 * Dim + 2 * d + 1] + 1];
    }
    std::int32_t reached = 0, rows = 0;
    for (int k = 0; k < nd; ++k) {
      reached += axis[k];
      axis[k] = reached > 0 ? rows++ : -1;
    }
    m[d] = rows;
    axis += nd + 1;
  }
}

}  // namespace

template <int Dim>
bool build_grid(const double* x, std::int64_t n, const GridLayout& layout, std::int64_t max_cells,
                int parts, GridStorage& g, double& cells_needed) {
  static_assert(Dim >= 1 && Dim <= 3);
  const double reach = layout.reach;

  // Everything below works on axis positions a = 0..Dim-1 (a = 0 fastest); axis order[a] of the
  // layout is at position a.
  std::array<int, 3> n_of{1, 1, 1};
  std::array<double, 3> lo_of{}, inv_of{};
  for (int a = 0; a < Dim; ++a) {
    const int d = layout.order[a];
    n_of[a] = layout.n[d];
    lo_of[a] = layout.lo[d];
    inv_of[a] = layout.inv[d];
  }
  double full_cells = 1.0;
  for (int a = 0; a < Dim; ++a) full_cells *= n_of[a] + 1.0;
  const bool compressed = full_cells > static_cast<double>(max_cells);

  Strides extent{1, 1, 1}, stride{1, 1, 1};
  auto set_strides = [&]() {
    for (int d = 1; d < Dim; ++d) stride[d] = stride[d - 1] * extent[d - 1];
    std::int64_t cells = 1;
    for (int d = 0; d < Dim; ++d) cells *= extent[d];
    return cells;
  };
  std::array<double, 3> last{};
  for (int a = 0; a < Dim; ++a) {
    last[a] = n_of[a] - 1;
    extent[a] = n_of[a] + 1;
  }
  std::int64_t cells = compressed ? 0 : set_strides();

  std::int32_t* inner = g.inner.ensure(n);
  std::uint8_t* span = g.span.ensure(n * 2 * Dim);
  std::int32_t* coord = compressed ? g.coord.ensure(n * Dim) : nullptr;
  std::int64_t* sums = g.part_sums.ensure(2 * parts + 2);
  std::int64_t* regs_of_part = sums;
  std::int64_t* wide_of_part = sums + parts;
  std::int64_t* counts = compressed ? nullptr : g.counts.ensure(parts * cells);

  // Pass 1: the inner cell of each particle and how many cells it reaches on either side; for an
  // uncompressed grid also the corners of its reach box.
  AxisCells geometry;
  for (int a = 0; a < Dim; ++a) {
    geometry.axis[a] = layout.order[a];
    geometry.lo[a] = lo_of[a];
    geometry.inv[a] = inv_of[a];
    geometry.last[a] = last[a];
    geometry.stride[a] = stride[a];
  }
  geometry.reach = reach;
  geometry.compressed = compressed;
  const Isa isa = active_isa();
#pragma omp parallel num_threads(parts)
  for (int part = thread_index(); part < parts; part += team_size()) {
    std::int64_t b, e;
    int wide = 0;
    split_range(n, parts, part, b, e);
    std::int64_t* diff = counts != nullptr ? counts + part * cells : nullptr;
    if (diff != nullptr) std::fill(diff, diff + cells, 0);
    regs_of_part[part] = assign_cells<Dim>(isa, x, b, e, geometry, inner, span, coord, diff, wide);
    // The caps on the divisions keep a reach within a few cells; one that does not fit a byte
    // is reported, so that the caller coarsens.
    wide_of_part[part] = wide;
  }
  std::int64_t total_regs = 0;
  cells_needed = 0.0;
  for (int p = 0; p < parts; ++p) {
    if (wide_of_part[p] > 255) return false;
    total_regs += regs_of_part[p];
  }

  if (compressed) {
    std::int64_t map_size = 0;
    for (int a = 0; a < Dim; ++a) map_size += n_of[a] + 1;
    std::int32_t* map = g.axis_map.ensure(map_size);
    Strides m{1, 1, 1};
    compress_axes<Dim>(n, n_of, coord, span, map, m);
    double kept = 1.0;
    for (int d = 0; d < Dim; ++d) kept *= m[d] + 1.0;
    if (kept > static_cast<double>(max_cells)) {
      cells_needed = kept;
      return false;
    }
    for (int d = 0; d < Dim; ++d) extent[d] = m[d] + 1;
    cells = set_strides();
    counts = g.counts.ensure(parts * cells);
    std::array<const std::int32_t*, 3> axis{map, map, map};
    for (int a = 1; a < Dim; ++a) axis[a] = axis[a - 1] + n_of[a - 1] + 1;
#pragma omp parallel num_threads(parts)
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t b, e;
      split_range(n, parts, part, b, e);
      std::int64_t* diff = counts + part * cells;
      std::fill(diff, diff + cells, 0);
      for (std::int64_t j = b; j < e; ++j) {
        std::int64_t lin = 0;
        for (int d = 0; d < Dim; ++d) lin += axis[d][coord[j * Dim + d]] * stride[d];
        inner[j] = static_cast<std::int32_t>(lin);
        add_corners<Dim>(diff, lin, span + j * 2 * Dim, stride);
      }
    }
  }

  g.cells = cells;
  std::int64_t* end = g.end.ensure(cells);
  std::int32_t* outer = g.outer.ensure(total_regs);
  std::int64_t* pos = g.pos.ensure(n);
  std::int64_t* cell_sums = sums;  // reused: the per-part totals are consumed

  // Pass 2: counts per cell and part from the difference arrays, cursors from a prefix sum over
  // (cell, part), then the registration itself. Part p holds a contiguous range of particles and
  // its cursors follow those of parts < p, so every outer list is in particle order, whatever
  // the number of threads.
#pragma omp parallel num_threads(parts)
  {
    for (int part = thread_index(); part < parts; part += team_size())
      integrate<Dim>(counts + part * cells, extent, cells);
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t cb, ce, sum = 0;
      split_range(cells, parts, part, cb, ce);
      for (int p = 0; p < parts; ++p) {
        const std::int64_t* cnt = counts + p * cells;
        for (std::int64_t c = cb; c < ce; ++c) sum += cnt[c];
      }
      cell_sums[part + 1] = sum;
    }
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t base = 0;
      for (int p = 0; p < part; ++p) base += cell_sums[p + 1];
      std::int64_t cb, ce;
      split_range(cells, parts, part, cb, ce);
      for (std::int64_t c = cb; c < ce; ++c) {
        for (int p = 0; p < parts; ++p) {
          std::int64_t& slot = counts[p * cells + c];
          const std::int64_t v = slot;
          slot = base;
          base += v;
        }
        end[c] = base;
      }
    }
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t* cursor = counts + part * cells;
      std::int64_t b, e;
      split_range(n, parts, part, b, e);
      for (std::int64_t j = b; j < e; ++j) {
        const std::int64_t own = inner[j];
        // The own cell's cursor is read before the loop: cells before it are other cells.
        pos[j] = cursor[own];
        register_particle<Dim>(static_cast<std::int32_t>(j), own, span + j * 2 * Dim, stride,
                               cursor, outer);
      }
    }
  }
  return true;
}

template bool build_grid<1>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);
template bool build_grid<2>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);
template bool build_grid<3>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);

}  // namespace bgrid::detail
