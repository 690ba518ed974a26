// The canonical rows (canonical_rows.hpp): the pairs counted and placed per row, then each row
// sorted and its record written.
#include "canonical_rows.hpp"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstring>

#include "parallel.hpp"
#include "simd_isa.hpp"
#include "stream_store.hpp"

#if BGRID_X86_SIMD
#include <immintrin.h>
#endif

namespace bgrid::detail {

namespace {
// Pairs prefetched ahead in place_rows.
constexpr std::int64_t kAheadPairs = 64;
}  // namespace

void place_rows(int nparts, std::int64_t n, int threads, RowScratch& s, int* pair_j) {
  std::int32_t* cursors = s.cursors.ensure(static_cast<std::size_t>(nparts) * n);
  std::int32_t* start = s.row_start.ensure(n + 1);
  std::int64_t* sums = s.sums.ensure(threads + 1);
#pragma omp parallel num_threads(threads)
  {
    // Each part is counted, then placed, by one thread with its own row counts, so that no
    // two threads write one counter. The counts of the parts before it in a row are where its
    // pairs of that row go.
    const int t = thread_index(), team = team_size();
    for (int u = t; u < nparts; u += team) {
      std::int32_t* mine = cursors + static_cast<std::size_t>(u) * n;
      std::fill(mine, mine + n, 0);
      const int* si = s.parts[u].pair_i.data();
      const std::int64_t pairs = s.parts[u].pairs;
      // The counters and the rows are at scattered places: they are prefetched well ahead, so
      // that many misses are in flight at once.
      for (std::int64_t k = 0; k < pairs; ++k) {
        if (k + kAheadPairs < pairs) __builtin_prefetch(mine + si[k + kAheadPairs] - 1, 1);
        ++mine[si[k] - 1];
      }
    }
#pragma omp barrier
    std::int64_t i0, i1;
    split_range(n, team, t, i0, i1);
    std::int64_t sum = 0;
    for (std::int64_t i = i0; i < i1; ++i)
      for (int u = 0; u < nparts; ++u) sum += cursors[static_cast<std::size_t>(u) * n + i];
    sums[t + 1] = sum;
#pragma omp barrier
#pragma omp single
    {
      sums[0] = 0;
      for (int u = 0; u < team; ++u) sums[u + 1] += sums[u];
    }
    // The pair count fits an int, so every position does.
    auto at = static_cast<std::int32_t>(sums[t]);
    for (std::int64_t i = i0; i < i1; ++i) {
      start[i] = at;
      for (int u = 0; u < nparts; ++u) {
        std::int32_t& c = cursors[static_cast<std::size_t>(u) * n + i];
        const std::int32_t here = c;
        c = at;
        at += here;
      }
    }
    if (t == team - 1) start[n] = at;
#pragma omp barrier
    for (int u = t; u < nparts; u += team) {
      std::int32_t* mine = cursors + static_cast<std::size_t>(u) * n;
      const int* si = s.parts[u].pair_i.data();
      const int* sj = s.parts[u].pair_j.data();
      const std::int64_t pairs = s.parts[u].pairs;
      for (std::int64_t k = 0; k < pairs; ++k) {
        if (k + 2 * kAheadPairs < pairs) __builtin_prefetch(mine + si[k + 2 * kAheadPairs] - 1, 1);
        if (k + kAheadPairs < pairs) __builtin_prefetch(pair_j + mine[si[k + kAheadPairs] - 1], 1);
        pair_j[mine[si[k] - 1]++] = sj[k];
      }
    }
  }
}

namespace {

// Rows are short (a few partners). A row that fits one or two vector registers (8 lanes with
// AVX2, 16 or 32 with AVX-512) is sorted there, by odd-even transposition: `len` rounds of
// compare-exchange between neighbouring lanes (alternately the pairs from lane 0 and from lane
// 1) sort len values, and the lanes past the row hold INT_MAX, which never moves below a
// partner. No branch depends on the data: an insertion sort of random partners mispredicts at
// about every other step (on the shuffled 1000^2 lattice it took a third of the row pass, and
// the rows of 17 to 32 of the shuffled cluster took an eighth). Longer rows (a dense clump) are
// sorted by insertion, or by std::sort when long.
constexpr int kInsertionSortMax = 32;
// The partners' coordinates are prefetched this many pairs ahead.
constexpr std::int32_t kFillAhead = 64;

inline const int* sort_row_generic(int* row, int len) {
  if (len > kInsertionSortMax) {
    std::sort(row, row + len);
    return row;
  }
  for (int a = 1; a < len; ++a) {
    const int v = row[a];
    int b = a;
    for (; b > 0 && row[b - 1] > v; --b) row[b] = row[b - 1];
    row[b] = v;
  }
  return row;
}

#if BGRID_X86_SIMD
// The vector sorts leave the sorted row in `local` (whole registers: room for 32) and not in the
// row; the generic sort sorts the row in place and returns it.
BGRID_TARGET_AVX2 inline const int* sort_row_avx2(int* row, int len, int* local) {
  if (len > 8) return sort_row_generic(row, len);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(len), lane);
  __m256i v =
      _mm256_blendv_epi8(_mm256_set1_epi32(INT_MAX), _mm256_maskload_epi32(row, live), live);
  const __m256i even = _mm256_setr_epi32(1, 0, 3, 2, 5, 4, 7, 6);
  const __m256i odd = _mm256_setr_epi32(0, 2, 1, 4, 3, 6, 5, 7);
  for (int r = 0; r < len; ++r) {
    const __m256i w = _mm256_permutevar8x32_epi32(v, (r & 1) != 0 ? odd : even);
    const __m256i lo = _mm256_min_epi32(v, w), hi = _mm256_max_epi32(v, w);
    // The upper lane of each pair takes the larger value: lanes 1, 3, .. or 2, 4, ...
    v = (r & 1) != 0 ? _mm256_blend_epi32(lo, hi, 0x54) : _mm256_blend_epi32(lo, hi, 0xAA);
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(local), v);
  return local;
}

// 17 to 32 partners in two registers, a (values 0-15) and b (16-31): the rounds from lane 1 pair
// a's lane 15 with b's lane 0 across the two.
BGRID_TARGET_AVX512 inline const int* sort_row32_avx512(int* row, int len, int* local) {
  const auto live = static_cast<__mmask16>((1u << (len - 16)) - 1);
  __m512i a = _mm512_loadu_si512(row);
  __m512i b = _mm512_mask_loadu_epi32(_mm512_set1_epi32(INT_MAX), live, row + 16);
  const __m512i even = _mm512_setr_epi32(1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 15, 14);
  // Indices into (a, b) for _mm512_permutex2var_epi32: 0-15 in a, 16-31 in b.
  const __m512i odd_a = _mm512_setr_epi32(0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 16);
  const __m512i odd_b =
      _mm512_setr_epi32(15, 18, 17, 20, 19, 22, 21, 24, 23, 26, 25, 28, 27, 30, 29, 31);
  for (int r = 0; r < len; ++r) {
    __m512i wa, wb;
    __mmask16 max_a, max_b;
    if ((r & 1) == 0) {
      wa = _mm512_maskz_permutexvar_epi32(0xFFFF, even, a);
      wb = _mm512_maskz_permutexvar_epi32(0xFFFF, even, b);
      max_a = max_b = 0xAAAA;
    } else {
      wa = _mm512_maskz_permutex2var_epi32(0xFFFF, a, odd_a, b);
      wb = _mm512_maskz_permutex2var_epi32(0xFFFF, a, odd_b, b);
      max_a = 0x5554;  // lane 15 is the lower of its pair with b's lane 0
      max_b = 0x5555;  // lane 0 is the upper of that pair
    }
    const __m512i na = _mm512_mask_max_epi32(_mm512_maskz_min_epi32(0xFFFF, a, wa), max_a, a, wa);
    b = _mm512_mask_max_epi32(_mm512_maskz_min_epi32(0xFFFF, b, wb), max_b, b, wb);
    a = na;
  }
  _mm512_storeu_si512(local, a);
  _mm512_storeu_si512(local + 16, b);
  return local;
}

BGRID_TARGET_AVX512 inline const int* sort_row_avx512(int* row, int len, int* local) {
  if (len > 32) return sort_row_generic(row, len);
  if (len > 16) return sort_row32_avx512(row, len, local);
  const auto live = static_cast<__mmask16>((1u << len) - 1);
  __m512i v = _mm512_mask_loadu_epi32(_mm512_set1_epi32(INT_MAX), live, row);
  const __m512i even = _mm512_setr_epi32(1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 15, 14);
  const __m512i odd = _mm512_setr_epi32(0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 15);
  // The zero-masked forms with a full mask are the plain operations; GCC 12's plain forms start
  // from an undefined vector, which -Wmaybe-uninitialized reports here.
  for (int r = 0; r < len; ++r) {
    const bool o = (r & 1) != 0;
    const __m512i w = _mm512_maskz_permutexvar_epi32(0xFFFF, o ? odd : even, v);
    v = _mm512_mask_max_epi32(_mm512_maskz_min_epi32(0xFFFF, v, w), o ? 0x5554 : 0xAAAA, v, w);
  }
  _mm512_storeu_si512(local, v);
  return local;
}

#endif

// Sorts a row and returns where to read the sorted values: in `local` (room for 32) from the
// vector sorts, in the row itself from the generic one.
template <Isa I>
inline const int* sort_row(int* row, int len, int* local) {
#if BGRID_X86_SIMD
  if constexpr (I == Isa::kAvx512) return sort_row_avx512(row, len, local);
  if constexpr (I == Isa::kAvx2) return sort_row_avx2(row, len, local);
#endif
  (void)local;
  return sort_row_generic(row, len);
}

// Consecutive rows of pair_j sorted, and written back through a stage: the vector sorts store
// whole registers into it, and it is copied into pair_j a few thousand partners at a time,
// behind the rows still to be read. Stored straight into the row with a masked store, a sorted
// row made the next row's masked load wait for that store to reach the cache (their registers'
// footprints overlap): a fifth of the pairs-only row pass on the shuffled cluster.
class SortedRows {
 public:
  /// Rows from position `at` of pair_j on.
  SortedRows(int* pair_j, std::int64_t at) : pair_j_(pair_j), base_(at) {}
  SortedRows(const SortedRows&) = delete;
  SortedRows& operator=(const SortedRows&) = delete;
  ~SortedRows() { flush(); }

  /// Sorts the next row, [s, s + len) of pair_j; returns where its values can be read until
  /// the next call.
  template <Isa I>
  const int* sort(std::int64_t s, int len) {
    int* row = pair_j_ + s;
    const int* sorted = sort_row<I>(row, len, stage_ + filled_);
    if (sorted == row) {
      // Sorted in place: the stage holds the rows before it.
      flush();
      base_ = s + len;
      return row;
    }
    filled_ += len;
    if (filled_ >= kFlushAt) flush();  // the values stay in the stage until the next sort
    return sorted;
  }

 private:
  void flush() {
    std::memcpy(pair_j_ + base_, stage_, sizeof(int) * static_cast<std::size_t>(filled_));
    base_ += filled_;
    filled_ = 0;
  }
  static constexpr int kFlushAt = 2048;
  int* pair_j_;
  std::int64_t base_;
  int filled_ = 0;
  alignas(64) int stage_[kFlushAt + 32];
};

// The first row of part t of `team` parts: the rows are split at about equal pair counts.
inline std::int64_t first_row(const std::int32_t* row_start, std::int64_t n, int team, int t) {
  if (t == 0) return 0;
  if (t == team) return n;
  const std::int64_t total = row_start[n];
  const std::int64_t target = total * t / team;
  return std::lower_bound(row_start, row_start + n, target) - row_start;
}

// Rows [r0, r1): sorted, and their pair_i, w and dwdx written from row_start[r0] on, a batch at
// a time, with the kernel of the search's sink (pair_search.hpp).
template <Isa I, int Dim, KernelType Kind, bool kUniform>
inline void fill_range(const double* x, const double* h, double h0, std::int64_t r0,
                       std::int64_t r1, const std::int32_t* row_start, bool stream,
                       const SearchOutput& out) {
  SearchInput in;
  in.h0 = h0;
  WriteSink<Dim, Kind, kUniform, true> sink(in, out, nullptr, 0, stream);
  Batch<Dim> b;
  std::int64_t k = row_start[r0];
  const auto flush = [&]() {
    const int m = b.m;
    sink.need_factors(m);
    if (stream) {
      alignas(64) double w[kBatchRoom], dwdx[Dim * kBatchRoom];
      stream_copy_isa<I>(out.pair_i + k, b.i, m);
      sink.template evaluate<I>(b, m, w, dwdx, true);
      stream_copy_isa<I>(out.w + k, w, m);
      stream_copy_isa<I>(out.dwdx + k * Dim, dwdx, m * Dim);
    } else {
      std::memcpy(out.pair_i + k, b.i, sizeof(int) * m);
      sink.template evaluate<I>(b, m, out.w + k, out.dwdx + k * Dim, false);
    }
    k += m;
    b.m = 0;
  };
  const int* pj = out.pair_j;
  SortedRows rows(out.pair_j, row_start[r0]);
  // The partners' coordinates are prefetched kFillAhead pairs ahead, one per pair, from the
  // rows not sorted yet (the same partners).
  const std::int32_t ahead_end = row_start[r1] - kFillAhead;
  for (std::int64_t i = r0; i < r1; ++i) {
    const std::int32_t s = row_start[i], e = row_start[i + 1];
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x[i * Dim + d];
    const double hi = kUniform ? 0.0 : h[i];
    const int* sorted = rows.template sort<I>(s, e - s);
    for (std::int32_t q = 0; q < e - s; ++q) {
      if (s + q < ahead_end) {
        const std::int64_t ja = pj[s + q + kFillAhead] - 1;
        __builtin_prefetch(x + ja * Dim);
        if constexpr (!kUniform) __builtin_prefetch(h + ja);
      }
      if (b.m == kBatch) flush();
      const std::int64_t j = sorted[q] - 1;
      const int m = b.m;
      double dx[Dim];
      b.r2[m] = squared_distance<Dim>(xi, x + j * Dim, dx);
      for (int d = 0; d < Dim; ++d) b.dx[d][m] = dx[d];
      if constexpr (!kUniform) b.hbar[m] = (hi + h[j]) * 0.5;
      b.i[m] = static_cast<int>(i + 1);
      b.m = m + 1;
    }
  }
  if (b.m > 0) flush();
}

// One entry point per instruction set, as for the search (search_driver.hpp).
template <int Dim, KernelType Kind, bool kUniform>
BGRID_FLATTEN void fill_generic(const double* x, const double* h, double h0, std::int64_t r0,
                                std::int64_t r1, const std::int32_t* row_start, bool stream,
                                const SearchOutput& out) {
  fill_range<Isa::kGeneric, Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
}
#if BGRID_X86_SIMD
template <int Dim, KernelType Kind, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX2 void fill_avx2(const double* x, const double* h, double h0,
                                               std::int64_t r0, std::int64_t r1,
                                               const std::int32_t* row_start, bool stream,
                                               const SearchOutput& out) {
  fill_range<Isa::kAvx2, Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
}
template <int Dim, KernelType Kind, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX512 void fill_avx512(const double* x, const double* h, double h0,
                                                   std::int64_t r0, std::int64_t r1,
                                                   const std::int32_t* row_start, bool stream,
                                                   const SearchOutput& out) {
  fill_range<Isa::kAvx512, Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
}
#endif

// The rows are filled in kChunksPerThread chunks of equal pairs per thread, which the threads
// take in turn as they become free (a thread on a slower or busier core takes fewer); every
// row's place is fixed by row_start, so who fills it does not matter.
constexpr int kChunksPerThread = 16;

template <int Dim, KernelType Kind, bool kUniform>
void fill_kernel(const double* x, const double* h, double h0, std::int64_t n,
                 const std::int32_t* row_start, int parts, bool stream, const SearchOutput& out) {
  const Isa isa = active_isa();
  std::atomic<int> next_chunk{0};
#pragma omp parallel num_threads(parts)
  {
    const int chunks = team_size() * kChunksPerThread;
    for_each_chunk(next_chunk, chunks, [&](int c) {
      const std::int64_t r0 = first_row(row_start, n, chunks, c);
      const std::int64_t r1 = first_row(row_start, n, chunks, c + 1);
      if (r0 >= r1) return;
#if BGRID_X86_SIMD
      if (isa == Isa::kAvx512) {
        fill_avx512<Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
      } else if (isa == Isa::kAvx2) {
        fill_avx2<Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
      } else {
        fill_generic<Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
      }
#else
      (void)isa;
      fill_generic<Dim, Kind, kUniform>(x, h, h0, r0, r1, row_start, stream, out);
#endif
    });
    if (stream) stream_fence();
  }
}

template <int Dim, KernelType Kind>
void fill_values(const double* x, const double* h, double h0, std::int64_t n,
                 const std::int32_t* row_start, int parts, bool stream, const SearchOutput& out) {
  if (h == nullptr) {
    fill_kernel<Dim, Kind, true>(x, h, h0, n, row_start, parts, stream, out);
  } else {
    fill_kernel<Dim, Kind, false>(x, h, h0, n, row_start, parts, stream, out);
  }
}

// Pairs only: rows [r0, r1) sorted, with the vector sorts of fill_range (a scalar insertion sort
// of random partners mispredicts at about every other step), and their pair_i written.
template <Isa I>
inline void sort_range(std::int64_t r0, std::int64_t r1, const std::int32_t* row_start,
                       const SearchOutput& out) {
  SortedRows rows(out.pair_j, row_start[r0]);
  for (std::int64_t i = r0; i < r1; ++i) {
    const std::int32_t s = row_start[i], e = row_start[i + 1];
    rows.template sort<I>(s, e - s);
    std::fill(out.pair_i + s, out.pair_i + e, static_cast<int>(i + 1));
  }
}

BGRID_FLATTEN void sort_generic(std::int64_t r0, std::int64_t r1, const std::int32_t* row_start,
                                const SearchOutput& out) {
  sort_range<Isa::kGeneric>(r0, r1, row_start, out);
}
#if BGRID_X86_SIMD
BGRID_FLATTEN BGRID_TARGET_AVX2 void sort_avx2(std::int64_t r0, std::int64_t r1,
                                               const std::int32_t* row_start,
                                               const SearchOutput& out) {
  sort_range<Isa::kAvx2>(r0, r1, row_start, out);
}
BGRID_FLATTEN BGRID_TARGET_AVX512 void sort_avx512(std::int64_t r0, std::int64_t r1,
                                                   const std::int32_t* row_start,
                                                   const SearchOutput& out) {
  sort_range<Isa::kAvx512>(r0, r1, row_start, out);
}
#endif

// Pairs only: the rows sorted and pair_i written, in chunks as fill_kernel's.
void fill_pairs(std::int64_t n, const std::int32_t* row_start, int parts, const SearchOutput& out) {
  const Isa isa = active_isa();
  std::atomic<int> next_chunk{0};
#pragma omp parallel num_threads(parts)
  {
    const int chunks = team_size() * kChunksPerThread;
    for_each_chunk(next_chunk, chunks, [&](int c) {
      const std::int64_t r0 = first_row(row_start, n, chunks, c);
      const std::int64_t r1 = first_row(row_start, n, chunks, c + 1);
#if BGRID_X86_SIMD
      if (isa == Isa::kAvx512) return sort_avx512(r0, r1, row_start, out);
      if (isa == Isa::kAvx2) return sort_avx2(r0, r1, row_start, out);
#else
      (void)isa;
#endif
      sort_generic(r0, r1, row_start, out);
    });
  }
}

}  // namespace

template <int Dim>
void fill_rows(const double* x, const double* h, double h0, KernelType kind, bool kernel,
               std::int64_t n, const std::int32_t* row_start, int parts, bool stream,
               const SearchOutput& out) {
  if (row_start[n] == 0) return;
  if (!kernel) return fill_pairs(n, row_start, parts, out);
  switch (kind) {
    case KernelType::kCubicSpline:
      return fill_values<Dim, KernelType::kCubicSpline>(x, h, h0, n, row_start, parts, stream, out);
    case KernelType::kGaussian:
      return fill_values<Dim, KernelType::kGaussian>(x, h, h0, n, row_start, parts, stream, out);
    case KernelType::kQuinticSpline:
      break;
  }
  fill_values<Dim, KernelType::kQuinticSpline>(x, h, h0, n, row_start, parts, stream, out);
}

template void fill_rows<1>(const double*, const double*, double, KernelType, bool, std::int64_t,
                           const std::int32_t*, int, bool, const SearchOutput&);
template void fill_rows<2>(const double*, const double*, double, KernelType, bool, std::int64_t,
                           const std::int32_t*, int, bool, const SearchOutput&);
template void fill_rows<3>(const double*, const double*, double, KernelType, bool, std::int64_t,
                           const std::int32_t*, int, bool, const SearchOutput&);

}  // namespace bgrid::detail
