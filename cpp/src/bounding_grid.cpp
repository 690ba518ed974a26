// Registration of the particles in the outer cells: the paper's grid, built as a CSR structure
// in four phases, each parallel over contiguous parts of the particles or cells, so that the
// result does not depend on the number of parts: assign cells (each particle's inner cell and
// reach), compress (only when the full grid is too large: drop the rows no particle reaches),
// cursors (counts per cell and part, and a prefix sum over them) and register (fill the lists).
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

// Inclusive prefix sums along every axis over the cells [cb, ce), which hold whole rows of the
// slowest axis (a part's slab, see part_slabs): the difference array becomes per-cell counts.
// The cells below the slab are zero by construction and are not read.
template <int Dim>
void integrate(std::int64_t* a, const Strides& extent, std::int64_t cb, std::int64_t ce) {
  const std::int64_t e0 = extent[0];
  if constexpr (Dim == 1) {
    // The slab is a range of cells along the one axis.
    for (std::int64_t c = cb + 1; c < ce; ++c) a[c] += a[c - 1];
    return;
  }
  for (std::int64_t row = cb; row < ce; row += e0)
    for (std::int64_t x = 1; x < e0; ++x) a[row + x] += a[row + x - 1];
  if constexpr (Dim == 2) {
    for (std::int64_t row = cb + e0; row < ce; row += e0) {
      const std::int64_t* below = a + row - e0;
      for (std::int64_t x = 0; x < e0; ++x) a[row + x] += below[x];
    }
  }
  if constexpr (Dim == 3) {
    const std::int64_t plane = e0 * extent[1];
    for (std::int64_t p = cb; p < ce; p += plane)
      for (std::int64_t y = 1; y < extent[1]; ++y) {
        std::int64_t* row = a + p + y * e0;
        const std::int64_t* below = row - e0;
        for (std::int64_t x = 0; x < e0; ++x) row[x] += below[x];
      }
    for (std::int64_t p = cb + plane; p < ce; p += plane) {
      std::int64_t* cur = a + p;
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

// The shape of the grid being built. Everything works on axis positions a = 0..Dim-1 (a = 0
// fastest); axis order[a] of the layout is at position a.
struct Shape {
  AxisCells geometry;                // per position: axis, origin, inverse width, last cell, stride
  std::array<int, 3> n_of{1, 1, 1};  // divisions per position
  Strides extent{1, 1, 1};           // cells per position, the empty border layer included
  std::int64_t cells = 0;            // all cells (known after compression for compressed grids)
};

// Strides from the extents; returns the number of cells.
template <int Dim>
std::int64_t set_strides(const Strides& extent, Strides& stride) {
  for (int d = 1; d < Dim; ++d) stride[d] = stride[d - 1] * extent[d - 1];
  std::int64_t cells = 1;
  for (int d = 0; d < Dim; ++d) cells *= extent[d];
  return cells;
}

// The shape of the full grid of the layout; it is compressed when it has more than max_cells
// cells, and its cell count and strides are then set by compress().
template <int Dim>
Shape shape_of(const GridLayout& layout, std::int64_t max_cells) {
  Shape s;
  double full_cells = 1.0;
  for (int a = 0; a < Dim; ++a) {
    const int d = layout.order[a];
    s.n_of[a] = layout.n[d];
    s.geometry.axis[a] = d;
    s.geometry.lo[a] = layout.lo[d];
    s.geometry.inv[a] = layout.inv[d];
    s.geometry.last[a] = layout.n[d] - 1;
    s.extent[a] = layout.n[d] + 1;
    full_cells *= layout.n[d] + 1.0;
  }
  s.geometry.reach = layout.reach;
  s.geometry.compressed = full_cells > static_cast<double>(max_cells);
  if (!s.geometry.compressed) s.cells = set_strides<Dim>(s.extent, s.geometry.stride);
  return s;
}

// The slab of each part: the cells its difference array can touch, whole rows of the slowest
// axis position, from the lowest row its particles reach to one past the highest (where the
// upper corners land); slab[2p] and slab[2p + 1] are its first and end cell. Every phase that
// sweeps a part's array (zeroing, integration, the sums and the cursors) sweeps only its slab,
// so that where the numbering follows space, each thread sweeps about its share of the grid
// instead of all of it. The rows come from the part's coordinate bounds: cell_of is monotone,
// and the vector assignment computes exactly what it computes, so no particle of the part
// reaches beyond them. `rows` maps a row to its compressed number (null: not compressed); the
// part's extreme rows are reached, by the particles at its bounds, so they are mapped. Without
// bounds every slab is the whole grid.
template <int Dim>
void part_slabs(const Shape& s, int parts, const PartBounds& bounds, const std::int32_t* rows,
                std::int64_t* slab) {
  constexpr int a = Dim - 1;
  const std::int64_t stride = s.geometry.stride[a];
  const AxisCells& c = s.geometry;
  for (int p = 0; p < parts; ++p) {
    slab[2 * p] = 0;
    slab[2 * p + 1] = s.cells;
    if (bounds.lo == nullptr) continue;
    const double lo = bounds.lo[p * bounds.step + c.axis[a]];
    const double hi = bounds.hi[p * bounds.step + c.axis[a]];
    std::int64_t first = cell_of(lo - c.reach, c.lo[a], c.inv[a], c.last[a]);
    std::int64_t last = cell_of(hi + c.reach, c.lo[a], c.inv[a], c.last[a]);
    if (rows != nullptr) {
      if (rows[first] < 0 || rows[last] < 0) continue;
      first = rows[first];
      last = rows[last];
    }
    slab[2 * p] = first * stride;
    slab[2 * p + 1] = (last + 2) * stride;
  }
}

// Phase 1, assign cells: the inner cell of each particle and how many cells it reaches on
// either side; for an uncompressed grid also the corners of its reach box, in the difference
// array of its part. Returns the number of registrations, or -1 when a reach does not fit the
// span's byte.
template <int Dim>
std::int64_t assign_phase(const double* x, std::int64_t n, const Shape& s, int parts,
                          const PartBounds& bounds, GridStorage& g) {
  const bool compressed = s.geometry.compressed;
  std::int32_t* inner = g.inner.ensure(n);
  std::uint8_t* span = g.span.ensure(n * 2 * Dim);
  std::int32_t* coord = compressed ? g.coord.ensure(n * Dim) : nullptr;
  std::int64_t* sums = g.part_sums.ensure(2 * parts + 2);
  std::int64_t* regs_of_part = sums;
  std::int64_t* wide_of_part = sums + parts;
  std::int64_t* counts = compressed ? nullptr : g.counts.ensure(parts * s.cells);
  std::int64_t* slab = g.slabs.ensure(2 * parts);
  if (!compressed) part_slabs<Dim>(s, parts, bounds, nullptr, slab);
  const std::int64_t cells = s.cells;
  const Isa isa = active_isa();
#pragma omp parallel num_threads(parts)
  for (int part = thread_index(); part < parts; part += team_size()) {
    std::int64_t b, e;
    int wide = 0;
    split_range(n, parts, part, b, e);
    std::int64_t* diff = counts != nullptr ? counts + part * cells : nullptr;
    if (diff != nullptr) std::fill(diff + slab[2 * part], diff + slab[2 * part + 1], 0);
    regs_of_part[part] =
        assign_cells<Dim>(isa, x, b, e, s.geometry, inner, span, coord, diff, wide);
    wide_of_part[part] = wide;
  }
  // The caps on the divisions keep a reach within a few cells; one that does not fit a byte is
  // reported, so that the caller coarsens.
  std::int64_t total_regs = 0;
  for (int p = 0; p < parts; ++p) {
    if (wide_of_part[p] > 255) return -1;
    total_regs += regs_of_part[p];
  }
  return total_regs;
}

// Phase 2 (compressed grids only), compress: drops the rows no particle reaches, then numbers
// each particle's inner cell in the rows that are left and adds the corners of its reach box to
// the difference array of its part. Returns false, with the cell count it would need, when the
// rows left are still too many cells.
template <int Dim>
bool compress_phase(std::int64_t n, std::int64_t max_cells, int parts, const PartBounds& bounds,
                    Shape& s, GridStorage& g, double& cells_needed) {
  std::int64_t map_size = 0;
  for (int a = 0; a < Dim; ++a) map_size += s.n_of[a] + 1;
  std::int32_t* map = g.axis_map.ensure(map_size);
  const std::int32_t* coord = g.coord.data();
  const std::uint8_t* span = g.span.data();
  std::int32_t* inner = g.inner.data();
  Strides m{1, 1, 1};
  compress_axes<Dim>(n, s.n_of, coord, span, map, m);
  double kept = 1.0;
  for (int d = 0; d < Dim; ++d) kept *= m[d] + 1.0;
  if (kept > static_cast<double>(max_cells)) {
    cells_needed = kept;
    return false;
  }
  for (int d = 0; d < Dim; ++d) s.extent[d] = m[d] + 1;
  const std::int64_t cells = s.cells = set_strides<Dim>(s.extent, s.geometry.stride);
  const Strides stride = s.geometry.stride;
  std::int64_t* counts = g.counts.ensure(parts * cells);
  std::array<const std::int32_t*, 3> axis{map, map, map};
  for (int a = 1; a < Dim; ++a) axis[a] = axis[a - 1] + s.n_of[a - 1] + 1;
  std::int64_t* slab = g.slabs.data();
  part_slabs<Dim>(s, parts, bounds, axis[Dim - 1], slab);
#pragma omp parallel num_threads(parts)
  for (int part = thread_index(); part < parts; part += team_size()) {
    std::int64_t b, e;
    split_range(n, parts, part, b, e);
    std::int64_t* diff = counts + part * cells;
    std::fill(diff + slab[2 * part], diff + slab[2 * part + 1], 0);
    for (std::int64_t j = b; j < e; ++j) {
      std::int64_t lin = 0;
      for (int d = 0; d < Dim; ++d) lin += axis[d][coord[j * Dim + d]] * stride[d];
      inner[j] = static_cast<std::int32_t>(lin);
      add_corners<Dim>(diff, lin, span + j * 2 * Dim, stride);
    }
  }
  return true;
}

// Phase 3, cursors (one part's share; the caller runs the steps in order with a barrier between
// them). Step 1: the part's difference array becomes its counts per cell.
template <int Dim>
void count_cells(int part, const Shape& s, const std::int64_t* slab, std::int64_t* counts) {
  integrate<Dim>(counts + part * s.cells, s.extent, slab[2 * part], slab[2 * part + 1]);
}

// Step 2: the registrations in the part's range of cells, over all parts (within their slabs).
void sum_cell_range(int part, int parts, std::int64_t cells, const std::int64_t* slab,
                    const std::int64_t* counts, std::int64_t* cell_sums) {
  std::int64_t cb, ce, sum = 0;
  split_range(cells, parts, part, cb, ce);
  for (int p = 0; p < parts; ++p) {
    const std::int64_t* cnt = counts + p * cells;
    const std::int64_t b = std::max(cb, slab[2 * p]), e = std::min(ce, slab[2 * p + 1]);
    for (std::int64_t c = b; c < e; ++c) sum += cnt[c];
  }
  cell_sums[part + 1] = sum;
}

// Step 3: the cursors of the part's range of cells, a prefix sum over (cell, part) that starts
// after the ranges before it, and the end of each outer list. Part p's cursor in a cell follows
// those of parts < p, so every outer list is in particle order, whatever the number of threads.
// A cell outside a part's slab holds none of its registrations and gets no cursor of it: the
// range is walked in pieces over which the same parts' slabs hold the cells.
void set_cursors(int part, int parts, std::int64_t cells, const std::int64_t* slab,
                 const std::int64_t* cell_sums, std::int64_t* counts, std::int64_t* end) {
  std::int64_t base = 0;
  for (int p = 0; p < part; ++p) base += cell_sums[p + 1];
  std::int64_t cb, ce;
  split_range(cells, parts, part, cb, ce);
  for (std::int64_t c = cb; c < ce;) {
    const std::int64_t piece = c, next = slab_piece_end(c, ce, slab, parts);
    for (; c < next; ++c) {
      for (int p = 0; p < parts; ++p) {
        if (!in_slab(slab, p, piece)) continue;
        std::int64_t& slot = counts[p * cells + c];
        const std::int64_t v = slot;
        slot = base;
        base += v;
      }
      end[c] = base;
    }
  }
}

// Phase 4, register: appends the part's particles (a contiguous range) to the outer lists of
// the cells they reach, at the part's cursors; pos[j] is j's place in its own cell's list. With
// `rank` (cell order) the lists receive, and pos is indexed by, the particles' new numbers; they
// are still appended in index order.
template <int Dim>
void register_part(int part, int parts, std::int64_t n, const Shape& s, const GridStorage& g,
                   const std::int32_t* rank, std::int64_t* counts, std::int64_t* pos,
                   std::int32_t* outer) {
  const std::int32_t* inner = g.inner.data();
  const std::uint8_t* span = g.span.data();
  std::int64_t* cursor = counts + part * s.cells;
  std::int64_t b, e;
  split_range(n, parts, part, b, e);
  for (std::int64_t j = b; j < e; ++j) {
    const std::int64_t own = inner[j];
    const std::int32_t id = rank != nullptr ? rank[j] : static_cast<std::int32_t>(j);
    // The own cell's cursor is read before the loop: cells before it are other cells.
    pos[id] = cursor[own];
    register_particle<Dim>(id, own, span + j * 2 * Dim, s.geometry.stride, cursor, outer);
  }
}

// Whether the index order is local in space: most particles are in the cell of the particle
// before them or in a cell next to it along the fastest axis. Then the search in index order
// reads the coordinates of a cell's candidates from a few nearby places, and the canonical order
// comes for free; otherwise (say, particles numbered at random, or after much mixing) every
// candidate is a cache miss, and the search runs faster in cell order.
bool index_order_is_local(const std::int32_t* inner, std::int64_t n) {
  if (n < 2) return true;
  // A sample of a few thousand neighbouring pairs decides as well as all of them.
  const std::int64_t step = std::max<std::int64_t>(1, n / 4096);
  std::int64_t near = 0, tried = 0;
  for (std::int64_t j = 0; j + 1 < n; j += step) {
    const std::int64_t d = static_cast<std::int64_t>(inner[j + 1]) - inner[j];
    near += (d >= -1 && d <= 1) ? 1 : 0;
    ++tried;
  }
  return 2 * near >= tried;
}

// The cell order: a stable counting sort of the particles by inner cell, which gives each
// particle its new number (rank) and each new number its particle (perm). Leaves in
// g.cell_counts the first new number of each cell.
void sort_counts(std::int64_t n, std::int64_t cells, GridStorage& g) {
  const std::int32_t* inner = g.inner.data();
  std::int32_t* count = g.cell_counts.ensure(cells + 1);
  std::int32_t* rank = g.rank.ensure(n);
  std::int32_t* perm = g.perm.ensure(n);
  std::fill(count, count + cells + 1, 0);
  for (std::int64_t j = 0; j < n; ++j) ++count[inner[j]];
  std::int32_t sum = 0;
  for (std::int64_t c = 0; c < cells; ++c) {
    sum += count[c];
    count[c] = sum;  // one past the end of cell c
  }
  count[cells] = sum;
  // Backwards, so that each cell keeps index order; count[c] ends at the start of cell c.
  for (std::int64_t j = n - 1; j >= 0; --j) {
    const std::int32_t r = --count[inner[j]];
    rank[j] = r;
    perm[r] = static_cast<std::int32_t>(j);
  }
}

// inner by new number (after the registration, which reads it by caller's index): the cells in
// order, each repeated for its particles.
void renumber_inner(std::int64_t cells, GridStorage& g) {
  std::int32_t* inner = g.inner.data();
  const std::int32_t* first = g.cell_counts.data();
  for (std::int64_t c = 0; c < cells; ++c)
    std::fill(inner + first[c], inner + first[c + 1], static_cast<std::int32_t>(c));
}

}  // namespace

template <int Dim>
bool build_grid(const double* x, std::int64_t n, const GridLayout& layout, std::int64_t max_cells,
                int parts, const PartBounds& bounds, GridOrder order, GridStorage& g,
                double& cells_needed) {
  static_assert(Dim >= 1 && Dim <= 3);
  Shape s = shape_of<Dim>(layout, max_cells);
  cells_needed = 0.0;
  const std::int64_t total_regs = assign_phase<Dim>(x, n, s, parts, bounds, g);
  if (total_regs < 0) return false;
  if (s.geometry.compressed &&
      !compress_phase<Dim>(n, max_cells, parts, bounds, s, g, cells_needed))
    return false;

  const std::int64_t cells = g.cells = s.cells;
  std::int64_t* counts = g.counts.data();
  std::int64_t* end = g.end.ensure(cells);
  std::int32_t* outer = g.outer.ensure(total_regs);
  std::int64_t* pos = g.pos.ensure(n);
  std::int64_t* cell_sums = g.part_sums.data();  // reused: the per-part totals are consumed
  const std::int64_t* slab = g.slabs.data();
  // The registration reads inner by caller's index; the cell order's inner (by new number) is
  // written after it, from the counting sort's cursors.
  g.cell_ordered = order == GridOrder::kCell ||
                   (order == GridOrder::kAuto && !index_order_is_local(g.inner.data(), n));
  const std::int32_t* rank = nullptr;
  if (g.cell_ordered) {
    sort_counts(n, cells, g);
    rank = g.rank.data();
  }
  // Phases 3 and 4 in one parallel region: each step needs the previous one complete for every
  // part, hence the barriers.
#pragma omp parallel num_threads(parts)
  {
    for (int part = thread_index(); part < parts; part += team_size())
      count_cells<Dim>(part, s, slab, counts);
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size())
      sum_cell_range(part, parts, cells, slab, counts, cell_sums);
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size())
      set_cursors(part, parts, cells, slab, cell_sums, counts, end);
#pragma omp barrier
    for (int part = thread_index(); part < parts; part += team_size())
      register_part<Dim>(part, parts, n, s, g, rank, counts, pos, outer);
  }
  if (g.cell_ordered) renumber_inner(cells, g);
  return true;
}

template bool build_grid<1>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            const PartBounds&, GridOrder, GridStorage&, double&);
template bool build_grid<2>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            const PartBounds&, GridOrder, GridStorage&, double&);
template bool build_grid<3>(const double*, std::int64_t, const GridLayout&, std::int64_t, int,
                            const PartBounds&, GridOrder, GridStorage&, double&);

}  // namespace bgrid::detail
