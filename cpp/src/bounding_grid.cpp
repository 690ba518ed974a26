// Registration of the particles in the outer cells: the paper's grid, built as a CSR structure
// with a counting pass, a prefix sum and a filling pass, so that it is deterministic in parallel.
#include "bounding_grid.hpp"

#include <algorithm>
#include <cstring>

#include "parallel.hpp"

namespace bgrid::detail {
namespace {

// Calls f(cell) for every outer cell that contains the particle with inner cell `base` and the
// reach `sp` (cells below and above its own, per axis). Cells are visited in increasing order.
template <int Dim, class F>
inline void for_each_outer(std::int64_t base, const std::uint8_t* sp,
                           const std::array<std::int64_t, 3>& stride, F&& f) {
  if constexpr (Dim == 1) {
    for (std::int64_t c = base - sp[0]; c <= base + sp[1]; ++c) f(c);
  } else if constexpr (Dim == 2) {
    for (int o1 = -sp[2]; o1 <= sp[3]; ++o1) {
      const std::int64_t row = base + o1 * stride[1];
      for (std::int64_t c = row - sp[0]; c <= row + sp[1]; ++c) f(c);
    }
  } else {
    for (int o2 = -sp[4]; o2 <= sp[5]; ++o2) {
      for (int o1 = -sp[2]; o1 <= sp[3]; ++o1) {
        const std::int64_t row = base + o2 * stride[2] + o1 * stride[1];
        for (std::int64_t c = row - sp[0]; c <= row + sp[1]; ++c) f(c);
      }
    }
  }
}

// Drops, along each axis, the rows of cells that no particle reaches, so that a cluster with far
// outliers keeps the cells of the cluster alone. Returns the number of cells left per axis in m.
// Every row in a particle's reach is kept, so its offsets (span) stay valid in the new numbering.
template <int Dim>
void compress_axes(std::int64_t n, const GridLayout& layout, const std::int32_t* coord,
                   const std::uint8_t* span, std::int32_t* map, std::array<std::int64_t, 3>& m) {
  std::int32_t* axis = map;
  for (int d = 0; d < Dim; ++d) {
    const int nd = layout.n[d];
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

  double full_cells = 1.0;
  for (int d = 0; d < Dim; ++d) full_cells *= layout.n[d];
  const bool compressed = full_cells > static_cast<double>(max_cells);

  std::array<std::int64_t, 3> stride{1, 1, 1};
  for (int d = 1; d < Dim; ++d) stride[d] = stride[d - 1] * layout.n[d - 1];

  std::int32_t* inner = g.inner.ensure(n);
  std::uint8_t* span = g.span.ensure(n * 2 * Dim);
  std::int32_t* coord = compressed ? g.coord.ensure(n * Dim) : nullptr;
  std::int64_t* sums = g.part_sums.ensure(2 * parts + 2);
  std::int64_t* regs_of_part = sums;
  std::int64_t* overflow_of_part = sums + parts;

  // Pass 1: the inner cell of each particle and how many cells it reaches on either side.
#pragma omp parallel num_threads(parts)
  for (int part = thread_index(); part < parts; part += team_size()) {
    std::int64_t b, e, regs = 0, too_wide = 0;
    split_range(n, parts, part, b, e);
    for (std::int64_t j = b; j < e; ++j) {
      std::int64_t lin = 0, reached = 1;
      for (int d = 0; d < Dim; ++d) {
        const double v = x[j * Dim + d];
        const int k = cell_of(v, layout.lo[d], layout.inv[d], layout.n[d]);
        const int kl = cell_of(v - reach, layout.lo[d], layout.inv[d], layout.n[d]);
        const int ku = cell_of(v + reach, layout.lo[d], layout.inv[d], layout.n[d]);
        // The caps on the divisions keep a reach within a few cells; a wider one cannot be
        // stored in a byte, and is reported so that the caller coarsens.
        too_wide |= static_cast<std::int64_t>(k - kl > 255 || ku - k > 255);
        span[j * 2 * Dim + 2 * d] = static_cast<std::uint8_t>(k - kl);
        span[j * 2 * Dim + 2 * d + 1] = static_cast<std::uint8_t>(ku - k);
        reached *= ku - kl + 1;
        if (compressed) {
          coord[j * Dim + d] = k;
        } else {
          lin += k * stride[d];
        }
      }
      if (!compressed) inner[j] = static_cast<std::int32_t>(lin);
      regs += reached;
    }
    regs_of_part[part] = regs;
    overflow_of_part[part] = too_wide;
  }
  std::int64_t total_regs = 0;
  cells_needed = 0.0;
  for (int p = 0; p < parts; ++p) {
    if (overflow_of_part[p] != 0) return false;
    total_regs += regs_of_part[p];
  }

  std::int64_t cells = static_cast<std::int64_t>(full_cells);
  if (compressed) {
    std::int64_t map_size = 0;
    for (int d = 0; d < Dim; ++d) map_size += layout.n[d] + 1;
    std::int32_t* map = g.axis_map.ensure(map_size);
    std::array<std::int64_t, 3> m{1, 1, 1};
    compress_axes<Dim>(n, layout, coord, span, map, m);
    double kept = 1.0;
    for (int d = 0; d < Dim; ++d) kept *= static_cast<double>(m[d]);
    if (kept > static_cast<double>(max_cells)) {
      cells_needed = kept;
      return false;
    }
    cells = static_cast<std::int64_t>(kept);
    for (int d = 1; d < Dim; ++d) stride[d] = stride[d - 1] * m[d - 1];
    std::array<const std::int32_t*, 3> axis{map, map, map};
    for (int d = 1; d < Dim; ++d) axis[d] = axis[d - 1] + layout.n[d - 1] + 1;
#pragma omp parallel for num_threads(parts) schedule(static)
    for (std::int64_t j = 0; j < n; ++j) {
      std::int64_t lin = 0;
      for (int d = 0; d < Dim; ++d) lin += axis[d][coord[j * Dim + d]] * stride[d];
      inner[j] = static_cast<std::int32_t>(lin);
    }
  }

  g.cells = cells;
  std::int64_t* start = g.start.ensure(cells + 1);
  std::int32_t* outer = g.outer.ensure(total_regs);
  std::int32_t* counts = g.counts.ensure(static_cast<std::int64_t>(parts) * cells);
  std::int32_t* pos = g.pos.ensure(n);
  std::int64_t* cell_sums = sums;  // reused: the per-part registration totals are consumed

  // Pass 2: count the registrations per cell and part, turn the counts into cursors with a
  // prefix sum over (cell, part), then register every particle. Part p holds a contiguous range
  // of particles and its cursors follow those of parts < p, so every outer list comes out in
  // particle order, whatever the number of threads.
#pragma omp parallel num_threads(parts)
  {
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int32_t* cnt = counts + part * cells;
      std::fill(cnt, cnt + cells, 0);
      std::int64_t b, e;
      split_range(n, parts, part, b, e);
      for (std::int64_t j = b; j < e; ++j)
        for_each_outer<Dim>(inner[j], span + j * 2 * Dim, stride,
                            [&](std::int64_t c) { ++cnt[c]; });
    }
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t cb, ce, sum = 0;
      split_range(cells, parts, part, cb, ce);
      for (std::int64_t c = cb; c < ce; ++c)
        for (int p = 0; p < parts; ++p) sum += counts[p * cells + c];
      cell_sums[part + 1] = sum;
    }
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int64_t base = 0;
      for (int p = 0; p < part; ++p) base += cell_sums[p + 1];
      std::int64_t cb, ce;
      split_range(cells, parts, part, cb, ce);
      for (std::int64_t c = cb; c < ce; ++c) {
        start[c] = base;
        std::int32_t within = 0;
        for (int p = 0; p < parts; ++p) {
          const std::int32_t v = counts[p * cells + c];
          counts[p * cells + c] = within;
          within += v;
        }
        base += within;
      }
    }
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size()) {
      std::int32_t* cursor = counts + part * cells;
      std::int64_t b, e;
      split_range(n, parts, part, b, e);
      for (std::int64_t j = b; j < e; ++j) {
        const std::int64_t own = inner[j];
        for_each_outer<Dim>(own, span + j * 2 * Dim, stride, [&](std::int64_t c) {
          const std::int32_t at = cursor[c]++;
          outer[start[c] + at] = static_cast<std::int32_t>(j);
          if (c == own) pos[j] = at;
        });
      }
    }
  }
  start[cells] = total_regs;
  return true;
}

template bool build_grid<1>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);
template bool build_grid<2>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);
template bool build_grid<3>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            GridStorage&, double&);

}  // namespace bgrid::detail
