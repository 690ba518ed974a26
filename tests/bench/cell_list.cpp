// The cell-linked-list baseline of the pair-search benchmark (see cell_list.hpp for what it
// does). This file holds the set-up (bounding box, grid, counting sort), the threads and the
// joining of their outputs; the search loops are in cell_list_search.inc, compiled twice: for the
// baseline instruction set and, through a target pragma, for AVX2, which is chosen at run time.
#include "cell_list.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

#include "bgrid/kernel.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#if defined(__x86_64__) && defined(__GNUC__)
#define CELL_LIST_X86 1
#include <immintrin.h>
#else
#define CELL_LIST_X86 0
#endif

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bgrid_bench {
namespace cell_memory {

// The list's arrays ask for transparent huge pages, as bgrid's buffers do: the search reads
// them at scattered places, and with 4 KiB pages each such read of a large set also misses the
// TLB (Linux gives huge pages only to memory that asks for them).
constexpr std::size_t kHuge = std::size_t{2} << 20;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  static std::size_t align_of(std::size_t bytes) { return bytes >= kHuge ? kHuge : 64; }
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T), a = align_of(bytes);
    void* p = ::operator new((bytes + a - 1) / a * a, std::align_val_t(a));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (a == kHuge) (void)madvise(p, (bytes + a - 1) / a * a, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    ::operator delete(p, std::align_val_t(align_of(n * sizeof(T))));
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

}  // namespace cell_memory

template <class T>
using Array = std::vector<T, cell_memory::HugePageAllocator<T>>;

const char* cell_status_name(CellStatus s) {
  switch (s) {
    case CellStatus::kOk:
      return "ok";
    case CellStatus::kInvalidArgument:
      return "invalid argument";
    case CellStatus::kNonFinite:
      return "a coordinate is not finite";
    case CellStatus::kInvalidH:
      return "h is not finite and > 0";
    case CellStatus::kCapacityExceeded:
      return "more pairs than the capacity";
    case CellStatus::kTooManyCells:
      return "the bounding box needs too many cells";
  }
  return "unknown status";
}

namespace cell_detail {

// Pairs held in a thread's batch before their kernel is evaluated and they are written out: small
// enough to stay in L1 with their staging copies, large enough that the flush loop runs long.
constexpr int kBatch = 256;
// Room past the batch's end: a left-pack always stores 4 lanes, of which only the accepted count.
constexpr int kSlack = 8;

/// The smallest double t with sqrt(t) >= R, so that sqrt(r2) < R exactly when r2 < t (IEEE
/// sqrt is correctly rounded, hence monotone). R*R is within an ulp or two of it.
inline double radius_threshold(double R) {
  const double inf = std::numeric_limits<double>::infinity();
  double t = R * R;
  if (!(t < inf)) return inf;  // every finite r2 has sqrt(r2) < R
  while (t > 0.0 && std::sqrt(std::nextafter(t, 0.0)) >= R) t = std::nextafter(t, 0.0);
  while (std::sqrt(t) < R) t = std::nextafter(t, inf);
  return t;
}

/// Where a thread's records go: the caller's arrays (the first thread, which needs no copy
/// afterwards), or a stash of its own that grows as needed and is copied in after the prefix sum.
template <int Dim>
struct Sink {
  bool direct = false;
  std::int64_t count = 0;  // records produced (also past the capacity: then they are dropped)
  std::int64_t capacity = 0;
  int* pi = nullptr;
  int* pj = nullptr;
  double* w = nullptr;
  double* dwdx = nullptr;
  // The stash (threads other than the first).
  Array<int> spi, spj;
  Array<double> sw, sdwdx;

  void reset_direct(int* a, int* b, double* c, double* d, std::int64_t cap) {
    direct = true;
    count = 0;
    capacity = cap;
    pi = a;
    pj = b;
    w = c;
    dwdx = d;
  }
  void reset_stash() {
    direct = false;
    count = 0;
    // The stash keeps its size from the last call: its pages are already mapped and touched.
    capacity = static_cast<std::int64_t>(sw.size());
    pi = spi.data();
    pj = spj.data();
    w = sw.data();
    dwdx = sdwdx.data();
  }
  void grow(std::int64_t need) {
    std::int64_t cap = std::max<std::int64_t>(need, 2 * capacity);
    cap = std::max<std::int64_t>(cap, 4096);
    spi.resize(cap);
    spj.resize(cap);
    sw.resize(cap);
    sdwdx.resize(cap * Dim);
    capacity = cap;
    pi = spi.data();
    pj = spj.data();
    w = sw.data();
    dwdx = sdwdx.data();
  }
};

/// Copies with non-temporal stores where the destination allows: a pair list of tens of
/// megabytes does not fit in any cache, and an ordinary store would first read every line it
/// writes. The source is a small staging buffer (in L1) or a stash.
inline void stream_doubles(double* dst, const double* src, std::int64_t n) {
#if CELL_LIST_X86
  std::int64_t k = 0;
  if ((reinterpret_cast<std::uintptr_t>(dst) & 7) == 0) {
    for (; k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & 15) != 0; ++k) {
      long long bits;
      std::memcpy(&bits, src + k, sizeof bits);
      _mm_stream_si64(reinterpret_cast<long long*>(dst + k), bits);
    }
    for (; k + 2 <= n; k += 2) _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
  }
  if (k < n) std::memcpy(dst + k, src + k, sizeof(double) * (n - k));
#else
  std::memcpy(dst, src, sizeof(double) * n);
#endif
}

inline void stream_ints(int* dst, const int* src, std::int64_t n) {
#if CELL_LIST_X86
  std::int64_t k = 0;
  if ((reinterpret_cast<std::uintptr_t>(dst) & 3) == 0) {
    for (; k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & 15) != 0; ++k)
      _mm_stream_si32(dst + k, src[k]);
    for (; k + 4 <= n; k += 4)
      _mm_stream_si128(reinterpret_cast<__m128i*>(dst + k),
                       _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + k)));
    for (; k < n; ++k) _mm_stream_si32(dst + k, src[k]);
  }
  if (k < n) std::memcpy(dst + k, src + k, sizeof(int) * (n - k));
#else
  std::memcpy(dst, src, sizeof(int) * n);
#endif
}

/// The records of m finished pairs (staging buffers) onto the end of a sink.
template <int Dim>
inline void emit(Sink<Dim>& s, const int* pi, const int* pj, const double* w, const double* g,
                 int m) {
  if (s.direct) {
    // The caller's arrays: nothing is ever written past their capacity; the pairs beyond it
    // are only counted, so that the caller learns how many are needed.
    if (s.count + m <= s.capacity) {
      stream_ints(s.pi + s.count, pi, m);
      stream_ints(s.pj + s.count, pj, m);
      stream_doubles(s.w + s.count, w, m);
      stream_doubles(s.dwdx + s.count * Dim, g, static_cast<std::int64_t>(m) * Dim);
    } else {
      s.capacity = s.count;  // once full, full: no later batch may slip into the gap
    }
  } else {
    if (s.count + m > s.capacity) s.grow(s.count + m);
    // The stash is read back soon by the join: ordinary stores keep it in cache.
    std::memcpy(s.pi + s.count, pi, sizeof(int) * m);
    std::memcpy(s.pj + s.count, pj, sizeof(int) * m);
    std::memcpy(s.w + s.count, w, sizeof(double) * m);
    std::memcpy(s.dwdx + s.count * Dim, g, sizeof(double) * m * Dim);
  }
  s.count += m;
}

/// One thread's working set. The batch holds accepted pairs as the distance test left-packed
/// them: i's and j's original indices, dx (x of the first particle of the test minus x of the
/// candidate) and r^2; the staging arrays hold the finished records before they are streamed out.
template <int Dim>
struct alignas(64) Thread {
  alignas(32) double dx[Dim][kBatch + kSlack];
  alignas(32) double r2[kBatch + kSlack];
  alignas(32) int I[kBatch + kSlack];
  alignas(32) int J[kBatch + kSlack];
  int count = 0;
  alignas(32) int spi[kBatch + kSlack];
  alignas(32) int spj[kBatch + kSlack];
  alignas(32) double sw[kBatch + kSlack];
  alignas(32) double sg[Dim * (kBatch + kSlack)];

  Sink<Dim> sink;
  double candidates = 0.0;
  // Canonical order: one particle's partners before they are sorted.
  std::vector<double> pdx[Dim];
  std::vector<double> pr2;
  std::vector<int> pj;
  std::vector<std::uint64_t> keys;
  // Any order: pair counts per sorted position over [base, base + counts.size()).
  int base = 0;
  Array<int> counts;

  Thread() {
    // Lanes past the batch's end are computed and discarded; zeros keep them harmless.
    std::memset(dx, 0, sizeof dx);
    std::memset(r2, 0, sizeof r2);
    std::memset(I, 0, sizeof I);
    std::memset(J, 0, sizeof J);
  }
  void reserve_partners(std::size_t m) {
    if (pj.size() >= m) return;
    const std::size_t cap = std::max<std::size_t>(2 * m, 64);
    for (int d = 0; d < Dim; ++d) pdx[d].resize(cap);
    pr2.resize(cap);
    pj.resize(cap);
    keys.resize(cap);
  }
  double bytes() const {
    double b = sizeof(*this);
    b += sink.spi.capacity() * 8.0 + sink.sw.capacity() * 8.0 * (1 + Dim);
    b += pj.capacity() * (8.0 * (Dim + 2) + 4.0) + counts.capacity() * 4.0;
    return b;
  }
};

/// What the search loops read: the sorted copies, the grid and the kernel's constants.
template <int Dim>
struct Grid {
  int n = 0;
  const double* x = nullptr;   // the caller's x(Dim, n)
  const double* xs[Dim] = {};  // coordinates in cell order, one array per axis (4 padding)
  const int* id = nullptr;     // original index of each sorted position (4 padding)
  const int* start = nullptr;  // first sorted position of each padded cell; start[ncp] = n
  const int* cell = nullptr;   // padded cell of each original particle
  int ncp = 0;                 // padded cells
  int s1 = 0, s2 = 0;          // strides of the padded grid along y and z
  double t = 0.0;              // accept r2 < t
  bgrid::KernelFactors f{};
};

/// For each 4-bit mask of accepted lanes, the lanes in order, then padding: the left-pack
/// permutation. perm64 moves 64-bit lanes (as pairs of 32-bit ones), perm32 32-bit lanes.
struct PackTables {
  alignas(32) int perm64[16][8];
  alignas(32) int perm32[16][8];
  alignas(16) int ones[16][4];  // 1 in the lanes of the mask, 0 elsewhere
  PackTables() {
    for (int m = 0; m < 16; ++m) {
      int k = 0;
      for (int lane = 0; lane < 4; ++lane)
        if (m & (1 << lane)) {
          perm64[m][2 * k] = 2 * lane;
          perm64[m][2 * k + 1] = 2 * lane + 1;
          perm32[m][k] = lane;
          ++k;
        }
      for (; k < 4; ++k) {
        perm64[m][2 * k] = 0;
        perm64[m][2 * k + 1] = 1;
        perm32[m][k] = 0;
      }
      for (int e = 4; e < 8; ++e) perm32[m][e] = 0;
      for (int lane = 0; lane < 4; ++lane) ones[m][lane] = (m >> lane) & 1;
    }
  }
};
const PackTables kPack;

// The contiguous runs of cells a particle's stencil covers, as [first cell, last cell + 1)
// offsets from its own cell: each run is one row of 3 cells (or the own cell and the next), so
// one run of sorted positions. Half stencil: the runs after the own-and-next run.
template <int Dim>
struct Stencil {
  static int full(const Grid<Dim>& g, int* lo, int* hi) {
    int k = 0;
    const int zr = Dim == 3 ? 1 : 0, yr = Dim >= 2 ? 1 : 0;
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -yr; dy <= yr; ++dy) {
        lo[k] = dz * g.s2 + dy * g.s1 - 1;
        hi[k] = dz * g.s2 + dy * g.s1 + 2;
        ++k;
      }
    return k;
  }
  static int half(const Grid<Dim>& g, int* lo, int* hi) {
    int k = 0;
    if (Dim >= 2) {
      lo[k] = g.s1 - 1;
      hi[k] = g.s1 + 2;
      ++k;
    }
    if (Dim == 3)
      for (int dy = -1; dy <= 1; ++dy) {
        lo[k] = g.s2 + dy * g.s1 - 1;
        hi[k] = g.s2 + dy * g.s1 + 2;
        ++k;
      }
    return k;
  }
  /// The farthest cell the half stencil reaches, as an offset.
  static int reach(const Grid<Dim>& g) {
    return Dim == 1 ? 1 : (Dim == 2 ? g.s1 + 1 : g.s2 + g.s1 + 1);
  }
};

/// Canonical order: sorts one particle's partners by j (insertion sort: there are a few to a
/// few dozen, partly in order already) and appends them to the batch.
template <int Dim, class Flush>
inline void append_sorted(Thread<Dim>& th, int i, int np, Flush&& flush) {
  std::uint64_t* key = th.keys.data();
  for (int k = 0; k < np; ++k)
    key[k] = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(th.pj[k])) << 32) |
             static_cast<std::uint32_t>(k);
  for (int k = 1; k < np; ++k) {
    const std::uint64_t v = key[k];
    int m = k - 1;
    while (m >= 0 && key[m] > v) {
      key[m + 1] = key[m];
      --m;
    }
    key[m + 1] = v;
  }
  for (int k = 0; k < np; ++k) {
    if (th.count == kBatch) flush();
    const int s = static_cast<int>(key[k] & 0xffffffffu);
    const int c = th.count;
    th.I[c] = i;
    th.J[c] = th.pj[s];
    for (int d = 0; d < Dim; ++d) th.dx[d][c] = th.pdx[d][s];
    th.r2[c] = th.pr2[s];
    th.count = c + 1;
  }
}

}  // namespace cell_detail
}  // namespace bgrid_bench

// The search loops, for the baseline instruction set...
#define CELL_LIST_AVX2 0
namespace bgrid_bench::cell_detail::generic {
#include "cell_list_search.inc"
}  // namespace bgrid_bench::cell_detail::generic
#undef CELL_LIST_AVX2

// ...and for AVX2.
#if CELL_LIST_X86
#define CELL_LIST_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2")
namespace bgrid_bench::cell_detail::avx2 {
#include "cell_list_search.inc"
}  // namespace bgrid_bench::cell_detail::avx2
#pragma GCC pop_options
#undef CELL_LIST_AVX2
#endif

namespace bgrid_bench {

using namespace cell_detail;

template <int Dim>
struct CellList<Dim>::Impl {
  int threads = 1;
  std::int64_t required = 0;
  double candidates = 0.0;
  int cells[3] = {1, 1, 1};
  Array<double> xs[Dim];
  Array<int> id, start, cell, hist;
  std::vector<std::unique_ptr<Thread<Dim>>> state;
  std::vector<double> box;  // per thread: lo and hi per axis, and a finite flag

  double bytes() const {
    double b = 0.0;
    for (int d = 0; d < Dim; ++d) b += 8.0 * xs[d].capacity();
    b += 4.0 * (id.capacity() + start.capacity() + cell.capacity() + hist.capacity());
    for (const auto& t : state) b += t->bytes();
    return b;
  }
};

template <int Dim>
CellList<Dim>::CellList(int threads) : impl_(new Impl) {
  impl_->threads = std::max(threads, 1);
#ifndef _OPENMP
  impl_->threads = 1;
#endif
  for (int t = 0; t < impl_->threads; ++t) impl_->state.emplace_back(new Thread<Dim>);
}

template <int Dim>
CellList<Dim>::~CellList() = default;

template <int Dim>
std::int64_t CellList<Dim>::required() const {
  return impl_->required;
}
template <int Dim>
double CellList<Dim>::candidates() const {
  return impl_->candidates;
}
template <int Dim>
double CellList<Dim>::memory_bytes() const {
  return impl_->bytes();
}
template <int Dim>
std::string CellList<Dim>::grid() const {
  std::string g = std::to_string(impl_->cells[0]);
  for (int d = 1; d < Dim; ++d) g += "x" + std::to_string(impl_->cells[d]);
  return g;
}

namespace {
std::atomic<bool> g_force_scalar{false};
}

template <int Dim>
bool CellList<Dim>::uses_avx2() {
#if CELL_LIST_X86
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes && !g_force_scalar.load();
#else
  return false;
#endif
}

template <int Dim>
void CellList<Dim>::force_scalar(bool on) {
  g_force_scalar.store(on);
}

namespace {
// [begin, end) of part t of [0, n) in T parts.
inline void share(int n, int T, int t, int& begin, int& end) {
  begin = static_cast<int>(static_cast<std::int64_t>(n) * t / T);
  end = static_cast<int>(static_cast<std::int64_t>(n) * (t + 1) / T);
}
inline int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}  // namespace

template <int Dim>
CellStatus CellList<Dim>::find(int n, const double* x, double h, CellOrder order,
                               std::int64_t capacity, int* niac, int* pair_i, int* pair_j,
                               double* w, double* dwdx, int* countiac) {
  Impl& m = *impl_;
  m.required = 0;
  m.candidates = 0.0;
  if (n < 0 || !niac || capacity < 0) return CellStatus::kInvalidArgument;
  *niac = 0;
  if (n > 0 && (!x || !countiac)) return CellStatus::kInvalidArgument;
  if (capacity > 0 && (!pair_i || !pair_j || !w || !dwdx)) return CellStatus::kInvalidArgument;
  if (!(h > 0.0) || !std::isfinite(h)) return CellStatus::kInvalidH;
  if (n == 0) return CellStatus::kOk;
  const int T = std::min(m.threads, std::max(1, n / 1024));  // tiny sets: one thread

  // 1. The bounding box (and every coordinate finite), one share of the particles per thread.
  m.box.assign(static_cast<std::size_t>(T) * (2 * Dim + 1), 0.0);
#pragma omp parallel num_threads(T)
  {
    const int t = thread_id();
    int b, e;
    share(n, T, t, b, e);
    double lo[Dim], hi[Dim];
    bool finite = true;
    for (int d = 0; d < Dim; ++d) lo[d] = hi[d] = x[static_cast<std::size_t>(b) * Dim + d];
    for (int i = b; i < e; ++i)
      for (int d = 0; d < Dim; ++d) {
        const double v = x[static_cast<std::size_t>(i) * Dim + d];
        finite &= std::isfinite(v);
        lo[d] = std::min(lo[d], v);
        hi[d] = std::max(hi[d], v);
      }
    double* out = &m.box[static_cast<std::size_t>(t) * (2 * Dim + 1)];
    for (int d = 0; d < Dim; ++d) {
      out[d] = lo[d];
      out[Dim + d] = hi[d];
    }
    out[2 * Dim] = finite ? 1.0 : 0.0;
  }
  double lo[Dim], hi[Dim];
  for (int d = 0; d < Dim; ++d) {
    lo[d] = m.box[d];
    hi[d] = m.box[Dim + d];
  }
  for (int t = 0; t < T; ++t) {
    const double* b = &m.box[static_cast<std::size_t>(t) * (2 * Dim + 1)];
    if (b[2 * Dim] == 0.0) return CellStatus::kNonFinite;
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::min(lo[d], b[d]);
      hi[d] = std::max(hi[d], b[Dim + d]);
    }
  }

  // 2. The grid. The cell edge is R widened by 1e-9 relative: the cell coordinate
  // floor((x - lo) / edge) is computed with two roundings, and the margin guarantees that two
  // particles less than R apart on an axis are never two cells apart (the rounding error is
  // below 1e-15 cells per cell of the axis, and an axis has at most 2^20 cells).
  const double R = 2.0 * h;  // scale_k * hbar, as bgrid and direct_find compute it
  Grid<Dim> g;
  g.n = n;
  g.x = x;
  g.t = radius_threshold(R);
  g.f = bgrid::LiuKernel<Dim, bgrid::KernelType::kCubicSpline>::factors(h);
  const double inv = 1.0 / (R * (1.0 + 1e-9));
  std::int64_t ncp = 1;
  int nc[3] = {1, 1, 1};
  for (int d = 0; d < Dim; ++d) {
    const double top = (hi[d] - lo[d]) * inv;
    if (!(top < static_cast<double>(1 << 20))) return CellStatus::kTooManyCells;
    nc[d] = static_cast<int>(top) + 1;
    ncp *= nc[d] + 2;
  }
  if (ncp > 4 * static_cast<std::int64_t>(n) + 65536) return CellStatus::kTooManyCells;
  for (int d = 0; d < 3; ++d) m.cells[d] = nc[d];
  g.ncp = static_cast<int>(ncp);
  // The cells are numbered along the axis on which the particles' own order moves fastest
  // first, then the next: the canonical search visits the particles in their order, and its
  // stencils then follow memory. The stencil is symmetric, so any numbering of the axes is
  // correct. Measured on the first 4096 steps from a particle to the next: the axis whose cell
  // changes most often comes first (a shuffled order keeps x, y, z).
  int ax[3] = {0, 1, 2};
  {
    int same[3] = {0, 0, 0};
    const int steps = std::min(n - 1, 4096);
    for (int i = 0; i < steps; ++i)
      for (int d = 0; d < Dim; ++d) {
        const double* a = x + static_cast<std::size_t>(i) * Dim;
        same[d] +=
            static_cast<int>((a[d] - lo[d]) * inv) == static_cast<int>((a[Dim + d] - lo[d]) * inv);
      }
    std::stable_sort(ax, ax + Dim, [&](int p, int q) { return same[p] < same[q]; });
  }
  int stride[3] = {0, 0, 0};  // per physical axis
  {
    int s = 1;
    for (int k = 0; k < Dim; ++k) {
      stride[ax[k]] = s;
      s *= nc[ax[k]] + 2;
    }
  }
  g.s1 = Dim >= 2 ? stride[ax[1]] : 0;
  g.s2 = Dim == 3 ? stride[ax[2]] : 0;

  // The arrays keep their size from call to call; 4 entries of padding after the sorted copies
  // let the 4-wide loads of a run's last block stay inside them.
  for (int d = 0; d < Dim; ++d)
    if (m.xs[d].size() < static_cast<std::size_t>(n) + 4) m.xs[d].resize(n + 4, 0.0);
  if (m.id.size() < static_cast<std::size_t>(n) + 4) m.id.resize(n + 4, 0);
  if (m.cell.size() < static_cast<std::size_t>(n)) m.cell.resize(n);
  if (m.start.size() < static_cast<std::size_t>(ncp) + 1) m.start.resize(ncp + 1);
  if (m.hist.size() < static_cast<std::size_t>(ncp) * T) m.hist.resize(ncp * T);

  // 3. The counting sort: each thread counts the cells of its share, the prefix sum gives every
  // thread its place in every cell (so the sort is stable: a cell's particles stay in their
  // original order), and each thread scatters its share into the sorted copies.
  int* cellp = m.cell.data();
  int* hist = m.hist.data();
#pragma omp parallel num_threads(T)
  {
    const int t = thread_id();
    int b, e;
    share(n, T, t, b, e);
    int* ht = hist + static_cast<std::size_t>(t) * ncp;
    std::memset(ht, 0, sizeof(int) * ncp);
    for (int i = b; i < e; ++i) {
      const double* xi = x + static_cast<std::size_t>(i) * Dim;
      int c = 0;
      for (int d = 0; d < Dim; ++d) c += (static_cast<int>((xi[d] - lo[d]) * inv) + 1) * stride[d];
      cellp[i] = c;
      ++ht[c];
    }
  }
  int* start = m.start.data();
  {
    int run = 0;
    for (std::int64_t c = 0; c < ncp; ++c) {
      start[c] = run;
      for (int t = 0; t < T; ++t) {
        int& v = hist[static_cast<std::size_t>(t) * ncp + c];
        const int k = v;
        v = run;
        run += k;
      }
    }
    start[ncp] = run;
  }
  int* idp = m.id.data();
  double* xsp[Dim];
  for (int d = 0; d < Dim; ++d) xsp[d] = m.xs[d].data();
#pragma omp parallel num_threads(T)
  {
    const int t = thread_id();
    int b, e;
    share(n, T, t, b, e);
    int* ht = hist + static_cast<std::size_t>(t) * ncp;
    for (int i = b; i < e; ++i) {
      const int p = ht[cellp[i]]++;
      idp[p] = i;
      for (int d = 0; d < Dim; ++d) xsp[d][p] = x[static_cast<std::size_t>(i) * Dim + d];
    }
  }
  for (int d = 0; d < Dim; ++d) g.xs[d] = xsp[d];
  g.id = idp;
  g.start = start;
  g.cell = cellp;

  // 4. The search. Any order: each thread a run of cells holding about n / T particles;
  // canonical: each thread a run of particle indices. The first thread writes into the caller's
  // arrays, the others into their stashes.
  const bool avx2 = uses_avx2();
  std::vector<std::int64_t> offset(T + 1, 0);
  bool overflow = false;
#pragma omp parallel num_threads(T)
  {
    const int t = thread_id();
    Thread<Dim>& th = *m.state[t];
    th.count = 0;
    th.candidates = 0.0;
    if (t == 0) {
      th.sink.reset_direct(pair_i, pair_j, w, dwdx, capacity);
    } else {
      th.sink.reset_stash();
    }
    int c0 = 0, c1 = 0;
    if (order == CellOrder::kAny) {
      int b, e;
      share(n, T, t, b, e);
      // The first cell whose particles start at or after b (cells of one thread never split).
      c0 = t == 0 ? 0 : static_cast<int>(std::lower_bound(start, start + ncp, b) - start);
      c1 = t == T - 1 ? static_cast<int>(ncp)
                      : static_cast<int>(std::lower_bound(start, start + ncp, e) - start);
      const int reach = Stencil<Dim>::reach(g);
      const int top = static_cast<int>(std::min<std::int64_t>(ncp, std::int64_t{c1} + reach + 1));
      th.base = start[c0];
      th.counts.assign(start[top] - th.base + 4, 0);  // 4 of padding for the 4-lane adds
#if CELL_LIST_X86
      if (avx2) {
        avx2::search_any(g, th, c0, c1);
      } else {
        generic::search_any(g, th, c0, c1);
      }
#else
      generic::search_any(g, th, c0, c1);
#endif
    } else {
      int b, e;
      share(n, T, t, b, e);
#if CELL_LIST_X86
      if (avx2) {
        avx2::search_canonical(g, th, b, e, countiac);
      } else {
        generic::search_canonical(g, th, b, e, countiac);
      }
#else
      generic::search_canonical(g, th, b, e, countiac);
#endif
    }
#pragma omp barrier
#pragma omp single
    {
      for (int k = 0; k < T; ++k) offset[k + 1] = offset[k] + m.state[k]->sink.count;
      overflow = offset[T] > capacity;
    }
    // The join: every other thread's stash after the first thread's records (the prefix sum).
    if (!overflow && t > 0) {
      const Sink<Dim>& s = th.sink;
      const std::int64_t o = offset[t];
      stream_ints(pair_i + o, s.pi, s.count);
      stream_ints(pair_j + o, s.pj, s.count);
      stream_doubles(w + o, s.w, s.count);
      stream_doubles(dwdx + o * Dim, s.dwdx, s.count * Dim);
    }
#if CELL_LIST_X86
    _mm_sfence();  // the streaming stores of this thread are visible before find returns
#endif
    if (order == CellOrder::kAny) {
      // countiac: a thread's own particles, plus what the threads before it counted for them
      // (their stencils reach a little past their last cell).
      const int b = th.base, e = th.base + (c1 > c0 ? start[c1] - start[c0] : 0);
      for (int p = b; p < e; ++p) {
        int v = th.counts[p - b];
        for (int k = 0; k < t; ++k) {
          const Thread<Dim>& o = *m.state[k];
          const int q = p - o.base;
          if (q >= 0 && q < static_cast<int>(o.counts.size()) - 4) v += o.counts[q];
        }
        countiac[idp[p]] = v;
      }
    }
  }
  for (int t = 0; t < T; ++t) m.candidates += m.state[t]->candidates;
  m.required = offset[T];
  if (overflow) return CellStatus::kCapacityExceeded;
  *niac = static_cast<int>(offset[T]);
  return CellStatus::kOk;
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace bgrid_bench
