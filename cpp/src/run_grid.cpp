// The run grid: its divisions, and the counting sort of the particles into its cells.
#include "run_grid.hpp"

#include <algorithm>
#include <cstring>

#include "parallel.hpp"

namespace bgrid::detail {
namespace {

// Cells are at least reach * (1 + kWidthMargin) wide. Why a partner j of i (|x_j - x_i| <=
// reach per axis) is then never more than one cell away: with t = fl(fl(v - lo) * inv) and
// inv = fl(n / extent), the rounding errors of t_j - t_i stay below 4.1 * 2^-53 * n + 2^-52 in
// cells, while the exact part is at most n * reach / extent <= 1 / (1 + 2^-16). For any n below
// 2^36 their sum is below 1, so floor(t_j) <= floor(t_i) + 1 (the clamp to [0, n - 1] only
// shrinks differences). The divisions are checked against a margin of 2^-15, which the
// rounding of that check cannot bring below 2^-16.
constexpr double kWidthCheck = 0x1p-15;

// The grid's geometry for cell_of(): per axis the lower bound, the cells per unit and the last
// cell.
template <int Dim>
struct CellMap {
  double lo[Dim], inv[Dim], last[Dim];
  std::array<std::int64_t, 3> stride;

  CellMap(const Bounds& bounds, const RunGrid& g) : stride(g.stride) {
    for (int d = 0; d < Dim; ++d) {
      lo[d] = bounds.lo[d];
      last[d] = g.n[d] - 1.0;
      inv[d] = g.n[d] > 1 ? g.n[d] / (bounds.hi[d] - bounds.lo[d]) : 0.0;
    }
  }
  // The cells of particles [j0, j1), in a loop of its own that the compiler vectorises.
  void cells_of(const double* x, std::int64_t j0, std::int64_t j1, std::int32_t* cell) const {
    for (std::int64_t j = j0; j < j1; ++j) {
      std::int32_t c = 0;
      for (int d = 0; d < Dim; ++d)
        c += (cell_of(x[j * Dim + d], lo[d], inv[d], last[d]) + 1) *
             static_cast<std::int32_t>(stride[d]);
      cell[j] = c;
    }
  }
  // The cells of particles [j0, j1), and their counts by group of 2^shift consecutive cells.
  void count(const double* x, std::int64_t j0, std::int64_t j1, int shift, std::int32_t* cell,
             std::int32_t* counts) const {
    cells_of(x, j0, j1, cell);
    for (std::int64_t j = j0; j < j1; ++j) ++counts[cell[j] >> shift];
  }
};

}  // namespace

bool plan_run_grid(int dim, const Bounds& bounds, double reach, std::int64_t max_cells,
                   RunGrid& g) {
  const double width = reach * (1.0 + kWidthCheck);
  double cells = 1.0;
  for (int d = 0; d < 3; ++d) {
    g.n[d] = 1;
    if (d >= dim) continue;
    const double extent = bounds.hi[d] - bounds.lo[d];
    double k = extent / width;  // NaN (Inf / Inf) and 0 / 0 fail the test below
    if (!(k >= 2.0)) {
      cells *= 3.0;
      continue;
    }
    if (k > static_cast<double>(max_cells)) return false;
    int m = static_cast<int>(k);
    while (m > 1 && !(extent / m >= width)) --m;
    g.n[d] = m;
    cells *= m + 2.0;
  }
  if (cells > static_cast<double>(max_cells)) return false;
  g.stride = {1, g.n[0] + 2, static_cast<std::int64_t>(g.n[0] + 2) * (g.n[1] + 2)};
  g.cells = static_cast<std::int64_t>(cells);
  return true;
}

template <int Dim>
bool index_order_is_local(const double* x, std::int64_t n, const Bounds& bounds, const RunGrid& g) {
  if (n < 2) return true;
  const CellMap<Dim> m(bounds, g);
  // Neighbours along any axis: a numbering may run along any axis first.
  const auto neighbours = [&](std::int64_t j) {
    for (int d = 0; d < Dim; ++d) {
      const int a = cell_of(x[j * Dim + d], m.lo[d], m.inv[d], m.last[d]);
      const int b = cell_of(x[(j + 1) * Dim + d], m.lo[d], m.inv[d], m.last[d]);
      if (a - b > 1 || b - a > 1) return false;
    }
    return true;
  };
  // The sample of the bounding grid's test (bounding_grid.cpp); most must be neighbours.
  const std::int64_t step = std::max<std::int64_t>(1, n / 4096);
  std::int64_t near = 0, tried = 0;
  for (std::int64_t j = 0; j + 1 < n; j += step) {
    near += neighbours(j) ? 1 : 0;
    ++tried;
  }
  return 2 * near >= tried;
}

namespace {

// The cursors of a stable counting sort of `parts` parts into `groups` groups (cells or
// buckets), for the groups [g0, g1): counts[p * groups + g], part p's particles of group g,
// becomes where the first of them goes, after the same group's particles of the parts before
// (so that every group keeps the caller's order), group g0 starting at `at`; first[g] is where
// group g starts. Returns where group g1 starts.
std::int64_t cursors_of_groups(std::int32_t* counts, std::int64_t groups, int parts,
                               std::int64_t g0, std::int64_t g1, std::int64_t at,
                               std::int64_t* first) {
  for (std::int64_t g = g0; g < g1; ++g) {
    first[g] = at;
    for (int p = 0; p < parts; ++p) {
      std::int32_t& v = counts[static_cast<std::size_t>(p) * groups + g];
      const std::int32_t here = v;
      v = static_cast<std::int32_t>(at);
      at += here;
    }
  }
  return at;
}

// The same for all groups, from 0; first[groups] is the total.
void cursors_from_counts(std::int32_t* counts, std::int64_t groups, int parts,
                         std::int64_t* first) {
  first[groups] = cursors_of_groups(counts, groups, parts, 0, groups, 0, first);
}

// The slab of one part of a one-pass sort: the cells its particles can be in, whole rows of the
// slowest axis, from its coordinate bounds (cell_of is monotone); the whole grid without them.
template <int Dim>
void part_slab(const CellMap<Dim>& map, std::int64_t cells, const PartBounds& bounds, int part,
               std::int64_t* slab) {
  slab[0] = 0;
  slab[1] = cells;
  if (bounds.lo == nullptr) return;
  constexpr int d = Dim - 1;
  const double lo = bounds.lo[part * bounds.step + d], hi = bounds.hi[part * bounds.step + d];
  const std::int64_t first = cell_of(lo, map.lo[d], map.inv[d], map.last[d]) + 1;
  const std::int64_t last = cell_of(hi, map.lo[d], map.inv[d], map.last[d]) + 1;
  slab[0] = first * map.stride[d];
  slab[1] = (last + 1) * map.stride[d];
}

// cursors_from_counts over all cells by a team of `team` threads, called by each of them
// (`part`: its number): each thread sets the cursors of its own range of cells, after the sum of
// the ranges before it (range_sums: team values, shared). Part p's counts are read, and its
// cursors set, only within its slab (slab[2p], slab[2p + 1]): no particle of it is elsewhere.
// Where the numbering follows space, each thread's range holds most of its own particles, so
// that their cursors stay in its cache, and the other parts' slabs barely reach into it.
void cursors_in_parallel(std::int32_t* counts, std::int64_t cells, int team, int part,
                         const std::int64_t* slab, std::int64_t* range_sums, std::int64_t* first) {
  std::int64_t c0, c1;
  split_range(cells, team, part, c0, c1);
  std::int64_t sum = 0;
  for (int p = 0; p < team; ++p) {
    const std::int32_t* cnt = counts + static_cast<std::size_t>(p) * cells;
    const std::int64_t b = std::max(c0, slab[2 * p]), e = std::min(c1, slab[2 * p + 1]);
    for (std::int64_t c = b; c < e; ++c) sum += cnt[c];
  }
  range_sums[part] = sum;
#pragma omp barrier
  std::int64_t at = 0;
  for (int q = 0; q < part; ++q) at += range_sums[q];
  // In pieces over which the same parts' slabs hold the cells.
  for (std::int64_t c = c0; c < c1;) {
    const std::int64_t piece = c, next = slab_piece_end(c, c1, slab, team);
    for (; c < next; ++c) {
      first[c] = at;
      for (int p = 0; p < team; ++p) {
        if (!in_slab(slab, p, piece)) continue;
        std::int32_t& v = counts[static_cast<std::size_t>(p) * cells + c];
        const std::int32_t here = v;
        v = static_cast<std::int32_t>(at);
        at += here;
      }
    }
  }
  if (part == team - 1) first[cells] = at;
#pragma omp barrier
}

// One counting sort by cell, `parts` threads each counting its own range of particles: where
// the numbering follows space, each thread's counts, cursors and copies stream through memory,
// and with the parts' bounds each thread's counts cover only the rows its particles are in.
// Notes in g.in_place whether every particle kept its number.
template <int Dim>
void sort_in_one_pass(const double* x, const double* h, std::int64_t n, const CellMap<Dim>& map,
                      int parts, const PartBounds& bounds, RunGrid& g) {
  const std::int64_t cells = g.cells;
  std::int32_t* cell = g.cell.ensure(n);
  std::int32_t* sorted_cell = g.sorted_cell.ensure(n);
  std::int64_t* start = g.start.ensure(cells + 1);
  std::int32_t* counts = g.counts.ensure(static_cast<std::size_t>(parts) * cells);
  std::int32_t* perm = g.perm.ensure(n);
  double* xs = g.xs.ensure(static_cast<std::size_t>(n) * Dim);
  double* hs = h != nullptr ? g.hs.ensure(n) : nullptr;
  std::int64_t* range_sums = g.part_sums.ensure(static_cast<std::size_t>(parts));
  std::int64_t* slab = g.slabs.ensure(static_cast<std::size_t>(2 * parts));
  int moved = 0;

#pragma omp parallel num_threads(parts) reduction(| : moved)
  {
    // The team may be smaller than asked for: its size, not `parts`, splits the work.
    const int part = thread_index(), team = team_size();
    std::int64_t j0, j1;
    split_range(n, team, part, j0, j1);
    std::int32_t* mine = counts + static_cast<std::size_t>(part) * cells;
    // The bounds hold for the split into `parts`, not a smaller team's.
    part_slab<Dim>(map, cells, team == parts ? bounds : PartBounds{}, part, slab + 2 * part);
    std::memset(
        mine + slab[2 * part], 0,
        sizeof(std::int32_t) * static_cast<std::size_t>(slab[2 * part + 1] - slab[2 * part]));
    map.count(x, j0, j1, 0, cell, mine);
#pragma omp barrier
    cursors_in_parallel(counts, cells, team, part, slab, range_sums, start);
    for (std::int64_t j = j0; j < j1; ++j) {
      const std::int32_t c = cell[j];
      const std::int32_t k = mine[c]++;
      perm[k] = static_cast<std::int32_t>(j);
      sorted_cell[k] = c;
      moved |= k != j ? 1 : 0;
    }
    // The coordinates are gathered rather than scattered with the particles: for a numbering
    // that follows space both stream, and the gather writes one array at a time.
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::int64_t a = 0; a < n; ++a) {
      const std::int64_t j = perm[a];
      for (int d = 0; d < Dim; ++d) xs[d * n + a] = x[j * Dim + d];
      if (hs != nullptr) hs[a] = h[j];
    }
  }
  g.in_place = moved == 0;
}

// Below this many cells per bucket the two-pass sort makes no buckets smaller.
constexpr std::int64_t kMaxBuckets = 512;
constexpr int kMaxBucketShift = 16;

// The same sort in two passes, for a numbering that does not follow space, where a single
// counting sort over all cells reads and writes its counts and cursors at random, once per
// particle, in arrays far larger than the caches, and gathers the coordinates at random too.
// The first pass sorts the particles into at most kMaxBuckets buckets of 2^shift consecutive
// cells, each particle moving as one record (caller's index, cell, coordinates and h) to the
// current end of its bucket's stream; the second sorts each bucket by cell, with counts that
// stay in the cache, into a stretch of the output that does too. Both passes are stable, so the
// result is the one-pass sort's, bit for bit.
template <int Dim, bool kH>
void sort_in_two_passes(const double* x, const double* h, std::int64_t n, const CellMap<Dim>& map,
                        int parts, RunGrid& g) {
  constexpr int kWidth = 1 + Dim + (kH ? 1 : 0);  // doubles per record: the two ids, x, h
  const std::int64_t cells = g.cells;
  int shift = 0;
  while ((cells >> shift) >= kMaxBuckets && shift < kMaxBucketShift) ++shift;
  const std::int64_t buckets = (cells >> shift) + 1;
  const std::int64_t span = std::int64_t{1} << shift;
  std::int32_t* cell = g.cell.ensure(n);
  std::int32_t* sorted_cell = g.sorted_cell.ensure(n);
  std::int64_t* start = g.start.ensure(cells + 1);
  std::int32_t* counts =
      g.counts.ensure(static_cast<std::size_t>(parts) * static_cast<std::size_t>(buckets + span));
  std::int64_t* bucket_start = g.bucket_start.ensure(buckets + 1);
  double* records = g.records.ensure(static_cast<std::size_t>(n) * kWidth);
  std::int32_t* perm = g.perm.ensure(n);
  double* xs = g.xs.ensure(static_cast<std::size_t>(n) * Dim);
  double* hs = kH ? g.hs.ensure(n) : nullptr;
  // Used for numberings that do not follow space, which the sort moves.
  g.in_place = false;

#pragma omp parallel num_threads(parts)
  {
    const int part = thread_index(), team = team_size();
    std::int64_t j0, j1;
    split_range(n, team, part, j0, j1);
    std::int32_t* mine = counts + static_cast<std::size_t>(part) * buckets;
    std::memset(mine, 0, sizeof(std::int32_t) * buckets);
    map.count(x, j0, j1, shift, cell, mine);
#pragma omp barrier
#pragma omp single
    {
      cursors_from_counts(counts, buckets, team, bucket_start);
      start[cells] = bucket_start[buckets];
    }
    for (std::int64_t j = j0; j < j1; ++j) {
      const std::int32_t ids[2] = {static_cast<std::int32_t>(j), cell[j]};
      double* r = records + static_cast<std::size_t>(mine[ids[1] >> shift]++) * kWidth;
      std::memcpy(r, ids, sizeof ids);
      for (int d = 0; d < Dim; ++d) r[1 + d] = x[j * Dim + d];
      if constexpr (kH) r[1 + Dim] = h[j];
    }
#pragma omp barrier
    // The buckets hold very different numbers of particles (a cluster): taken one at a time.
    std::int32_t* local =
        counts + static_cast<std::size_t>(team) * buckets + static_cast<std::size_t>(part) * span;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 0; b < buckets; ++b) {
      const std::int64_t c0 = b << shift, width = std::min(cells, c0 + span) - c0;
      const std::int64_t r0 = bucket_start[b], r1 = bucket_start[b + 1];
      std::memset(local, 0, sizeof(std::int32_t) * width);
      std::int32_t ids[2];
      for (std::int64_t r = r0; r < r1; ++r) {
        std::memcpy(ids, records + static_cast<std::size_t>(r) * kWidth, sizeof ids);
        ++local[ids[1] - c0];
      }
      cursors_of_groups(local, width, 1, 0, width, r0, start + c0);
      for (std::int64_t r = r0; r < r1; ++r) {
        const double* e = records + static_cast<std::size_t>(r) * kWidth;
        std::memcpy(ids, e, sizeof ids);
        const std::int32_t a = local[ids[1] - c0]++;
        perm[a] = ids[0];
        sorted_cell[a] = ids[1];
        for (int d = 0; d < Dim; ++d) xs[d * n + a] = e[1 + d];
        if constexpr (kH) hs[a] = e[1 + Dim];
      }
    }
  }
}

}  // namespace

template <int Dim>
void build_run_grid(const double* x, const double* h, std::int64_t n, const Bounds& bounds,
                    const PartBounds& part_bounds, int parts, bool local, RunGrid& g) {
  const CellMap<Dim> map(bounds, g);
  if (local) {
    sort_in_one_pass<Dim>(x, h, n, map, parts, part_bounds, g);
  } else if (h != nullptr) {
    sort_in_two_passes<Dim, true>(x, h, n, map, parts, g);
  } else {
    sort_in_two_passes<Dim, false>(x, h, n, map, parts, g);
  }
}

template bool index_order_is_local<1>(const double*, std::int64_t, const Bounds&, const RunGrid&);
template bool index_order_is_local<2>(const double*, std::int64_t, const Bounds&, const RunGrid&);
template bool index_order_is_local<3>(const double*, std::int64_t, const Bounds&, const RunGrid&);
template void build_run_grid<1>(const double*, const double*, std::int64_t, const Bounds&,
                                const PartBounds&, int, bool, RunGrid&);
template void build_run_grid<2>(const double*, const double*, std::int64_t, const Bounds&,
                                const PartBounds&, int, bool, RunGrid&);
template void build_run_grid<3>(const double*, const double*, std::int64_t, const Bounds&,
                                const PartBounds&, int, bool, RunGrid&);

}  // namespace bgrid::detail
