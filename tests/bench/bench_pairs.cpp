// The pair-search benchmark: bgrid against the legacy direct_find and
// link_list of legacy_sph/src and against nanoflann's radius search, on identical point sets,
// all filling the same Liu pair-list arrays (pair_i, pair_j 1-based, w, dwdx(dim, .),
// countiac). Every result that is timed is verified against bgrid's: the same pairs in the same
// order and the same bits for direct_find and for bgrid on 2 threads and on every division
// count; the same sorted pair set, with the same bits of w and dwdx per pair, for link_list and
// nanoflann. A difference ends the program with exit status 1.
//
// The legacy routines are compiled per dimension (their param.inc fixes dim), so this file is
// built once per dimension: bgrid_bench_pairs_1d, _2d and _3d. Usage:
//
//   bgrid_bench_pairs_<d>d [--quick] [--set NAME]... [--methods LIST] [--pairs FILE]
//                          [--sweep FILE] [--limit S] [--prefix-target S] [--budget S]
//                          [--max-reps N] [--sweep-max-candidates C] [--cell-scalar] [--list]
//                          [--flags]
//
// --cell-scalar runs the cell list's scalar loops instead of its AVX2 ones. --list prints the names
// of this dimension's sets; --flags prints the table header comments (compiler flags and method
// notes). Without --pairs/--sweep the tables go to standard output; progress goes to standard
// error.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "bench_config.hpp"
#include "bench_flags_CXX.h"
#include "bench_flags_Fortran.h"
#include "bgrid/bgrid.h"
#include "bgrid/kernel.hpp"
#include "cell_list.hpp"
#include "point_sets.hpp"

// The library's count of the candidate pairs examined by the last find, when bgrid.h declares
// bgrid_candidates(); until then this fallback is the only candidate of the overload set (an
// exact match beats the ellipsis) and the tables show "-" for bgrid's candidates per pair.
namespace bench_fallback {
inline double bgrid_candidates(...) {
  return -1.0;
}
}  // namespace bench_fallback
using bench_fallback::bgrid_candidates;

// The legacy searches (tests/bench/legacy/legacy_bridge.f90), compiled with this dimension's
// param.inc.
extern "C" {
void bench_direct_find(const int* ntotal, const double* hsml, const double* x, int* niac,
                       int* pair_i, int* pair_j, double* w, double* dwdx, int* countiac);
void bench_link_list(const int* ntotal, const double* hsml, const double* x, int* niac, int* pair_i,
                     int* pair_j, double* w, double* dwdx, int* countiac);
void bench_set_grid_limits(const double* lower, const double* upper);
void bench_link_list_cells(const int* ntotal, const double* hsml, const double* x, int* ng,
                           int* reach, int* cell);
}

namespace {

using bgrid_bench::PointSet;
using Clock = std::chrono::steady_clock;

constexpr int kDim = BENCH_DIM;
constexpr int kSkf = 1;    // the cubic spline
constexpr int kScale = 2;  // its support, in h
using Kernel = bgrid::LiuKernel<kDim, bgrid::KernelType::kCubicSpline>;

const Clock::time_point g_start = Clock::now();

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

template <class... Args>
void progress(const char* format, Args... args) {
  std::fprintf(stderr, "[%7.1f s] ", seconds_since(g_start));
  std::fprintf(stderr, format, args...);
  std::fprintf(stderr, "\n");
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "bgrid_bench_pairs_%dd: FAILED: %s\n", kDim, message.c_str());
  std::exit(1);
}

struct Options {
  bool quick = false;
  std::vector<std::string> sets;  // empty: all of this dimension
  std::string methods =
      "bgrid,bgrid_any,sweep,direct_find,link_list,nanoflann,cell_any,cell_canonical";
  std::string pairs_file, sweep_file;
  double limit = 60.0;          // direct_find and link_list: time a call only if predicted below
  double prefix_target = 10.0;  // else time a prefix predicted to take about this long
  double budget = 10.0;         // timing budget per method and set (repetitions)
  int max_reps = 7;
  double sweep_budget = 1.0;
  double sweep_max_candidates = 2e9;  // skip division counts estimated above this
  int calibration_n = 2000;           // prefix for predicting the legacy searches' times

  bool wants(const std::string& method) const {
    const std::string list = "," + methods + ",";
    return list.find("," + method + ",") != std::string::npos;
  }
};

// ---------------------------------------------------------------------------------------------
// The Liu pair-list arrays, owned by the benchmark. They are allocated without initialisation
// (pages are touched only when written) and touched once before timing, so that no timed call
// pays for first-touch page faults.
struct PairArrays {
  std::int64_t capacity = 0;
  int n = 0;
  int niac = 0;
  std::unique_ptr<int[]> pair_i, pair_j, countiac;
  std::unique_ptr<double[]> w, dwdx;

  void allocate(std::int64_t cap, int particles) {
    if (cap == capacity && particles <= n && pair_i) return;
    capacity = std::max<std::int64_t>(cap, 1);
    n = std::max(particles, 1);
    pair_i.reset(new int[capacity]);
    pair_j.reset(new int[capacity]);
    w.reset(new double[capacity]);
    dwdx.reset(new double[capacity * kDim]);
    countiac.reset(new int[n]);
  }
  void touch(std::int64_t count) {
    count = std::min(count, capacity);
    std::memset(pair_i.get(), 0, sizeof(int) * count);
    std::memset(pair_j.get(), 0, sizeof(int) * count);
    std::memset(w.get(), 0, sizeof(double) * count);
    std::memset(dwdx.get(), 0, sizeof(double) * count * kDim);
    std::memset(countiac.get(), 0, sizeof(int) * n);
  }
  int cap_int() const { return static_cast<int>(std::min<std::int64_t>(capacity, 2147483647)); }
};

std::int64_t pair_key(int i, int j) {
  return (static_cast<std::int64_t>(i) << 32) | j;
}

std::string pair_text(const PairArrays& a, std::int64_t k) {
  return "(" + std::to_string(a.pair_i[k]) + ", " + std::to_string(a.pair_j[k]) + ")";
}

bool same_bits(const double* a, const double* b, std::size_t count) {
  return std::memcmp(a, b, sizeof(double) * count) == 0;
}

// The same pairs in the same order, the same bits of w and dwdx, the same countiac.
void verify_exact(const std::string& what, const PairArrays& ref, const PairArrays& b, int n) {
  if (ref.niac != b.niac)
    fail(what + ": " + std::to_string(b.niac) + " pairs, bgrid found " + std::to_string(ref.niac));
  for (std::int64_t k = 0; k < ref.niac; ++k) {
    if (ref.pair_i[k] != b.pair_i[k] || ref.pair_j[k] != b.pair_j[k])
      fail(what + ": pair " + std::to_string(k + 1) + " is " + pair_text(b, k) + ", bgrid's is " +
           pair_text(ref, k));
    if (!same_bits(&ref.w[k], &b.w[k], 1) ||
        !same_bits(&ref.dwdx[k * kDim], &b.dwdx[k * kDim], kDim))
      fail(what + ": w or dwdx of pair " + pair_text(b, k) + " differs from bgrid's in its bits");
  }
  for (int i = 0; i < n; ++i)
    if (ref.countiac[i] != b.countiac[i])
      fail(what + ": countiac(" + std::to_string(i + 1) + ") differs from bgrid's");
}

// The same sorted pair set, with the same bits of w and dwdx per pair, and the same countiac.
void verify_set(const std::string& what, const PairArrays& ref, const PairArrays& b, int n) {
  if (ref.niac != b.niac)
    fail(what + ": " + std::to_string(b.niac) + " pairs, bgrid found " + std::to_string(ref.niac));
  std::vector<std::int64_t> key(b.niac);
  std::vector<int> order(b.niac);
  for (int k = 0; k < b.niac; ++k) {
    key[k] = pair_key(b.pair_i[k], b.pair_j[k]);
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](int p, int q) { return key[p] < key[q]; });
  for (std::int64_t k = 0; k < ref.niac; ++k) {
    const int o = order[k];
    if (k > 0 &&
        pair_key(ref.pair_i[k - 1], ref.pair_j[k - 1]) >= pair_key(ref.pair_i[k], ref.pair_j[k]))
      fail(what + ": bgrid's reference list is not in canonical order");
    if (key[o] != pair_key(ref.pair_i[k], ref.pair_j[k]))
      fail(what + ": sorted pair " + std::to_string(k + 1) + " is " + pair_text(b, o) +
           ", bgrid's is " + pair_text(ref, k));
    if (!same_bits(&ref.w[k], &b.w[o], 1) ||
        !same_bits(&ref.dwdx[k * kDim], &b.dwdx[o * kDim], kDim))
      fail(what + ": w or dwdx of pair " + pair_text(b, o) + " differs from bgrid's in its bits");
  }
  for (int i = 0; i < n; ++i)
    if (ref.countiac[i] != b.countiac[i])
      fail(what + ": countiac(" + std::to_string(i + 1) + ") differs from bgrid's");
}

// ---------------------------------------------------------------------------------------------
// Timing: the median of repeated calls. A sample repeats a call that is shorter than 5 ms until
// it lasts that long. A first call under 1 s is a warm-up and is not counted; a longer one is
// the first sample. Repetitions fill the budget, between 1 and max_reps.
struct Timing {
  double median = 0.0;
  double min = 0.0;
  int reps = 0;
};

template <class Call>
Timing measure(Call&& call, double budget, int max_reps) {
  auto t0 = Clock::now();
  call();
  const double first = seconds_since(t0);
  std::vector<double> samples;
  if (first >= 1.0) samples.push_back(first);
  const int inner = first < 5e-3 ? static_cast<int>(std::ceil(5e-3 / std::max(first, 1e-7))) : 1;
  const int reps = std::max(1, std::min(max_reps, static_cast<int>(budget / (first * inner))));
  while (static_cast<int>(samples.size()) < reps) {
    t0 = Clock::now();
    for (int k = 0; k < inner; ++k) call();
    samples.push_back(seconds_since(t0) / inner);
  }
  std::sort(samples.begin(), samples.end());
  Timing t;
  const std::size_t s = samples.size();
  t.median = s % 2 ? samples[s / 2] : 0.5 * (samples[s / 2 - 1] + samples[s / 2]);
  t.min = samples.front();
  t.reps = static_cast<int>(s);
  return t;
}

// ---------------------------------------------------------------------------------------------
// bgrid through its C API (what the Fortran drop-in calls).
class Bgrid {
 public:
  explicit Bgrid(int threads, int order = BGRID_ORDER_CANONICAL) {
    if (bgrid_create(&finder_) != BGRID_OK) fail("bgrid_create failed");
    check(bgrid_set_threads(finder_, threads), "bgrid_set_threads");
    check(bgrid_set_order(finder_, order), "bgrid_set_order");
  }
  ~Bgrid() { bgrid_destroy(finder_); }
  Bgrid(const Bgrid&) = delete;
  Bgrid& operator=(const Bgrid&) = delete;

  /// 0: automatic.
  void set_divisions(int d) {
    const std::array<int, 3> v{d, d, d};
    check(bgrid_set_divisions(finder_, kDim, v.data()), "bgrid_set_divisions");
  }

  /// Particles 0..m-1 of s into out; fails on any error.
  void find(const PointSet& s, int m, PairArrays& out) {
    int niac = 0;
    const int status = bgrid_find(finder_, kDim, m, s.x.data(), s.uniform_h() ? 1 : m, s.h.data(),
                                  kSkf, out.cap_int(), &niac, out.pair_i.get(), out.pair_j.get(),
                                  out.w.get(), out.dwdx.get(), out.countiac.get());
    if (status != BGRID_OK) fail(s.name + ": bgrid_find: " + bgrid_last_error(finder_));
    out.niac = niac;
  }

  /// The number of pairs of particles 0..m-1 (a call with no room for them).
  std::int64_t count(const PointSet& s, int m) {
    int dummy_i = 0, dummy_j = 0, niac = 0;
    double dummy_w = 0.0, dummy_dwdx[3] = {0.0, 0.0, 0.0};
    std::vector<int> countiac(std::max(m, 1));
    const int status =
        bgrid_find(finder_, kDim, m, s.x.data(), s.uniform_h() ? 1 : m, s.h.data(), kSkf, 1, &niac,
                   &dummy_i, &dummy_j, &dummy_w, dummy_dwdx, countiac.data());
    if (status != BGRID_OK && status != BGRID_ERROR_CAPACITY_EXCEEDED)
      fail(s.name + ": bgrid_find: " + bgrid_last_error(finder_));
    return static_cast<std::int64_t>(bgrid_required_pairs(finder_));
  }

  std::string divisions_used() const {
    std::array<int, 3> d{};
    bgrid_divisions_used(finder_, d.data());
    std::string t = std::to_string(d[0]);
    for (int k = 1; k < kDim; ++k) t += "x" + std::to_string(d[k]);
    return t;
  }
  double memory_bytes() const { return bgrid_memory_bytes(finder_); }
  double candidates() { return bgrid_candidates(finder_); }

 private:
  static void check(int status, const char* what) {
    if (status != BGRID_OK) fail(std::string(what) + ": " + bgrid_status_name(status));
  }
  bgrid_finder* finder_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
// nanoflann: a k-d tree over the same x, a radius search per particle (squared radius), the
// partners j > i sorted, the legacy acceptance sqrt(r2) < 2 hbar on them and the Liu kernel.
struct Cloud {
  const double* x;
  std::size_t n;
  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return x[i * kDim + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

/// nanoflann's L2 metric, counting its point distance evaluations (the candidates).
struct CountingL2 : nanoflann::L2_Simple_Adaptor<double, Cloud> {
  using Base = nanoflann::L2_Simple_Adaptor<double, Cloud>;
  std::uint64_t* counter;
  CountingL2(const Cloud& cloud, std::uint64_t* c) : Base(cloud), counter(c) {}
  double evalMetric(const double* a, std::uint32_t b, std::size_t size) const {
    ++*counter;
    return Base::evalMetric(a, b, size);
  }
};

template <class Metric>
using Tree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Cloud, kDim, std::uint32_t>;

/// The pair list of s by nanoflann into out; returns the bytes held by the tree and the search.
template <class Metric, class... MetricArgs>
double nanoflann_find(const PointSet& s, PairArrays& out, MetricArgs... metric_args) {
  const Cloud cloud{s.x.data(), static_cast<std::size_t>(s.n)};
  Tree<Metric> tree(kDim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10), metric_args...);
  const bool uniform = s.uniform_h();
  const double h_max = s.h_max();
  const bgrid::KernelFactors uniform_factors = Kernel::factors(s.h[0]);
  const nanoflann::SearchParams params(32, 0.0f, false);
  std::vector<std::pair<std::uint32_t, double>> found;
  std::vector<std::uint32_t> later;
  std::fill(out.countiac.get(), out.countiac.get() + s.n, 0);
  std::int64_t niac = 0;
  for (int i = 0; i < s.n; ++i) {
    const double* xi = &s.x[static_cast<std::size_t>(i) * kDim];
    const double hi = uniform ? s.h[0] : s.h[i];
    const double reach = kScale * (uniform ? hi : 0.5 * (hi + h_max));
    // Slightly over the support, so that rounding in nanoflann's distances loses no pair; the
    // exact legacy test below decides.
    tree.radiusSearch(xi, reach * reach * (1.0 + 1e-9), found, params);
    later.clear();
    for (const auto& f : found)
      if (f.first > static_cast<std::uint32_t>(i)) later.push_back(f.first);
    std::sort(later.begin(), later.end());
    for (const std::uint32_t j : later) {
      const double* xj = &s.x[static_cast<std::size_t>(j) * kDim];
      double dx[kDim];
      double r2 = 0.0;
      for (int d = 0; d < kDim; ++d) {
        dx[d] = xi[d] - xj[d];
        r2 = r2 + dx[d] * dx[d];
      }
      const double hbar = uniform ? hi : (hi + s.h[j]) / 2.0;
      const double r = std::sqrt(r2);
      if (!(r < kScale * hbar)) continue;
      if (niac == out.capacity) fail(s.name + ": nanoflann: more pairs than bgrid found");
      out.pair_i[niac] = i + 1;
      out.pair_j[niac] = static_cast<int>(j) + 1;
      ++out.countiac[i];
      ++out.countiac[j];
      const bgrid::KernelFactors f = uniform ? uniform_factors : Kernel::factors(hbar);
      Kernel::evaluate(r, dx, f, out.w[niac], &out.dwdx[niac * kDim]);
      ++niac;
    }
  }
  out.niac = static_cast<int>(niac);
  return static_cast<double>(tree.usedMemory(tree)) +
         static_cast<double>(found.capacity() * sizeof(found[0]) +
                             later.capacity() * sizeof(later[0]));
}

// ---------------------------------------------------------------------------------------------
// The legacy searches.

/// One h per particle, for direct_find (which takes hsml(maxn)).
std::vector<double> per_particle_h(const PointSet& s) {
  return s.uniform_h() ? std::vector<double>(s.n, s.h[0]) : s.h;
}

void direct_find(const PointSet& s, const std::vector<double>& h, int m, PairArrays& out) {
  bench_direct_find(&m, h.data(), s.x.data(), &out.niac, out.pair_i.get(), out.pair_j.get(),
                    out.w.get(), out.dwdx.get(), out.countiac.get());
}

void link_list(const PointSet& s, int m, PairArrays& out) {
  bench_link_list(&m, &s.h[0], s.x.data(), &out.niac, out.pair_i.get(), out.pair_j.get(),
                  out.w.get(), out.dwdx.get(), out.countiac.get());
}

/// link_list's grid limits (geom.inc): the set's bounding box, widened by 1 % of its extent (at
/// least 2 h) on each side.
void set_link_list_limits(const PointSet& s) {
  std::array<double, 3> lo{}, hi{};
  for (int d = 0; d < kDim; ++d) {
    lo[d] = hi[d] = s.x[d];
    for (int i = 0; i < s.n; ++i) {
      lo[d] = std::min(lo[d], s.x[static_cast<std::size_t>(i) * kDim + d]);
      hi[d] = std::max(hi[d], s.x[static_cast<std::size_t>(i) * kDim + d]);
    }
    const double margin = std::max(0.01 * (hi[d] - lo[d]), 2.0 * s.h_max());
    lo[d] -= margin;
    hi[d] += margin;
  }
  bench_set_grid_limits(lo.data(), hi.data());
}

/// The candidates link_list examines on particles 0..m-1: for each i, the particles j > i in the
/// cells within reach of i's cell (it walks each cell's chain from the largest index down to i).
/// Also the bytes its grid and lists need (4 per cell, 16 per particle) and the grid's size.
struct LinkListGrid {
  double candidates = 0.0;
  double bytes = 0.0;
  std::string cells;
};

LinkListGrid link_list_grid(const PointSet& s, int m) {
  std::array<int, 3> ng{}, reach{};
  std::vector<int> cell(3 * static_cast<std::size_t>(m));
  bench_link_list_cells(&m, &s.h[0], s.x.data(), ng.data(), reach.data(), cell.data());
  const std::int64_t ncells = static_cast<std::int64_t>(ng[0]) * ng[1] * ng[2];
  auto id = [&](int cx, int cy, int cz) {
    return (static_cast<std::int64_t>(cz - 1) * ng[1] + (cy - 1)) * ng[0] + (cx - 1);
  };
  std::vector<std::int64_t> start(ncells + 1, 0);
  for (int i = 0; i < m; ++i) ++start[id(cell[3 * i], cell[3 * i + 1], cell[3 * i + 2]) + 1];
  for (std::int64_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
  std::vector<int> members(m);
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < m; ++i)
    members[fill[id(cell[3 * i], cell[3 * i + 1], cell[3 * i + 2])]++] = i;
  double total = 0.0;
  for (int i = 0; i < m; ++i) {
    std::array<int, 3> lo{1, 1, 1}, hi{1, 1, 1};
    for (int d = 0; d < kDim; ++d) {
      lo[d] = std::max(cell[3 * i + d] - reach[d], 1);
      hi[d] = std::min(cell[3 * i + d] + reach[d], ng[d]);
    }
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          const std::int64_t c = id(cx, cy, cz);
          const int* b = members.data() + start[c];
          const int* e = members.data() + start[c + 1];
          total += static_cast<double>(e - std::upper_bound(b, e, i));
        }
  }
  LinkListGrid g;
  g.candidates = total;
  g.bytes = 4.0 * static_cast<double>(ncells) + 16.0 * m;
  g.cells = std::to_string(ng[0]);
  for (int d = 1; d < kDim; ++d) g.cells += "x" + std::to_string(ng[d]);
  return g;
}

// ---------------------------------------------------------------------------------------------
// The tables.

struct PairsRow {
  std::string method;
  int threads = 1;
  std::string divisions = "-";
  double time = 0.0, min = 0.0;
  int reps = 0;
  std::string timing = "measured";
  double candidates = -1.0;  // < 0: unknown
  double bytes = -1.0;
  double speedup = -1.0;
  std::string verified;
  double canon_any = -1.0;  // canonical / any-order time of the same method and threads
};

std::string fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

const char* const kPairsHeader =
    "%-34s %-20s %3s %8s %-12s %-14s %7s %-11s %9s %11s %11s %4s %-22s %11s %9s %9s %7s %-9s "
    "%s\n";

void print_pairs_header(std::FILE* out) {
  std::fprintf(out, kPairsHeader, "set", "family", "dim", "n", "h", "method", "threads",
               "divisions", "pairs", "time_s", "min_s", "reps", "timing", "pairs_per_s",
               "cand_pair", "B_per_n", "speedup", "verified", "canon_any");
}

void print_pairs_row(std::FILE* out, const PointSet& s, std::int64_t pairs, const PairsRow& r) {
  const std::string min = r.timing == "measured" ? fmt("%.6e", r.min) : "-";
  std::fprintf(
      out, kPairsHeader, s.name.c_str(), s.family.c_str(), std::to_string(kDim).c_str(),
      std::to_string(s.n).c_str(), s.uniform_h() ? "uniform" : "per_particle", r.method.c_str(),
      std::to_string(r.threads).c_str(), r.divisions.c_str(), std::to_string(pairs).c_str(),
      fmt("%.6e", r.time).c_str(), min.c_str(), std::to_string(r.reps).c_str(), r.timing.c_str(),
      fmt("%.4e", pairs / r.time).c_str(),
      r.candidates < 0 ? "-" : fmt("%.3f", r.candidates / std::max<double>(pairs, 1)).c_str(),
      r.bytes < 0 ? "-" : fmt("%.1f", r.bytes / s.n).c_str(),
      r.speedup < 0 ? "-" : fmt("%.2f", r.speedup).c_str(), r.verified.c_str(),
      r.canon_any < 0 ? "-" : fmt("%.3f", r.canon_any).c_str());
  std::fflush(out);
}

const char* const kSweepHeader = "%-34s %3s %8s %9s %-13s %9s %11s %11s %4s %9s %11s %s\n";

void print_sweep_header(std::FILE* out) {
  std::fprintf(out, kSweepHeader, "set", "dim", "n", "requested", "used", "pairs", "time_s",
               "min_s", "reps", "cand_pair", "est_cand", "status");
}

// ---------------------------------------------------------------------------------------------
// One set.

class SetBench {
 public:
  SetBench(const Options& o, const PointSet& s, std::FILE* pairs_out, std::FILE* sweep_out)
      : o_(o), s_(s), pairs_out_(pairs_out), sweep_out_(sweep_out), ref_finder_(1) {}

  void run() {
    progress("%s: %d particles, %s h", s_.name.c_str(), s_.n,
             s_.uniform_h() ? "uniform" : "per-particle");
    reference();
    // Any order first, so that the canonical rows can give the ratio of the two.
    if (o_.wants("bgrid_any")) bgrid_any_order();
    if (o_.wants("bgrid")) {
      if (bgrid_any_time_[0] > 0) {
        auto_row_.canon_any = ref_time_ / bgrid_any_time_[0];
      }
      print_pairs_row(pairs_out_, s_, pairs_, auto_row_);
      bgrid_two_threads();
    }
    if (o_.wants("sweep")) sweep();
    if (o_.wants("direct_find")) legacy("direct_find");
    if (o_.wants("link_list")) {
      if (s_.uniform_h()) {
        legacy("link_list");
      } else {
        progress("%s: link_list takes one h for all particles: not run", s_.name.c_str());
      }
    }
    if (o_.wants("nanoflann")) nanoflann();
    // Any order first, so that the canonical rows can give the ratio of the two.
    if (o_.wants("cell_any")) cell_list(bgrid_bench::CellOrder::kAny);
    if (o_.wants("cell_canonical")) cell_list(bgrid_bench::CellOrder::kCanonical);
  }

 private:
  // bgrid on one thread with automatic divisions: the reference of every comparison.
  void reference() {
    pairs_ = ref_finder_.count(s_, s_.n);
    ref_.allocate(pairs_, s_.n);
    ref_.touch(pairs_);
    // Room for more pairs than bgrid finds, so that a method that finds too many is caught.
    other_.allocate(std::max<std::int64_t>(pairs_ + 1, BENCH_MAX_INTERACTION), s_.n);
    other_.touch(pairs_ + 1);
    const Timing t = measure([&] { ref_finder_.find(s_, s_.n, ref_); }, o_.budget, o_.max_reps);
    ref_time_ = t.median;
    PairsRow r;
    r.method = "bgrid";
    r.divisions = ref_finder_.divisions_used();
    r.time = t.median;
    r.min = t.min;
    r.reps = t.reps;
    r.candidates = ref_finder_.candidates();
    r.bytes = ref_finder_.memory_bytes();
    r.verified = "reference";
    auto_row_ = r;
    progress("%s: bgrid, 1 thread, divisions %s: %.4g s, %lld pairs", s_.name.c_str(),
             r.divisions.c_str(), t.median, static_cast<long long>(pairs_));
  }

  // bgrid in any order (bgrid_set_order) on 1 and 2 threads, checked like link_list: the same
  // sorted pair set, the same bits per pair and the same countiac.
  void bgrid_any_order() {
    for (int threads = 1; threads <= 2; ++threads) {
      Bgrid finder(threads, BGRID_ORDER_ANY);
      const Timing t = measure([&] { finder.find(s_, s_.n, other_); }, o_.budget, o_.max_reps);
      verify_set(s_.name + ": bgrid_any on " + std::to_string(threads) + " thread(s)", ref_, other_,
                 s_.n);
      PairsRow r;
      r.method = "bgrid_any";
      r.threads = threads;
      r.divisions = finder.divisions_used();
      r.time = t.median;
      r.min = t.min;
      r.reps = t.reps;
      r.candidates = finder.candidates();
      r.bytes = finder.memory_bytes();
      r.verified = "set";
      bgrid_any_time_[threads - 1] = t.median;
      if (threads == 2) r.speedup = bgrid_any_time_[0] / t.median;
      progress("%s: bgrid_any, %d thread%s: %.4g s", s_.name.c_str(), threads,
               threads > 1 ? "s" : "", t.median);
      print_pairs_row(pairs_out_, s_, pairs_, r);
    }
  }

  void bgrid_two_threads() {
    Bgrid finder(2);
    const Timing t = measure([&] { finder.find(s_, s_.n, other_); }, o_.budget, o_.max_reps);
    verify_exact(s_.name + ": bgrid on 2 threads", ref_, other_, s_.n);
    PairsRow r;
    r.method = "bgrid";
    r.threads = 2;
    r.divisions = finder.divisions_used();
    r.time = t.median;
    r.min = t.min;
    r.reps = t.reps;
    r.candidates = finder.candidates();
    r.bytes = finder.memory_bytes();
    r.speedup = ref_time_ / t.median;
    r.verified = "exact";
    if (bgrid_any_time_[1] > 0) r.canon_any = t.median / bgrid_any_time_[1];
    progress("%s: bgrid, 2 threads: %.4g s (speed-up %.2f)", s_.name.c_str(), t.median, r.speedup);
    print_pairs_row(pairs_out_, s_, pairs_, r);
  }

  // Inner cells of the requested divisions over the bounding box: sum of n_c^2 / 2, the work of
  // a grid of that many cells (bgrid registers more particles in the outer cells).
  double estimated_candidates(int d) const {
    std::array<double, 3> lo{}, width{};
    for (int k = 0; k < kDim; ++k) {
      double a = s_.x[k], b = s_.x[k];
      for (int i = 0; i < s_.n; ++i) {
        a = std::min(a, s_.x[static_cast<std::size_t>(i) * kDim + k]);
        b = std::max(b, s_.x[static_cast<std::size_t>(i) * kDim + k]);
      }
      lo[k] = a;
      width[k] = (b - a) / d;
    }
    std::int64_t cells = 1;
    for (int k = 0; k < kDim; ++k) cells *= d;
    std::vector<int> count(cells, 0);
    for (int i = 0; i < s_.n; ++i) {
      std::int64_t c = 0;
      for (int k = kDim - 1; k >= 0; --k) {
        const double v = s_.x[static_cast<std::size_t>(i) * kDim + k];
        int ck = width[k] > 0 ? static_cast<int>((v - lo[k]) / width[k]) : 0;
        ck = std::min(std::max(ck, 0), d - 1);
        c = c * d + ck;
      }
      ++count[c];
    }
    double total = 0.0;
    for (int c : count) total += 0.5 * c * static_cast<double>(c);
    return total;
  }

  // bgrid on one thread for division counts 1, 2, 4, ... per axis, up to where the finder's caps
  // would take over (cells narrower than R/16, R/4, R/2 in 1-, 2-, 3-D, or more than 4n + 65536
  // cells); each result is checked against the automatic one.
  void sweep() {
    const double r_support = kScale * s_.h_max();
    const double cap = kDim == 1 ? 16.0 : (kDim == 2 ? 4.0 : 2.0);
    double extent = 0.0;
    for (int k = 0; k < kDim; ++k) {
      double a = s_.x[k], b = s_.x[k];
      for (int i = 0; i < s_.n; ++i) {
        a = std::min(a, s_.x[static_cast<std::size_t>(i) * kDim + k]);
        b = std::max(b, s_.x[static_cast<std::size_t>(i) * kDim + k]);
      }
      extent = std::max(extent, b - a);
    }
    Bgrid finder(1);
    for (int d = 1;; d *= 2) {
      const double cells = std::pow(static_cast<double>(d), kDim);
      if (d > 1 && (extent / d < r_support / cap || cells > 4.0 * s_.n + 65536)) break;
      const double est = estimated_candidates(d);
      if (est > o_.sweep_max_candidates) {
        std::fprintf(sweep_out_, kSweepHeader, s_.name.c_str(), std::to_string(kDim).c_str(),
                     std::to_string(s_.n).c_str(), std::to_string(d).c_str(), "-",
                     std::to_string(pairs_).c_str(), "-", "-", "0", "-", fmt("%.3e", est).c_str(),
                     "skipped");
        continue;
      }
      finder.set_divisions(d);
      const Timing t = measure([&] { finder.find(s_, s_.n, other_); }, o_.sweep_budget, 5);
      verify_exact(s_.name + ": bgrid with " + std::to_string(d) + " divisions", ref_, other_,
                   s_.n);
      const double c = finder.candidates();
      std::fprintf(sweep_out_, kSweepHeader, s_.name.c_str(), std::to_string(kDim).c_str(),
                   std::to_string(s_.n).c_str(), std::to_string(d).c_str(),
                   finder.divisions_used().c_str(), std::to_string(pairs_).c_str(),
                   fmt("%.6e", t.median).c_str(), fmt("%.6e", t.min).c_str(),
                   std::to_string(t.reps).c_str(),
                   c < 0 ? "-" : fmt("%.3f", c / std::max<double>(pairs_, 1)).c_str(),
                   fmt("%.3e", est).c_str(), "measured");
    }
    const PairsRow& a = auto_row_;
    std::fprintf(
        sweep_out_, kSweepHeader, s_.name.c_str(), std::to_string(kDim).c_str(),
        std::to_string(s_.n).c_str(), "auto", a.divisions.c_str(), std::to_string(pairs_).c_str(),
        fmt("%.6e", a.time).c_str(), fmt("%.6e", a.min).c_str(), std::to_string(a.reps).c_str(),
        a.candidates < 0 ? "-" : fmt("%.3f", a.candidates / std::max<double>(pairs_, 1)).c_str(),
        "-", "measured");
    std::fflush(sweep_out_);
    progress("%s: division sweep done", s_.name.c_str());
  }

  // direct_find or link_list. A call predicted to take longer than the limit is replaced by a
  // call on the first m particles, predicted to take about prefix_target, and the time is
  // extrapolated by the candidates: m(m-1)/2 for direct_find (the N^2 law), link_list's counted
  // candidates for link_list. Predictions come from a call on the first calibration_n particles.
  void legacy(const std::string& method) {
    const bool direct = method == "direct_find";
    if (pairs_ >= BENCH_MAX_INTERACTION)
      fail(s_.name + ": " + std::to_string(pairs_) +
           " pairs, over max_interaction = " + std::to_string(BENCH_MAX_INTERACTION) +
           " of the legacy param.inc (tests/bench/CMakeLists.txt)");
    std::vector<double> h;
    if (direct) h = per_particle_h(s_);
    if (!direct) set_link_list_limits(s_);
    auto run = [&](int m, PairArrays& out) {
      if (direct) {
        direct_find(s_, h, m, out);
      } else {
        link_list(s_, m, out);
      }
    };
    LinkListGrid full_grid;
    auto candidates = [&](int m) {
      if (direct) return 0.5 * m * (m - 1.0);
      return m == s_.n ? full_grid.candidates : link_list_grid(s_, m).candidates;
    };
    if (!direct) full_grid = link_list_grid(s_, s_.n);
    const double c_full = candidates(s_.n);

    const int m0 = std::min(s_.n, o_.calibration_n);
    const double c0 = std::max(candidates(m0), 1.0);
    const Timing t0 = measure([&] { run(m0, other_); }, 0.2, 3);
    auto predicted = [&](int m, double c) {
      return t0.median * std::max(static_cast<double>(m) / m0, c / c0);
    };
    const double predicted_full = predicted(s_.n, c_full);

    PairsRow r;
    r.method = method;
    r.candidates = c_full;
    r.bytes = direct ? 0.0 : full_grid.bytes;
    if (!direct) r.divisions = full_grid.cells;
    if (predicted_full <= o_.limit || m0 == s_.n) {
      progress("%s: %s, predicted %.3g s", s_.name.c_str(), method.c_str(), predicted_full);
      const Timing t = measure([&] { run(s_.n, other_); }, o_.budget, o_.max_reps);
      if (direct) {
        verify_exact(s_.name + ": direct_find", ref_, other_, s_.n);
      } else {
        verify_set(s_.name + ": link_list", ref_, other_, s_.n);
      }
      r.time = t.median;
      r.min = t.min;
      r.reps = t.reps;
      r.verified = direct ? "exact" : "set";
    } else {
      int m = m0;
      double cm = c0;
      while (2 * m <= s_.n) {
        const double c2 = candidates(2 * m);
        if (predicted(2 * m, c2) > o_.prefix_target) break;
        m *= 2;
        cm = c2;
      }
      progress(
          "%s: %s, predicted %.3g s over the %.3g s limit: timing the first %d particles "
          "(predicted %.3g s)",
          s_.name.c_str(), method.c_str(), predicted_full, o_.limit, m, predicted(m, cm));
      const Timing t = measure([&] { run(m, other_); }, o_.budget, o_.max_reps);
      // bgrid on the same prefix, for the comparison.
      PairArrays prefix;
      prefix.allocate(ref_finder_.count(s_, m), m);
      ref_finder_.find(s_, m, prefix);
      if (direct) {
        verify_exact(s_.name + ": direct_find on a prefix", prefix, other_, m);
      } else {
        verify_set(s_.name + ": link_list on a prefix", prefix, other_, m);
      }
      r.time = t.median * c_full / std::max(cm, 1.0);
      r.reps = t.reps;
      r.timing = std::string(direct ? "extrap_N2_from_" : "extrap_cand_from_") + std::to_string(m);
      r.verified = std::string(direct ? "exact" : "set") + "_first_" + std::to_string(m);
    }
    progress("%s: %s: %.4g s (%s)", s_.name.c_str(), method.c_str(), r.time, r.timing.c_str());
    print_pairs_row(pairs_out_, s_, pairs_, r);
  }

  void nanoflann() {
    double bytes = 0.0;
    const Timing t = measure(
        [&] { bytes = nanoflann_find<nanoflann::L2_Simple_Adaptor<double, Cloud>>(s_, other_); },
        o_.budget, o_.max_reps);
    verify_set(s_.name + ": nanoflann", ref_, other_, s_.n);
    std::uint64_t evaluations = 0;
    nanoflann_find<CountingL2>(s_, other_, &evaluations);  // untimed: the candidates
    PairsRow r;
    r.method = "nanoflann";
    r.time = t.median;
    r.min = t.min;
    r.reps = t.reps;
    r.candidates = static_cast<double>(evaluations);
    r.bytes = bytes;
    r.verified = "set";
    progress("%s: nanoflann: %.4g s", s_.name.c_str(), t.median);
    print_pairs_row(pairs_out_, s_, pairs_, r);
  }

  // The expert cell list (cell_list.hpp) on 1 and 2 threads: canonical order checked like
  // direct_find (same pairs, same order, same bits), any order like link_list (same sorted set,
  // same bits per pair); both with the same countiac.
  void cell_list(bgrid_bench::CellOrder order) {
    const bool canonical = order == bgrid_bench::CellOrder::kCanonical;
    const std::string method = canonical ? "cell_canonical" : "cell_any";
    if (!s_.uniform_h()) {
      progress("%s: %s takes one h for all particles: not run", s_.name.c_str(), method.c_str());
      return;
    }
    for (int threads = 1; threads <= 2; ++threads) {
      bgrid_bench::CellList<kDim> list(threads);
      auto call = [&] {
        int niac = 0;
        const bgrid_bench::CellStatus status = list.find(
            s_.n, s_.x.data(), s_.h[0], order, other_.capacity, &niac, other_.pair_i.get(),
            other_.pair_j.get(), other_.w.get(), other_.dwdx.get(), other_.countiac.get());
        other_.niac = niac;
        return status;
      };
      const bgrid_bench::CellStatus first = call();
      if (first == bgrid_bench::CellStatus::kTooManyCells) {
        progress("%s: %s: not run (%s: the set spans more than 4n + 65536 cells of edge 2h)",
                 s_.name.c_str(), method.c_str(), bgrid_bench::cell_status_name(first));
        return;
      }
      const auto check = [&](bgrid_bench::CellStatus status) {
        if (status != bgrid_bench::CellStatus::kOk)
          fail(s_.name + ": " + method + ": " + bgrid_bench::cell_status_name(status));
      };
      check(first);
      const Timing t = measure([&] { check(call()); }, o_.budget, o_.max_reps);
      const std::string what = s_.name + ": " + method + " on " + std::to_string(threads) +
                               " thread" + (threads > 1 ? "s" : "");
      if (canonical) {
        verify_exact(what, ref_, other_, s_.n);
      } else {
        verify_set(what, ref_, other_, s_.n);
      }
      PairsRow r;
      r.method = method;
      r.threads = threads;
      r.divisions = list.grid();
      r.time = t.median;
      r.min = t.min;
      r.reps = t.reps;
      r.candidates = list.candidates();
      r.bytes = list.memory_bytes();
      r.verified = canonical ? "exact" : "set";
      double& mine = (canonical ? cell_canonical_time_ : cell_any_time_)[threads - 1];
      mine = t.median;
      if (threads == 2)
        r.speedup = (canonical ? cell_canonical_time_ : cell_any_time_)[0] / t.median;
      if (canonical && cell_any_time_[threads - 1] > 0)
        r.canon_any = t.median / cell_any_time_[threads - 1];
      progress("%s: %s, %d thread%s (%s): %.4g s", s_.name.c_str(), method.c_str(), threads,
               threads > 1 ? "s" : "", bgrid_bench::CellList<kDim>::uses_avx2() ? "AVX2" : "scalar",
               t.median);
      print_pairs_row(pairs_out_, s_, pairs_, r);
    }
  }

  const Options& o_;
  const PointSet& s_;
  std::FILE* pairs_out_;
  std::FILE* sweep_out_;
  Bgrid ref_finder_;
  std::int64_t pairs_ = 0;
  PairArrays ref_, other_;
  double ref_time_ = 0.0;
  PairsRow auto_row_;
  double cell_any_time_[2] = {0.0, 0.0}, cell_canonical_time_[2] = {0.0, 0.0};
  double bgrid_any_time_[2] = {0.0, 0.0};
};

// The compile options without the warning options (-W...), which do not change the code.
std::string code_flags(const std::string& base, const std::string& options) {
  std::string out, word;
  const std::string all = base + " " + options + " ";
  for (const char c : all) {
    if (c != ' ') {
      word += c;
      continue;
    }
    if (!word.empty() && word.compare(0, 2, "-W") != 0) out += (out.empty() ? "" : " ") + word;
    word.clear();
  }
  return out;
}

void print_flags(std::FILE* out, const Options& o) {
  std::fprintf(out, "# pair-search benchmark, %d-D sets (bgrid_bench_pairs_%dd), build type %s\n",
               kDim, kDim, BENCH_BUILD_TYPE);
  std::fprintf(out, "# flags (warning options omitted): nanoflann and the benchmark, C++ %s: %s\n",
               BENCH_CXX_COMPILER, code_flags(BENCH_BASE_FLAGS_CXX, BENCH_OPTIONS_CXX).c_str());
  std::fprintf(out, "# flags: direct_find, link_list, Fortran %s: %s\n", BENCH_FORTRAN_COMPILER,
               code_flags(BENCH_BASE_FLAGS_Fortran, BENCH_LEGACY_OPTIONS_Fortran).c_str());
  std::fprintf(out,
               "# flags: bgrid %s library, C++: %s (its hot loop also has AVX2 and AVX-512 "
               "versions, chosen at run time)\n",
               bgrid_version_string(),
               code_flags(BENCH_BASE_FLAGS_CXX, BENCH_BGRID_OPTIONS_CXX).c_str());
  std::fprintf(out,
               "# methods: bgrid (C API, 1 and 2 threads), bgrid_any (the same in any order); "
               "direct_find, link_list "
               "(legacy_sph/src, 1 thread); nanoflann %d.%d.%d radius search (1 thread); "
               "cell_any, cell_canonical: the expert cell list (tests/bench/cell_list.hpp, "
               "%s loops, 1 and 2 threads)\n",
               NANOFLANN_VERSION >> 8, (NANOFLANN_VERSION >> 4) & 0xf, NANOFLANN_VERSION & 0xf,
               bgrid_bench::CellList<kDim>::uses_avx2() ? "AVX2" : "scalar");
  std::fprintf(out,
               "# canon_any: time of the canonical order / time of any order, same method and "
               "threads (the cell list; bgrid has no any-order mode yet)\n");
  std::fprintf(out,
               "# time: median of reps calls; legacy calls predicted over %.3g s are timed "
               "on a prefix and extrapolated (timing column); cubic spline, w and dwdx filled\n",
               o.limit);
}

int usage(const char* program) {
  std::fprintf(
      stderr,
      "usage: %s [--quick] [--set NAME]... [--methods LIST] [--pairs FILE] "
      "[--sweep FILE]\n"
      "       [--limit S] [--prefix-target S] [--budget S] [--max-reps N]\n"
      "       [--sweep-max-candidates C] [--cell-scalar] [--list] [--flags]\n"
      "methods: bgrid,bgrid_any,sweep,direct_find,link_list,nanoflann,cell_any,cell_canonical\n"
      "         (bgrid's reference run "
      "always happens)\n",
      program);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  bool list = false, flags = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) std::exit(usage(argv[0]));
      return argv[++k];
    };
    if (arg == "--quick") {
      o.quick = true;
    } else if (arg == "--set") {
      o.sets.push_back(value());
    } else if (arg == "--methods") {
      o.methods = value();
    } else if (arg == "--pairs") {
      o.pairs_file = value();
    } else if (arg == "--sweep") {
      o.sweep_file = value();
    } else if (arg == "--limit") {
      o.limit = std::atof(value().c_str());
    } else if (arg == "--prefix-target") {
      o.prefix_target = std::atof(value().c_str());
    } else if (arg == "--budget") {
      o.budget = std::atof(value().c_str());
    } else if (arg == "--max-reps") {
      o.max_reps = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--sweep-max-candidates") {
      o.sweep_max_candidates = std::atof(value().c_str());
    } else if (arg == "--cell-scalar") {
      bgrid_bench::CellList<kDim>::force_scalar(true);
    } else if (arg == "--list") {
      list = true;
    } else if (arg == "--flags") {
      flags = true;
    } else {
      return usage(argv[0]);
    }
  }
  if (o.quick) {
    // Tiny sets and budgets; the limit is low enough that the larger ones take the
    // prefix-and-extrapolate path too.
    o.limit = std::min(o.limit, 0.01);
    o.prefix_target = std::min(o.prefix_target, 0.003);
    o.budget = std::min(o.budget, 0.05);
    o.max_reps = std::min(o.max_reps, 3);
    o.sweep_budget = 0.01;
    o.sweep_max_candidates = std::min(o.sweep_max_candidates, 2e6);
    o.calibration_n = 200;
  }

  std::vector<const bgrid_bench::SetSpec*> chosen;
  for (const auto& spec : bgrid_bench::set_specs()) {
    if (spec.dim != kDim) continue;
    const std::string name = spec.name(spec.family, o.quick ? spec.quick_size : spec.full_size);
    if (o.sets.empty() || std::find(o.sets.begin(), o.sets.end(), name) != o.sets.end())
      chosen.push_back(&spec);
  }
  if (list) {
    for (const auto* spec : chosen)
      std::printf("%s\n",
                  spec->name(spec->family, o.quick ? spec->quick_size : spec->full_size).c_str());
    return 0;
  }
  if (flags) {
    print_flags(stdout, o);
    return 0;
  }
  if (chosen.empty() || (!o.sets.empty() && chosen.size() != o.sets.size())) {
    std::fprintf(stderr, "bgrid_bench_pairs_%dd: unknown set name (see --list)\n", kDim);
    return 2;
  }

  std::FILE* pairs_out = o.pairs_file.empty() ? stdout : std::fopen(o.pairs_file.c_str(), "w");
  std::FILE* sweep_out = o.sweep_file.empty() ? stdout : std::fopen(o.sweep_file.c_str(), "w");
  if (!pairs_out || !sweep_out) fail("cannot write the tables");
  if (o.pairs_file.empty()) print_flags(stdout, o);
  print_pairs_header(pairs_out);
  std::vector<bgrid_bench::PointSet> built;
  // With both tables on standard output, the sweep rows follow after the pairs table.
  std::FILE* sweep_target = sweep_out;
  std::FILE* sweep_buffer = nullptr;
  if (sweep_out == pairs_out) {
    sweep_buffer = std::tmpfile();
    if (!sweep_buffer) fail("cannot create a temporary file");
    sweep_target = sweep_buffer;
  }
  print_sweep_header(sweep_target);
  for (const auto* spec : chosen) {
    const PointSet s = spec->build(o.quick ? spec->quick_size : spec->full_size);
    if (s.n > BENCH_MAXN) fail(s.name + ": more particles than maxn of the legacy param.inc");
    SetBench bench(o, s, pairs_out, sweep_target);
    bench.run();
  }
  if (sweep_buffer) {
    std::fprintf(stdout, "\n");
    std::rewind(sweep_buffer);
    char line[512];
    while (std::fgets(line, sizeof line, sweep_buffer)) std::fputs(line, stdout);
    std::fclose(sweep_buffer);
  }
  if (pairs_out != stdout) std::fclose(pairs_out);
  if (sweep_out != stdout) std::fclose(sweep_out);
  progress("done");
  return 0;
}
