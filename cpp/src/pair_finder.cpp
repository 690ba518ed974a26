// PairFinder: argument and input checks, the grid layout, and the dispatch of the search
// (pipelined_search.hpp).
#include "bgrid/pair_finder.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <new>

#include "bgrid/kernel.hpp"
#include "bounding_grid.hpp"
#include "buffer.hpp"
#include "canonical_rows.hpp"
#include "cell_order.hpp"
#include "exact_radius.hpp"
#include "grid_layout.hpp"
#include "input_scan.hpp"
#include "parallel.hpp"
#include "pipelined_search.hpp"
#include "run_grid.hpp"
#include "simd_isa.hpp"

namespace bgrid {
namespace {

using detail::Bounds;
using detail::Buffer;
using detail::GridLayout;
using detail::SearchInput;
using detail::SearchOutput;

// The input scans and the grids run on several threads from the size the search does on.
constexpr std::int64_t kParallelGridMin = detail::kParallelMin;

// The caller's coordinates x(dim, n), column-major as Fortran stores them: column j is particle
// j + 1.
template <int Dim>
using CoordinateView = Eigen::Map<const Eigen::Matrix<double, Dim, Eigen::Dynamic>>;

const char* describe_nonfinite(double v) {
  if (std::isnan(v)) return "NaN";
  return v > 0 ? "+Inf" : "-Inf";
}

}  // namespace

struct PairFinder::Impl {
  std::array<std::array<int, 3>, 3> requested{};  // per dim; all 0 = automatic
  bool pairs_only = false;
  Order order = Order::kCanonical;
  int thread_setting = 0;  // 0 = the OpenMP default
  char error[256] = {0};
  std::array<int, 3> used{0, 0, 0};
  std::int64_t required = 0;

  detail::GridStorage grid;
  detail::RunGrid runs;  // the any-order search's grid
  detail::SearchScratch search_scratch;
  Buffer<double> scan_results;
  Buffer<bool> scan_flags;
  Buffer<double> cell_x, cell_h;  // cell order: the coordinates and h in the grid's numbering
  Buffer<int> cell_counts;        // cell order: countiac by the grid's numbering
  // The canonical order from a search in cell order: the pairs in cell order, then gathered.
  Buffer<std::int32_t> cell_rows;
  Buffer<std::int64_t> cell_row_begin, cell_sums;
  Buffer<int> cell_pair_j;
  Buffer<double> cell_w, cell_dwdx;
  std::int64_t cell_capacity = 0;  // pairs the cell-order list has room for
  detail::RowScratch row_scratch;  // the canonical order from the any-order search

  Status fail(Status s, const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(error, sizeof error, format, args);
    va_end(args);
    return s;
  }

  double bytes() const {
    return grid.bytes() + runs.bytes() +
           static_cast<double>(search_scratch.bytes() + scan_results.bytes() + scan_flags.bytes() +
                               cell_x.bytes() + cell_h.bytes() + cell_counts.bytes() +
                               cell_rows.bytes() + cell_row_begin.bytes() + cell_sums.bytes() +
                               cell_pair_j.bytes() + cell_w.bytes() + cell_dwdx.bytes() +
                               row_scratch.bytes());
  }

  Status check_arguments(const Particles& p, int skf, const PairList& out) {
    if (p.dim < 1 || p.dim > 3)
      return fail(Status::kInvalidArgument, "dim = %d is not 1, 2 or 3", p.dim);
    if (p.n < 0) return fail(Status::kInvalidArgument, "n = %d is negative", p.n);
    if (p.nh != 1 && p.nh != p.n)
      return fail(Status::kInvalidArgument, "nh = %d is neither 1 nor n = %d", p.nh, p.n);
    if (skf < 1 || skf > 3) return fail(Status::kInvalidArgument, "skf = %d is not 1, 2 or 3", skf);
    if (out.capacity < 0)
      return fail(Status::kInvalidArgument, "max_interaction = %d is negative", out.capacity);
    if (p.n > 0 && p.x == nullptr) return fail(Status::kInvalidArgument, "x is NULL");
    if (p.n > 0 && p.h == nullptr) return fail(Status::kInvalidArgument, "h is NULL");
    if (p.n > 0 && out.countiac == nullptr)
      return fail(Status::kInvalidArgument, "countiac is NULL");
    if (out.capacity > 0 && (out.pair_i == nullptr || out.pair_j == nullptr))
      return fail(Status::kInvalidArgument, "pair_i or pair_j is NULL");
    if (out.capacity > 0 && !pairs_only && (out.w == nullptr || out.dwdx == nullptr))
      return fail(Status::kInvalidArgument, "w or dwdx is NULL (allowed in pairs-only mode only)");
    return Status::kOk;
  }

  // The bounding box, after checking that every coordinate is finite; in parallel for large n.
  // X is the caller's x(dim, n) as it is laid out in Fortran.
  template <int Dim>
  Status scan_coordinates(const CoordinateView<Dim>& X, int threads, Bounds& b) {
    using Point = Eigen::Array<double, Dim, 1>;
    const std::int64_t n = X.cols();
    const int parts = n >= kParallelGridMin ? threads : 1;
    double* part_bounds = scan_results.ensure(static_cast<std::size_t>(parts) * 2 * Dim);
    bool* part_ok = scan_flags.ensure(static_cast<std::size_t>(2 * parts));
    bool* part_increasing = part_ok + parts;
#pragma omp parallel num_threads(parts)
    for (int part = detail::thread_index(); part < parts; part += detail::team_size()) {
      std::int64_t j0, j1;
      detail::split_range(n, parts, part, j0, j1);
      Eigen::Map<Point> lo(part_bounds + part * 2 * Dim), hi(part_bounds + part * 2 * Dim + Dim);
      if (j1 <= j0) {
        lo = hi = X.col(0).array();
        part_ok[part] = true;
        part_increasing[part] = Dim == 1;
      } else {
        part_ok[part] = detail::coordinate_bounds<Dim>(detail::active_isa(), X.data(), j0, j1,
                                                       lo.data(), hi.data(), part_increasing[part]);
      }
    }
    // Finiteness first: a NaN must not reach a comparison (it would raise "invalid").
    for (int part = 0; part < parts; ++part) {
      if (part_ok[part]) continue;
      for (std::int64_t j = 0; j < n; ++j)
        for (int d = 0; d < Dim; ++d)
          if (!std::isfinite(X(d, j)))
            return fail(Status::kNonFiniteCoordinate, "particle %lld: x(%d) is %s",
                        static_cast<long long>(j + 1), d + 1, describe_nonfinite(X(d, j)));
    }
    Point lo = X.col(0).array(), hi = lo;
    for (int part = 0; part < parts; ++part) {
      lo = lo.min(Eigen::Map<const Point>(part_bounds + part * 2 * Dim));
      hi = hi.max(Eigen::Map<const Point>(part_bounds + part * 2 * Dim + Dim));
    }
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] = lo[d];
      b.hi[d] = hi[d];
    }
    b.max_abs = std::max(lo.abs().maxCoeff(), hi.abs().maxCoeff());
    b.increasing = std::all_of(part_increasing, part_increasing + parts, [](bool v) { return v; });
    return Status::kOk;
  }

  // The bounds of each part of the last scan_coordinates, which splits the particles into parts
  // as the grids' builds do (the same count of parts, from the same threads and n).
  template <int Dim>
  detail::PartBounds scanned_parts() const {
    detail::PartBounds b;
    b.lo = scan_results.data();
    b.hi = scan_results.data() + Dim;
    b.step = 2 * Dim;
    return b;
  }

  // Checks the smoothing lengths; finds the largest and whether they are all equal.
  Status scan_smoothing_lengths(const Particles& p, double& hmax, bool& uniform) {
    const auto describe = [](double v) -> const char* {
      return std::isnan(v) ? "is NaN" : (std::isinf(v) ? (v > 0 ? "is +Inf" : "is -Inf") : nullptr);
    };
    if (p.nh == 1) {
      const double v = p.h[0];
      if (!std::isfinite(v) || !(v > 0.0)) {
        if (describe(v) != nullptr)
          return fail(Status::kInvalidSmoothingLength, "h (one for all particles) %s", describe(v));
        return fail(Status::kInvalidSmoothingLength,
                    "h (one for all particles) = %g is not positive", v);
      }
      hmax = v;
      uniform = true;
      return Status::kOk;
    }
    const double h0 = p.h[0];
    bool valid = true, equal = true;
    detail::smoothing_lengths(detail::active_isa(), p.h, 0, p.n, h0, hmax, valid, equal);
    if (!valid) {
      for (std::int64_t j = 0; j < p.n; ++j) {
        const double v = p.h[j];
        if (std::isfinite(v) && v > 0.0) continue;
        if (describe(v) != nullptr)
          return fail(Status::kInvalidSmoothingLength, "particle %lld: h %s",
                      static_cast<long long>(j + 1), describe(v));
        return fail(Status::kInvalidSmoothingLength, "particle %lld: h = %g is not positive",
                    static_cast<long long>(j + 1), v);
      }
    }
    // Equal h give hbar = (h + h)/2 = h exactly unless h + h overflows (from 2^1023 on); then
    // the uniform search makes the same decisions and kernel calls as the per-pair one, only
    // faster.
    uniform = equal && h0 < 0x1p1023;
    return Status::kOk;
  }

  // The grid for the particles X with the largest support radius `radius`: the layout planned
  // for them, coarsened until build_grid accepts it. Records the divisions in `used`.
  template <int Dim>
  void build_grid(const CoordinateView<Dim>& X, const Bounds& bounds, double radius, int threads) {
    const std::int64_t n = X.cols();
    const int grid_parts = n >= kParallelGridMin ? threads : 1;
    const std::array<int, 3>& req = requested[Dim - 1];
    const bool automatic =
        std::all_of(req.begin(), req.begin() + Dim, [](int v) { return v == 0; });
    GridLayout layout =
        detail::plan_layout(Dim, n, bounds, radius, automatic ? nullptr : req.data());
    const std::int64_t max_cells = detail::max_cells(n);
    const detail::PartBounds part_bounds = scanned_parts<Dim>();
    for (;;) {
      detail::choose_axis_order(Dim, X.data(), n, layout);
      double needed = 0.0;
      if (detail::build_grid<Dim>(X.data(), n, layout, max_cells, grid_parts, part_bounds,
                                  detail::GridOrder::kAuto, grid, needed))
        break;
      detail::coarsen_layout(Dim, bounds, needed, max_cells, layout);
    }
    for (int d = 0; d < Dim; ++d) used[d] = layout.n[d];
  }

  // The canonical order on a cell-ordered bounding grid (a numbering that does not follow space,
  // with divisions set by the caller or too spread for the run grid): the search in cell order
  // writes its pairs into the finder's own list (grown, and the search repeated, when they do
  // not fit; then kept for later calls), and they are gathered into the caller's arrays row by
  // row in the caller's order. Returns the pair count.
  template <int Dim>
  std::int64_t canonical_from_cells(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                                    int* counts, detail::SearchOptions options, int parts) {
    const bool kernel = !pairs_only;
    options.rows = cell_rows.ensure(n);
    std::int64_t total = 0;
    for (;;) {
      SearchOutput cell;
      cell.capacity = cell_capacity;
      cell.pair_j = cell_pair_j.ensure(cell_capacity);
      cell.w = kernel ? cell_w.ensure(cell_capacity) : nullptr;
      cell.dwdx =
          kernel ? cell_dwdx.ensure(static_cast<std::size_t>(cell_capacity) * Dim) : nullptr;
      total = detail::search_pairs<Dim>(in, n, cell, counts, options, search_scratch);
      if (total <= cell_capacity) break;
      cell_capacity = total + total / 8;
    }
    detail::CellOrderPairs cell;
    cell.rows = cell_rows.data();
    cell.row_begin = cell_row_begin.ensure(n + 1);
    cell.pair_j = cell_pair_j.data();
    cell.w = kernel ? cell_w.data() : nullptr;
    cell.dwdx = kernel ? cell_dwdx.data() : nullptr;
    std::int64_t* sums = cell_sums.ensure(parts + 1);
    // Nothing is written when the pairs do not fit: the count is all the caller gets then.
    if (total > out.capacity) return total;
    return detail::gather_rows<Dim>(cell, grid.rank.data(), n, parts,
                                    n >= detail::kStreamingStoresMin, sums, out.pair_i, out.pair_j,
                                    kernel ? out.w : nullptr, kernel ? out.dwdx : nullptr);
  }

  // The caller's arrays as the search writes them.
  static SearchOutput search_output(const PairList& out) {
    SearchOutput so;
    so.capacity = out.capacity;
    so.pair_i = out.pair_i;
    so.pair_j = out.pair_j;
    so.w = out.w;
    so.dwdx = out.dwdx;
    return so;
  }

  detail::SearchOptions search_options(KernelType kind, bool uniform, int threads) const {
    detail::SearchOptions options;
    options.kind = kind;
    options.uniform = uniform;
    options.pairs_only = pairs_only;
    options.threads = threads;
    return options;
  }

  // The particles sorted into the run grid planned in `runs` (run_grid.hpp), and the search's
  // input on it (`local`: index_order_is_local).
  template <int Dim>
  SearchInput prepare_runs(const Particles& p, double scale, bool uniform, int parts,
                           const Bounds& bounds, bool local) {
    const std::int64_t n = p.n;
    detail::build_run_grid<Dim>(p.x, uniform ? nullptr : p.h, n, bounds, scanned_parts<Dim>(),
                                parts, local, runs);
    for (int d = 0; d < Dim; ++d) used[d] = runs.n[d];
    SearchInput in;
    for (int d = 0; d < Dim; ++d) in.axis[d] = runs.xs.data() + static_cast<std::size_t>(d) * n;
    in.filter.h = uniform ? p.h : runs.hs.data();
    in.filter.scale = scale;
    in.filter.threshold =
        uniform ? detail::sqrt_threshold(detail::support_radius(scale, p.h[0])) : 0.0;
    in.h0 = p.h[0];
    in.run_cell = runs.sorted_cell.data();
    in.run_perm = runs.perm.data();
    in.start = runs.start.data();
    in.row = Dim >= 2 ? runs.stride[1] : 0;
    in.plane = Dim >= 3 ? runs.stride[2] : 0;
    return in;
  }

  // Any order on the run grid planned in `runs`: the search of the particles' half stencils,
  // and countiac back in the caller's numbering.
  template <int Dim>
  Status find_any_on_runs(const Particles& p, KernelType kind, double scale, bool uniform,
                          int threads, const Bounds& bounds, PairList& out) {
    const std::int64_t n = p.n;
    const int parts = n >= kParallelGridMin ? threads : 1;
    const bool local = detail::index_order_is_local<Dim>(p.x, n, bounds, runs);
    const SearchInput in = prepare_runs<Dim>(p, scale, uniform, parts, bounds, local);
    int* counts = zeroed_cell_counts(n);
    const SearchOutput so = search_output(out);
    detail::SearchOptions options = search_options(kind, uniform, threads);
    const std::int64_t total = detail::search_runs<Dim>(in, n, so, counts, options, search_scratch);
    detail::scatter_counts(counts, runs.perm.data(), n, parts, out.countiac);
    return finish(total, out);
  }

  // countiac by the run grid's numbering, zeroed.
  int* zeroed_cell_counts(std::int64_t n) {
    int* counts = cell_counts.ensure(n);
    std::fill(counts, counts + n, 0);
    return counts;
  }

  // The canonical order for particles numbered in increasing x (1-D): the run grid's stable sort
  // leaves them where they are (its numbering is the caller's), so each particle's partners in
  // its half stencil come after it and in increasing index, and the any-order search in cell
  // order is the canonical one; it counts straight into countiac. Should the sort have moved a
  // particle after all, the search by rows serves.
  template <int Dim>
  Status find_canonical_in_cell_order(const Particles& p, KernelType kind, double scale,
                                      bool uniform, int threads, const Bounds& bounds,
                                      PairList& out) {
    const std::int64_t n = p.n;
    const int parts = n >= kParallelGridMin ? threads : 1;
    const SearchInput in = prepare_runs<Dim>(p, scale, uniform, parts, bounds, true);
    if (!runs.in_place)
      return find_canonical_on_runs<Dim>(p, kind, scale, uniform, threads, bounds, out);
    const SearchOutput so = search_output(out);
    detail::SearchOptions options = search_options(kind, uniform, threads);
    options.caller_order = true;
    options.zero_counts = true;
    const std::int64_t total =
        detail::search_runs<Dim>(in, n, so, out.countiac, options, search_scratch);
    return finish(total, out);
  }

  // The canonical order on the run grid, for a numbering that does not follow space
  // (canonical_rows.hpp): the pairs of the any-order search, without kernel values, into the
  // finder's own list (grown, and the search repeated, when they do not fit; then kept for
  // later calls); then moved into their rows of the caller's arrays, and the rows sorted and
  // filled. Nothing is written when the pairs do not fit the caller's arrays.
  template <int Dim>
  Status find_canonical_on_runs(const Particles& p, KernelType kind, double scale, bool uniform,
                                int threads, const Bounds& bounds, PairList& out) {
    const std::int64_t n = p.n;
    const int parts = n >= kParallelGridMin ? threads : 1;
    // The numbering does not follow space (or the sort of find_canonical_in_cell_order moved
    // particles): the two-pass sort.
    const SearchInput in = prepare_runs<Dim>(p, scale, uniform, parts, bounds, false);
    int* counts = zeroed_cell_counts(n);
    detail::SearchOptions options = search_options(kind, uniform, threads);
    options.pairs_only = true;
    detail::RowScratch& rs = row_scratch;
    rs.ensure_parts(threads);
    SearchOutput* outputs = rs.outputs.data();
    std::int64_t* found = rs.totals.data();
    std::int64_t total = 0;
    int nparts = 0;
    for (;;) {
      for (int u = 0; u < threads; ++u) {
        detail::RowScratch::Part& part = rs.parts[u];
        outputs[u].capacity = std::min<std::int64_t>(part.capacity, out.capacity);
        outputs[u].pair_i = part.pair_i.ensure(part.capacity);
        outputs[u].pair_j = part.pair_j.ensure(part.capacity);
      }
      nparts =
          detail::search_runs_in_parts<Dim>(in, n, outputs, found, counts, options, search_scratch);
      total = 0;
      bool fits = true;
      for (int u = 0; u < nparts; ++u) {
        total += found[u];
        fits = fits && found[u] <= outputs[u].capacity;
      }
      if (fits || total > out.capacity) break;
      for (int u = 0; u < nparts; ++u) {
        detail::RowScratch::Part& part = rs.parts[u];
        if (found[u] > outputs[u].capacity)
          part.capacity = std::min<std::int64_t>(found[u] + found[u] / 8, out.capacity);
      }
      std::fill(counts, counts + n, 0);
    }
    for (int u = 0; u < nparts; ++u) rs.parts[u].pairs = found[u];
    detail::scatter_counts(counts, runs.perm.data(), n, parts, out.countiac);
    if (total <= out.capacity) {
      detail::place_rows(nparts, n, parts, rs, out.pair_j);
      const SearchOutput so = search_output(out);
      detail::fill_rows<Dim>(p.x, uniform ? nullptr : p.h, p.h[0], kind, !pairs_only, n,
                             rs.row_start.data(), parts, n >= detail::kStreamingStoresMin, so);
    }
    return finish(total, out);
  }

  // The outcome of a search of `total` pairs.
  Status finish(std::int64_t total, PairList& out) {
    required = total;
    out.niac = static_cast<int>(std::min<std::int64_t>(total, INT_MAX));
    if (total > out.capacity)
      return fail(Status::kCapacityExceeded,
                  "%lld pairs do not fit in max_interaction = %d; retry with at least %lld",
                  static_cast<long long>(total), out.capacity, static_cast<long long>(total));
    return Status::kOk;
  }

  template <int Dim>
  Status find_dim(const Particles& p, int skf, PairList& out) {
    const std::int64_t n = p.n;
    const int threads = thread_setting > 0 ? thread_setting : detail::default_threads();
    const CoordinateView<Dim> X(p.x, Dim, n);
    Bounds bounds;
    if (Status s = scan_coordinates<Dim>(X, threads, bounds); s != Status::kOk) return s;
    double hmax = 0.0;
    bool uniform = false;
    if (Status s = scan_smoothing_lengths(p, hmax, uniform); s != Status::kOk) return s;

    used = {1, 1, 1};
    if (n == 1) {
      out.countiac[0] = 0;
      out.niac = 0;
      return Status::kOk;
    }

    const KernelType kind = static_cast<KernelType>(skf);
    const double scale = support_scale(kind);
    // With automatic divisions the run grid serves any order, and the canonical order too when
    // the caller's numbering does not follow space (then the bounding grid's search in that
    // order would miss the cache at every step), or when in 1-D it runs in increasing x (then
    // the run grid's cell order is the caller's order, and its search costs what any order
    // does). Otherwise, or when the run grid would be too large, the bounding grid.
    const std::array<int, 3>& req = requested[Dim - 1];
    const bool automatic =
        std::all_of(req.begin(), req.begin() + Dim, [](int v) { return v == 0; });
    const double reach =
        detail::conservative_reach(detail::support_radius(scale, hmax), bounds.max_abs);
    if (automatic && detail::plan_run_grid(Dim, bounds, reach, detail::max_cells(n), runs)) {
      if (order == Order::kAny)
        return find_any_on_runs<Dim>(p, kind, scale, uniform, threads, bounds, out);
      if (Dim == 1 && bounds.increasing)
        return find_canonical_in_cell_order<Dim>(p, kind, scale, uniform, threads, bounds, out);
      if (!detail::index_order_is_local<Dim>(p.x, n, bounds, runs))
        return find_canonical_on_runs<Dim>(p, kind, scale, uniform, threads, bounds, out);
    }
    build_grid<Dim>(X, bounds, detail::support_radius(scale, hmax), threads);

    // In cell order the search reads copies in the grid's numbering and counts by it.
    const int parts = n >= kParallelGridMin ? threads : 1;
    const double* xs = X.data();
    const double* hs = p.h;
    // Every path writes all of countiac: a search in the caller's order counts into it, one in
    // cell order (and the run grid's) counts by cell order and scatters the counts.
    int* counts = out.countiac;
    if (grid.cell_ordered) {
      double* cx = cell_x.ensure(static_cast<std::size_t>(n) * Dim);
      double* ch = uniform ? nullptr : cell_h.ensure(n);
      detail::gather_cell_order<Dim>(X.data(), uniform ? nullptr : p.h, grid.perm.data(), n, parts,
                                     cx, ch);
      xs = cx;
      if (!uniform) hs = ch;
      counts = cell_counts.ensure(n);
    }
    SearchInput in;
    in.filter.x = xs;
    in.filter.h = hs;
    in.filter.scale = scale;
    in.filter.threshold =
        uniform ? detail::sqrt_threshold(detail::support_radius(scale, p.h[0])) : 0.0;
    in.filter.outer = grid.outer.data();
    in.h0 = p.h[0];
    in.inner = grid.inner.data();
    in.pos = grid.pos.data();
    in.end = grid.end.data();
    const SearchOutput so = search_output(out);
    detail::SearchOptions options = search_options(kind, uniform, threads);
    options.perm = grid.cell_ordered ? grid.perm.data() : nullptr;
    options.zero_counts = true;  // the search clears counts
    std::int64_t total;
    if (grid.cell_ordered && order == Order::kCanonical) {
      total = canonical_from_cells<Dim>(in, n, so, counts, options, parts);
    } else {
      total = detail::search_pairs<Dim>(in, n, so, counts, options, search_scratch);
    }
    if (grid.cell_ordered) detail::scatter_counts(counts, grid.perm.data(), n, parts, out.countiac);
    return finish(total, out);
  }

  Status find(const Particles& p, int skf, PairList& out) {
    error[0] = '\0';
    required = 0;
    if (Status s = check_arguments(p, skf, out); s != Status::kOk) return s;
    if (p.n == 0) {
      used = {1, 1, 1};
      out.niac = 0;
      return Status::kOk;
    }
    switch (p.dim) {
      case 1:
        return find_dim<1>(p, skf, out);
      case 2:
        return find_dim<2>(p, skf, out);
      default:
        return find_dim<3>(p, skf, out);
    }
  }
};

PairFinder::PairFinder() : impl_(new Impl) {}
PairFinder::~PairFinder() = default;
PairFinder::PairFinder(PairFinder&&) noexcept = default;
PairFinder& PairFinder::operator=(PairFinder&&) noexcept = default;

Status PairFinder::set_divisions(int dim, const int* divisions) noexcept {
  if (dim < 1 || dim > 3)
    return impl_->fail(Status::kInvalidArgument, "dim = %d is not 1, 2 or 3", dim);
  if (divisions == nullptr) return impl_->fail(Status::kInvalidArgument, "divisions is NULL");
  int zeros = 0;
  for (int d = 0; d < dim; ++d) {
    if (divisions[d] < 0)
      return impl_->fail(Status::kInvalidArgument, "divisions(%d) = %d is negative", d + 1,
                         divisions[d]);
    zeros += divisions[d] == 0;
  }
  if (zeros != 0 && zeros != dim)
    return impl_->fail(Status::kInvalidArgument, "divisions must be all 0 (automatic) or all >= 1");
  std::array<int, 3>& req = impl_->requested[dim - 1];
  req = {0, 0, 0};
  for (int d = 0; d < dim; ++d) req[d] = divisions[d];
  impl_->error[0] = '\0';
  return Status::kOk;
}

void PairFinder::set_pairs_only(bool on) noexcept {
  impl_->pairs_only = on;
}

void PairFinder::set_order(Order order) noexcept {
  impl_->order = order;
}

Status PairFinder::set_threads(int threads) noexcept {
  if (threads < 0)
    return impl_->fail(Status::kInvalidArgument, "threads = %d is negative", threads);
  impl_->thread_setting = threads;
  impl_->error[0] = '\0';
  return Status::kOk;
}

Status PairFinder::find(const Particles& particles, int skf, PairList& out) noexcept {
  // divisions_used() reports the last successful call: a call that fails after its grid was
  // built (too small arrays, out of memory) puts back the divisions it replaced.
  const std::array<int, 3> last_used = impl_->used;
  Status s;
  try {
    s = impl_->find(particles, skf, out);
  } catch (const std::bad_alloc&) {
    s = impl_->fail(Status::kOutOfMemory, "out of memory (the finder holds %.0f bytes)",
                    impl_->bytes());
  } catch (...) {
    s = impl_->fail(Status::kInternalError, "internal error");
  }
  if (s != Status::kOk) impl_->used = last_used;
  return s;
}

const char* PairFinder::last_error() const noexcept {
  return impl_->error;
}

std::array<int, 3> PairFinder::divisions_used() const noexcept {
  return impl_->used;
}

double PairFinder::memory_bytes() const noexcept {
  return impl_->bytes();
}

std::int64_t PairFinder::required_pairs() const noexcept {
  return impl_->required;
}

}  // namespace bgrid
