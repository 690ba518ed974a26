// The hot loop of the any-order search on a run grid (run_grid.hpp): for each particle a, in
// cell order, the candidates of its half stencil, as runs of consecutive particles, tested with
// plain vector loads from the per-axis copies. Each pair is tested once, from the particle with
// the smaller new number; the test counts the partners in countiac (by new number) and hands
// the accepted pairs to a sink as in pair_search.hpp, already in the caller's indices with
// pair_i < pair_j: a pair whose first particle has the larger caller's index is turned round,
// its indices swapped and dx made 0 - dx. That is x_i - x_j to the bit: a - b = -(b - a)
// exactly, and where a = b, 0 - (+0) is +0 like a - b (a sign flip would give -0).
#ifndef BGRID_SRC_RUN_SEARCH_HPP
#define BGRID_SRC_RUN_SEARCH_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "candidate_filter.hpp"
#include "pair_search.hpp"
#include "simd_isa.hpp"

#if BGRID_X86_SIMD
#include <immintrin.h>
#endif

namespace bgrid::detail {

/// The runs of particle a's half stencil, [lo[r], hi[r]) for r < the returned count: the rest
/// of its own cell and the next cell; the three cells after, beside and before it in the next
/// row; in 3-D also three cells of each of the three rows of the next plane. Together they hold
/// every particle after a that can be its partner, each once.
template <int Dim>
inline int half_stencil(const SearchInput& in, std::int64_t a, std::int64_t* lo, std::int64_t* hi) {
  const std::int64_t c = in.run_cell[a];
  const std::int64_t* s = in.start;
  lo[0] = a + 1;
  hi[0] = s[c + 2];
  if constexpr (Dim == 1) return 1;
  lo[1] = s[c + in.row - 1];
  hi[1] = s[c + in.row + 2];
  if constexpr (Dim == 2) return 2;
  for (int r = 0; r < 3; ++r) {
    const std::int64_t e = c + in.plane + (r - 1) * in.row;
    lo[2 + r] = s[e - 1];
    hi[2 + r] = s[e + 2];
  }
  return 5;
}

/// The candidates in the runs [lo[r], hi[r]) for r < runs (the first may be empty).
inline std::int64_t run_candidates(const std::int64_t* lo, const std::int64_t* hi, int runs) {
  std::int64_t c = 0;
  for (int r = 0; r < runs; ++r) c += std::max<std::int64_t>(0, hi[r] - lo[r]);
  return c;
}

/// The portable test of the run [p, stop) against particle a (see filter_generic).
template <int Dim, bool kUniform, bool kStore = true, bool kValues = true>
inline void run_filter_generic(const SearchInput& in, std::int32_t a, const double* xa, double ha,
                               std::int64_t p, std::int64_t stop, Batch<Dim>& b, int* counts) {
  int m = b.m;
  for (; p < stop; ++p) {
    double xj[Dim], dx[Dim];
    for (int d = 0; d < Dim; ++d) xj[d] = in.axis[d][p];
    const double r2 = squared_distance<Dim>(xa, xj, dx);
    bool ok;
    double hbar = 0.0;
    if constexpr (kUniform) {
      (void)ha;
      ok = r2 < in.filter.threshold;
    } else {
      hbar = (ha + in.filter.h[p]) * 0.5;
      ok = std::sqrt(r2) < in.filter.scale * hbar;
    }
    if constexpr (kStore) {
      const std::int32_t ia = in.run_perm[a], ip = in.run_perm[p];
      const bool swap = ia > ip;
      b.i[m] = (swap ? ip : ia) + 1;
      b.j[m] = (swap ? ia : ip) + 1;
      if constexpr (kValues) {
        for (int d = 0; d < Dim; ++d) b.dx[d][m] = swap ? 0.0 - dx[d] : dx[d];
        b.r2[m] = r2;
        if constexpr (!kUniform) b.hbar[m] = hbar;
      }
      counts[p] += ok ? 1 : 0;
    }
    m += ok ? 1 : 0;
  }
  b.m = m;
}

#if BGRID_X86_SIMD

/// Four candidates at a time (see filter_avx2); the lanes past the run take a's own coordinates
/// and h, so that they compute dx = 0 and raise nothing.
template <int Dim, bool kUniform, bool kStore = true, bool kValues = true>
BGRID_TARGET_AVX2 inline void run_filter_avx2(const SearchInput& in, std::int32_t a,
                                              const double* xa, double ha, std::int64_t p,
                                              std::int64_t stop, Batch<Dim>& b, int* counts) {
  __m256d va[Dim];
  for (int d = 0; d < Dim; ++d) va[d] = _mm256_set1_pd(xa[d]);
  const __m256d threshold = _mm256_set1_pd(in.filter.threshold);
  const __m256d vha = _mm256_set1_pd(ha), half = _mm256_set1_pd(0.5);
  const __m256d scale = _mm256_set1_pd(in.filter.scale);
  const __m128i va_id = _mm_set1_epi32(in.run_perm[a]), one = _mm_set1_epi32(1);
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  const __m256i lane64 = _mm256_set_epi64x(3, 2, 1, 0);
  const __m256d zero = _mm256_setzero_pd();
  int m = b.m;
  for (; p < stop; p += 4) {
    const std::int64_t left = stop - p;
    const __m256i live = _mm256_cmpgt_epi64(_mm256_set1_epi64x(left), lane64);
    const __m256d livepd = _mm256_castsi256_pd(live);
    __m256d d[Dim];
    for (int k = 0; k < Dim; ++k) {
      const __m256d xj =
          left >= 4 ? _mm256_loadu_pd(in.axis[k] + p) : _mm256_maskload_pd(in.axis[k] + p, live);
      d[k] = _mm256_sub_pd(va[k], _mm256_blendv_pd(va[k], xj, livepd));
    }
    __m256d r2 = _mm256_mul_pd(d[0], d[0]);
    for (int k = 1; k < Dim; ++k) r2 = _mm256_add_pd(r2, _mm256_mul_pd(d[k], d[k]));
    __m256d ok, hbar = _mm256_setzero_pd();
    if constexpr (kUniform) {
      ok = _mm256_cmp_pd(r2, threshold, _CMP_LT_OQ);
    } else {
      const __m256d hj =
          left >= 4 ? _mm256_loadu_pd(in.filter.h + p) : _mm256_maskload_pd(in.filter.h + p, live);
      hbar = _mm256_mul_pd(_mm256_add_pd(vha, _mm256_blendv_pd(vha, hj, livepd)), half);
      ok = _mm256_cmp_pd(_mm256_sqrt_pd(r2), _mm256_mul_pd(scale, hbar), _CMP_LT_OQ);
    }
    const int mask = _mm256_movemask_pd(_mm256_and_pd(ok, livepd));
    if constexpr (kStore) {
      // The partners' countiac: +1 in the accepted lanes (the others are neither read nor
      // written, so nothing past the run is touched).
      const __m128i accepted = _mm256_castsi256_si128(
          _mm256_permutevar8x32_epi32(_mm256_castpd_si256(_mm256_and_pd(ok, livepd)),
                                      _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0)));
      _mm_maskstore_epi32(counts + p, accepted,
                          _mm_sub_epi32(_mm_maskload_epi32(counts + p, accepted), accepted));
      // The caller's indices, and the pairs whose first particle has the larger one turned.
      const __m128i live32 =
          _mm_cmpgt_epi32(_mm_set1_epi32(static_cast<int>(std::min<std::int64_t>(left, 4))), lane);
      const __m128i id = _mm_maskload_epi32(in.run_perm + p, live32);
      const __m128i swap = _mm_cmpgt_epi32(va_id, id);
      const __m256d swap64 = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(swap));
      const __m128i pack = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress[mask]));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(b.i + m),
                       _mm_shuffle_epi8(_mm_add_epi32(_mm_min_epi32(va_id, id), one), pack));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(b.j + m),
                       _mm_shuffle_epi8(_mm_add_epi32(_mm_max_epi32(va_id, id), one), pack));
      if constexpr (kValues) {
        for (int k = 0; k < Dim; ++k)
          d[k] = _mm256_blendv_pd(d[k], _mm256_sub_pd(zero, d[k]), swap64);
        store_packed_avx2<Dim, kUniform>(b, m, mask, d, r2, hbar);
      }
    }
    m += __builtin_popcount(static_cast<unsigned>(mask));
  }
  b.m = m;
}

/// Eight candidates at a time, with masked loads for the last ones and compresses for the
/// accepted.
template <int Dim, bool kUniform, bool kStore = true, bool kValues = true>
BGRID_TARGET_AVX512 inline void run_filter_avx512(const SearchInput& in, std::int32_t a,
                                                  const double* xa, double ha, std::int64_t p,
                                                  std::int64_t stop, Batch<Dim>& b, int* counts) {
  __m512d va[Dim];
  for (int d = 0; d < Dim; ++d) va[d] = _mm512_set1_pd(xa[d]);
  const __m512d threshold = _mm512_set1_pd(in.filter.threshold);
  const __m512d vha = _mm512_set1_pd(ha), half = _mm512_set1_pd(0.5);
  const __m512d scale = _mm512_set1_pd(in.filter.scale);
  const __m256i va_id = _mm256_set1_epi32(in.run_perm[a]), one = _mm256_set1_epi32(1);
  const __m512d zero = _mm512_setzero_pd();
  int m = b.m;
  for (; p < stop; p += 8) {
    const std::int64_t left = stop - p;
    const __mmask8 live = left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    __m512d d[Dim];
    for (int k = 0; k < Dim; ++k)
      d[k] = _mm512_sub_pd(va[k], _mm512_mask_loadu_pd(va[k], live, in.axis[k] + p));
    __m512d r2 = _mm512_mul_pd(d[0], d[0]);
    for (int k = 1; k < Dim; ++k) r2 = _mm512_add_pd(r2, _mm512_mul_pd(d[k], d[k]));
    __mmask8 ok;
    __m512d hbar = _mm512_setzero_pd();
    if constexpr (kUniform) {
      ok = _mm512_mask_cmp_pd_mask(live, r2, threshold, _CMP_LT_OQ);
    } else {
      const __m512d hj = _mm512_mask_loadu_pd(vha, live, in.filter.h + p);
      hbar = _mm512_mul_pd(_mm512_add_pd(vha, hj), half);
      ok = _mm512_mask_cmp_pd_mask(live, _mm512_maskz_sqrt_pd(live, r2), _mm512_mul_pd(scale, hbar),
                                   _CMP_LT_OQ);
    }
    if constexpr (kStore) {
      // The partners' countiac: +1 in the accepted lanes, which alone are read and written.
      const __m256i c = _mm256_maskz_loadu_epi32(ok, counts + p);
      _mm256_mask_storeu_epi32(counts + p, ok, _mm256_add_epi32(c, _mm256_set1_epi32(1)));
      // The caller's indices, and the pairs whose first particle has the larger one turned.
      const __m256i id = _mm256_mask_loadu_epi32(va_id, live, in.run_perm + p);
      const __mmask8 swap = _mm256_cmpgt_epi32_mask(va_id, id);
      _mm256_storeu_si256(
          reinterpret_cast<__m256i*>(b.i + m),
          _mm256_maskz_compress_epi32(ok, _mm256_add_epi32(_mm256_min_epi32(va_id, id), one)));
      _mm256_storeu_si256(
          reinterpret_cast<__m256i*>(b.j + m),
          _mm256_maskz_compress_epi32(ok, _mm256_add_epi32(_mm256_max_epi32(va_id, id), one)));
      if constexpr (kValues) {
        for (int k = 0; k < Dim; ++k)
          _mm512_storeu_pd(b.dx[k] + m, _mm512_maskz_compress_pd(
                                            ok, _mm512_mask_sub_pd(d[k], swap, zero, d[k])));
        _mm512_storeu_pd(b.r2 + m, _mm512_maskz_compress_pd(ok, r2));
        if constexpr (!kUniform) _mm512_storeu_pd(b.hbar + m, _mm512_maskz_compress_pd(ok, hbar));
      }
    }
    m += __builtin_popcount(static_cast<unsigned>(ok));
  }
  b.m = m;
}

#endif  // BGRID_X86_SIMD

/// The run test of instruction set I (kStore false: count only; kValues false: the pairs and
/// the counts without dx, r2 and hbar, for a sink that evaluates no kernel).
template <Isa I, int Dim, bool kUniform, bool kStore = true, bool kValues = true>
inline void run_filter(const SearchInput& in, std::int32_t a, const double* xa, double ha,
                       std::int64_t p, std::int64_t stop, Batch<Dim>& b, int* counts) {
#if BGRID_X86_SIMD
  if constexpr (I == Isa::kAvx512) {
    run_filter_avx512<Dim, kUniform, kStore, kValues>(in, a, xa, ha, p, stop, b, counts);
  } else if constexpr (I == Isa::kAvx2) {
    run_filter_avx2<Dim, kUniform, kStore, kValues>(in, a, xa, ha, p, stop, b, counts);
  } else {
    run_filter_generic<Dim, kUniform, kStore, kValues>(in, a, xa, ha, p, stop, b, counts);
  }
#else
  run_filter_generic<Dim, kUniform, kStore, kValues>(in, a, xa, ha, p, stop, b, counts);
#endif
}

/// Runs the test of instruction set I over particles [i0, i1) in cell order and calls
/// sink.flush<I>(batch) whenever the batch is full, and once at the end (see scan_body).
template <Isa I, int Dim, bool kUniform, class Sink>
inline void run_scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
  Batch<Dim> b;
  int* counts = sink.countiac;  // the partners are counted here, the particles by sink.row()
  for (std::int64_t a = i0; a < i1; ++a) {
    double xa[Dim];
    for (int d = 0; d < Dim; ++d) xa[d] = in.axis[d][a];
    const double ha = kUniform ? 0.0 : in.filter.h[a];
    std::int64_t lo[5], hi[5];
    const int runs = half_stencil<Dim>(in, a, lo, hi);
    const std::int64_t candidates = run_candidates(lo, hi, runs);
    // Room for all of a's candidates: flush first if needed, then test its runs whole. A particle
    // with more candidates than a batch holds (a dense clump) is tested in pieces.
    if (b.m + candidates > kBatch && b.m > 0) {
      sink.template flush<I>(b);
      b.m = 0;
    }
    std::int64_t accepted = -b.m;  // pairs of a: the batch growth, across flushes
    for (int r = 0; r < runs; ++r) {
      if (candidates <= kBatch) {
        run_filter<I, Dim, kUniform, true, Sink::kValues>(in, static_cast<std::int32_t>(a), xa, ha,
                                                          lo[r], hi[r], b, counts);
        continue;
      }
      for (std::int64_t p = lo[r]; p < hi[r];) {
        const std::int64_t stop = std::min<std::int64_t>(hi[r], p + (kBatch - b.m));
        run_filter<I, Dim, kUniform, true, Sink::kValues>(in, static_cast<std::int32_t>(a), xa, ha,
                                                          p, stop, b, counts);
        p = stop;
        if (b.m == kBatch) {
          accepted += b.m;
          sink.template flush<I>(b);
          b.m = 0;
        }
      }
    }
    sink.row(a, accepted + b.m);
  }
  if (b.m > 0) sink.template flush<I>(b);
}

/// The number of pairs of particles [i0, i1), nothing written.
template <Isa I, int Dim, bool kUniform>
inline std::int64_t run_count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  Batch<Dim> b;
  std::int64_t total = 0;
  for (std::int64_t a = i0; a < i1; ++a) {
    double xa[Dim];
    for (int d = 0; d < Dim; ++d) xa[d] = in.axis[d][a];
    const double ha = kUniform ? 0.0 : in.filter.h[a];
    std::int64_t lo[5], hi[5];
    const int runs = half_stencil<Dim>(in, a, lo, hi);
    b.m = 0;  // one particle's pairs fit an int; a range's need not
    for (int r = 0; r < runs; ++r)
      run_filter<I, Dim, kUniform, false>(in, static_cast<std::int32_t>(a), xa, ha, lo[r], hi[r], b,
                                          nullptr);
    total += b.m;
  }
  return total;
}

/// The number of pairs of particles [i0, i1) of a 1-D run grid whose particles lie in
/// increasing x, with one h (the canonical order's sorted path: its numbering is the caller's).
/// The test's squared distance from a then grows with the candidate's number (rounding is
/// monotone), so a's partners are the particles after it up to the first that fails, within its
/// half stencil; and every partner of a is a partner of a + 1 too, if after it, since a + 1 is no
/// farther from it. So one cursor runs once over the particles, a few operations each, where
/// run_count_body tests every candidate of every particle; the count is the same.
inline std::int64_t count_sorted_1d(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  const double* x = in.axis[0];
  const double threshold = in.filter.threshold;
  std::int64_t total = 0, p = i0 + 1;
  for (std::int64_t a = i0; a < i1; ++a) {
    const std::int64_t limit = in.start[in.run_cell[a] + 2];
    const double xa = x[a];
    p = std::max(p, a + 1);
    while (p < limit) {
      const double d = xa - x[p];
      if (!(d * d < threshold)) break;
      ++p;
    }
    total += p - (a + 1);
  }
  return total;
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_RUN_SEARCH_HPP
