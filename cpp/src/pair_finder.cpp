// PairFinder: argument and input checks, the grid layout, and the dispatch of the search to its
// (dimension, kernel, h form, output) instantiation, serial or parallel.
#include "bgrid/pair_finder.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <memory>
#include <new>

#include "bounding_grid.hpp"
#include "buffer.hpp"
#include "exact_radius.hpp"
#include "grid_layout.hpp"
#include "input_scan.hpp"
#include "pair_search.hpp"
#include "parallel.hpp"
#include "simd_isa.hpp"
#include "work_split.hpp"

namespace bgrid {
namespace {

using detail::Bounds;
using detail::Buffer;
using detail::GridLayout;
using detail::SearchInput;
using detail::SearchOutput;

// Below this many particles the search runs on one thread: a parallel region costs more than
// it saves. The output does not depend on it.
constexpr std::int64_t kParallelSearchMin = 20000;
constexpr std::int64_t kParallelGridMin = 50000;

// From this many particles on, the pair list is far larger than the caches and is written with
// streaming stores (see stream_store.hpp).
constexpr std::int64_t kStreamingStoresMin = 1 << 17;

// The parallel search splits the particles into blocks, weighs them by their candidates (from
// every kWeightSample-th particle, plus kParticleWork per particle) and gives each thread a
// contiguous range of blocks (work_split.hpp). kCountCost[dim-1] is the time of counting a range
// relative to filling it, measured on lattices (the counting filter stores nothing and evaluates
// no kernel; the fill's share of kernel work per candidate grows with the dimension).
constexpr std::int64_t kMinBlock = 1024;
constexpr int kBlocksPerThread = 64;
constexpr std::int64_t kWeightSample = 8;
constexpr std::int64_t kParticleWork = 8;
constexpr double kCountCost[3] = {0.15, 0.3, 0.4};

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
  int thread_setting = 0;  // 0 = the OpenMP default
  char error[256] = {0};
  std::array<int, 3> used{0, 0, 0};
  std::int64_t required = 0;

  detail::GridStorage grid;
  Buffer<int> private_counts;
  Buffer<std::int64_t> block_pairs;
  Buffer<double> scan_results;
  Buffer<bool> scan_flags;
  std::unique_ptr<std::atomic<std::int64_t>[]> published;  // per thread: a count, -1 until known
  int published_size = 0;

  Status fail(Status s, const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(error, sizeof error, format, args);
    va_end(args);
    return s;
  }

  double bytes() const {
    return grid.bytes() + static_cast<double>(private_counts.bytes() + block_pairs.bytes() +
                                              scan_results.bytes() + scan_flags.bytes());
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
    bool* part_ok = scan_flags.ensure(static_cast<std::size_t>(parts));
#pragma omp parallel num_threads(parts)
    for (int part = detail::thread_index(); part < parts; part += detail::team_size()) {
      std::int64_t j0, j1;
      detail::split_range(n, parts, part, j0, j1);
      Eigen::Map<Point> lo(part_bounds + part * 2 * Dim), hi(part_bounds + part * 2 * Dim + Dim);
      if (j1 <= j0) {
        lo = hi = X.col(0).array();
        part_ok[part] = true;
      } else {
        part_ok[part] = detail::coordinate_bounds<Dim>(detail::active_isa(), X.data(), j0, j1,
                                                       lo.data(), hi.data());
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
    return Status::kOk;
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

  template <int Dim, KernelType Kind, bool kUniform, bool kKernel>
  std::int64_t search(const SearchInput& in, std::int64_t n, const SearchOutput& out, int* countiac,
                      int threads) {
    using Writer = detail::WriteSink<Dim, Kind, kUniform, kKernel>;
    const detail::Isa isa = detail::active_isa();
    const bool stream = n >= kStreamingStoresMin;
    if (threads <= 1 || n < kParallelSearchMin) {
      Writer sink(in, out, countiac, 0, stream);
      detail::scan_particles<Dim, kUniform>(isa, in, 0, n, sink);
      sink.finish();
      return sink.k;
    }

    // Pipelined over contiguous ranges of particles (see work_split.hpp): thread 0 fills the
    // first range right away; thread t counts range t-1, waits for the counts of the ranges
    // before it, and fills range t at the offset they give. Each thread adds its pairs to its
    // own part of countiac (thread 0 to countiac itself), summed at the end.
    const std::int64_t blocks = std::max<std::int64_t>(
        threads, std::min<std::int64_t>(n / kMinBlock, threads * kBlocksPerThread));
    std::int64_t* prefix =
        block_pairs.ensure(static_cast<std::size_t>(blocks) + 1 + 3 * (threads + 1));
    std::int64_t* bounds = prefix + blocks + 1;   // per thread: first block
    std::int64_t* begins = bounds + threads + 1;  // per thread: first particle
    std::int64_t* filled = begins + threads + 1;  // per thread: end of its pairs
    int* priv = private_counts.ensure(static_cast<std::size_t>(threads - 1) * n);
    if (published_size < threads) {
      published.reset(new std::atomic<std::int64_t>[threads]);
      published_size = threads;
    }
    std::atomic<std::int64_t>* counted = published.get();
    int team_used = 1;
#pragma omp parallel num_threads(threads)
    {
      const int t = detail::thread_index(), team = detail::team_size();
      // Work per block, from a sample of its particles: candidates plus a per-particle cost.
#pragma omp for schedule(static)
      for (std::int64_t b = 0; b < blocks; ++b) {
        std::int64_t i0, i1, work = 0;
        detail::split_range(n, static_cast<int>(blocks), static_cast<int>(b), i0, i1);
        for (std::int64_t i = i0; i < i1; i += kWeightSample)
          work += in.end[in.inner[i]] - in.pos[i] - 1 + kParticleWork;
        prefix[b + 1] = work;
      }
#pragma omp single
      {
        team_used = team;
        prefix[0] = 0;
        for (std::int64_t b = 0; b < blocks; ++b) prefix[b + 1] += prefix[b];
        detail::split_pipelined(prefix, blocks, team, kCountCost[Dim - 1], bounds);
        for (int u = 0; u <= team; ++u) {
          std::int64_t i1;
          detail::split_range(n, static_cast<int>(blocks), static_cast<int>(bounds[u]), begins[u],
                              i1);
        }
        for (int u = 0; u < team; ++u) counted[u].store(-1, std::memory_order_relaxed);
      }
      const std::int64_t begin = begins[t], stop = begins[t + 1];
      std::int64_t offset = 0;
      if (t > 0) {
        counted[t - 1].store(detail::count_pairs<Dim, kUniform>(isa, in, begins[t - 1], begin),
                             std::memory_order_release);
        for (int u = 0; u < t; ++u) {
          std::int64_t c;
          while ((c = counted[u].load(std::memory_order_acquire)) < 0) {
          }
          offset += c;
        }
      }
      int* counts = t == 0 ? countiac : priv + static_cast<std::size_t>(t - 1) * n;
      if (t > 0) std::fill(counts + begin, counts + n, 0);
      Writer sink(in, out, counts, offset, stream);
      detail::scan_particles<Dim, kUniform>(isa, in, begin, stop, sink);
      sink.finish();
      filled[t] = sink.k;
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        int sum = countiac[i];
        for (int u = 1; u < team && begins[u] <= i; ++u)
          sum += priv[static_cast<std::size_t>(u - 1) * n + i];
        countiac[i] = sum;
      }
    }
    return filled[team_used - 1];
  }

  template <int Dim, KernelType Kind>
  std::int64_t search_kind(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                           int* countiac, int threads, bool uniform) {
    if (uniform) {
      return pairs_only ? search<Dim, Kind, true, false>(in, n, out, countiac, threads)
                        : search<Dim, Kind, true, true>(in, n, out, countiac, threads);
    }
    return pairs_only ? search<Dim, Kind, false, false>(in, n, out, countiac, threads)
                      : search<Dim, Kind, false, true>(in, n, out, countiac, threads);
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

    std::fill(out.countiac, out.countiac + n, 0);
    used = {1, 1, 1};
    if (n == 1) {
      out.niac = 0;
      return Status::kOk;
    }

    const KernelType kind = static_cast<KernelType>(skf);
    const double scale = support_scale(kind);
    const int grid_parts = n >= kParallelGridMin ? threads : 1;

    const std::array<int, 3>& req = requested[Dim - 1];
    const bool automatic =
        std::all_of(req.begin(), req.begin() + Dim, [](int v) { return v == 0; });
    GridLayout layout = detail::plan_layout(Dim, n, bounds, detail::support_radius(scale, hmax),
                                            automatic ? nullptr : req.data());
    const std::int64_t max_cells = detail::max_cells(n);
    for (;;) {
      detail::choose_axis_order(Dim, X.data(), n, layout);
      double needed = 0.0;
      if (detail::build_grid<Dim>(X.data(), n, layout, max_cells, grid_parts, grid, needed)) break;
      detail::coarsen_layout(Dim, bounds, needed, max_cells, layout);
    }
    for (int d = 0; d < Dim; ++d) used[d] = layout.n[d];

    SearchInput in;
    in.filter.x = X.data();
    in.filter.h = p.h;
    in.filter.scale = scale;
    in.filter.threshold =
        uniform ? detail::sqrt_threshold(detail::support_radius(scale, p.h[0])) : 0.0;
    in.filter.outer = grid.outer.data();
    in.h0 = p.h[0];
    in.inner = grid.inner.data();
    in.pos = grid.pos.data();
    in.end = grid.end.data();
    SearchOutput so;
    so.capacity = out.capacity;
    so.pair_i = out.pair_i;
    so.pair_j = out.pair_j;
    so.w = out.w;
    so.dwdx = out.dwdx;

    std::int64_t total = 0;
    switch (kind) {
      case KernelType::kCubicSpline:
        total =
            search_kind<Dim, KernelType::kCubicSpline>(in, n, so, out.countiac, threads, uniform);
        break;
      case KernelType::kGaussian:
        total = search_kind<Dim, KernelType::kGaussian>(in, n, so, out.countiac, threads, uniform);
        break;
      case KernelType::kQuinticSpline:
        total =
            search_kind<Dim, KernelType::kQuinticSpline>(in, n, so, out.countiac, threads, uniform);
        break;
    }
    required = total;
    out.niac = static_cast<int>(std::min<std::int64_t>(total, INT_MAX));
    if (total > out.capacity)
      return fail(Status::kCapacityExceeded,
                  "%lld pairs do not fit in max_interaction = %d; retry with at least %lld",
                  static_cast<long long>(total), out.capacity, static_cast<long long>(total));
    return Status::kOk;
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
