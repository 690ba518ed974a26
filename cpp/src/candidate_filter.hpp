// The candidate test of the hot loop, in a portable form and with AVX2 intrinsics (which the
// AVX-512 search uses too).
//
// Each variant takes candidates outer[p, stop) of particle i, decides the legacy test exactly
// (r2 summed in the legacy order, compared with the exact threshold, or sqrt(r2) < scale*hbar for
// variable h) and appends the accepted ones, in order, to the batch. The vector variants do the
// same IEEE operations per lane; they only replace the scalar compaction by a compress.
#ifndef BGRID_SRC_CANDIDATE_FILTER_HPP
#define BGRID_SRC_CANDIDATE_FILTER_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "simd_isa.hpp"

#if BGRID_X86_SIMD
#include <immintrin.h>
#endif

namespace bgrid::detail {

/// Pairs per batch: accepted candidates are gathered, then their kernels are evaluated together.
constexpr int kBatch = 256;
/// Room after the batch for the full-width stores of the vector filters and kernel groups.
constexpr int kBatchSlack = 8;
constexpr int kBatchRoom = kBatch + kBatchSlack;

/// Accepted pairs in canonical order: 1-based i and j, as the pair list holds them, and what the
/// filter computed for them (dx = x_i - x_j, r2 and, for variable h, hbar), so that the kernels
/// need not gather the coordinates again.
template <int Dim>
struct Batch {
  int m = 0;
  alignas(64) std::int32_t i[kBatchRoom];
  alignas(64) std::int32_t j[kBatchRoom];
  alignas(64) double dx[Dim][kBatchRoom];
  alignas(64) double r2[kBatchRoom];
  alignas(64) double hbar[kBatchRoom];
};

/// What the filter needs to know about the particles.
struct FilterInput {
  const double* x = nullptr;  // x(dim, n)
  const double* h = nullptr;  // per-particle h (variable-h searches only)
  double scale = 0.0;         // scale_k
  double threshold = 0.0;     // uniform h: accept r2 < threshold (= sqrt(r2) < scale*h)
  const std::int32_t* outer = nullptr;
};

/// The outcome of each candidate that a filter tests, one bit each (1: accepted), appended in
/// order to a stream of words: a particle's accepted candidates in a few bits, for a later pass
/// that fills them without testing again (pair_search.hpp: keep_body, replay_body).
struct CandidateBits {
  std::uint64_t* words = nullptr;
  std::uint64_t held_bits = 0;  // the bits after the last stored word
  int held = 0;                 // how many
  std::int64_t stored = 0;      // words stored

  /// Appends the k low bits of mask (the bits above them are zero).
  inline void append(std::uint64_t mask, int k) {
    held_bits |= mask << held;
    held += k;
    if (held >= 64) {
      words[stored++] = held_bits;
      held -= 64;
      held_bits = held > 0 ? mask >> (k - held) : 0;
    }
  }
  /// Stores the held bits (a partial word, after the stored ones).
  void finish() const {
    if (held > 0) words[stored] = held_bits;
  }
};

/// r2 of a pair, summed in the legacy order; dx receives x_i - x_j.
template <int Dim>
inline double squared_distance(const double* xi, const double* xj, double* dx) {
  dx[0] = xi[0] - xj[0];
  double r2 = dx[0] * dx[0];
  if constexpr (Dim >= 2) {
    dx[1] = xi[1] - xj[1];
    r2 = r2 + dx[1] * dx[1];
  }
  if constexpr (Dim >= 3) {
    dx[2] = xi[2] - xj[2];
    r2 = r2 + dx[2] * dx[2];
  }
  return r2;
}

/// The portable filter: every candidate is stored and the count advances only on acceptance,
/// so the loop has no unpredictable branch. Without kStore only b.m counts (a counting pass);
/// with kBits the outcomes are appended to `bits` too.
template <int Dim, bool kUniform, bool kStore = true, bool kBits = false>
inline void filter_generic(const FilterInput& in, std::int32_t i, const double* xi, double hi,
                           std::int64_t p, std::int64_t stop, Batch<Dim>& b,
                           CandidateBits* bits = nullptr) {
  int m = b.m;
  for (; p < stop; ++p) {
    const std::int32_t j = in.outer[p];
    double dx[Dim];
    const double r2 = squared_distance<Dim>(xi, in.x + static_cast<std::int64_t>(j) * Dim, dx);
    bool ok;
    double hbar = 0.0;
    if constexpr (kUniform) {
      (void)hi;
      ok = r2 < in.threshold;
    } else {
      hbar = (hi + in.h[j]) * 0.5;
      ok = std::sqrt(r2) < in.scale * hbar;
    }
    if constexpr (kStore) {
      b.i[m] = i + 1;
      b.j[m] = j + 1;
      for (int d = 0; d < Dim; ++d) b.dx[d][m] = dx[d];
      b.r2[m] = r2;
      if constexpr (!kUniform) b.hbar[m] = hbar;
    }
    if constexpr (kBits) bits->append(ok ? 1 : 0, 1);
    m += ok ? 1 : 0;
  }
  b.m = m;
}

#if BGRID_X86_SIMD

/// The coordinates of four particles j, one vector per axis, from plain loads: on AMD Zen 3 a
/// 4-lane gather costs more than the loads it replaces (the 1000^2 lattice: 110 ms with gathers,
/// 94 ms with loads). The lanes of a partial vector hold j = 0 (a valid particle); the caller
/// blends them away.
template <int Dim>
BGRID_TARGET_AVX2 inline void load_coordinates_avx2(const double* x, const std::int32_t* js,
                                                    __m256d* c) {
  const double* x0 = x + static_cast<std::int64_t>(js[0]) * Dim;
  const double* x1 = x + static_cast<std::int64_t>(js[1]) * Dim;
  const double* x2 = x + static_cast<std::int64_t>(js[2]) * Dim;
  const double* x3 = x + static_cast<std::int64_t>(js[3]) * Dim;
  if constexpr (Dim == 1) {
    c[0] = _mm256_set_pd(*x3, *x2, *x1, *x0);
  } else {
    // (x, y) of j0 and j2 in one register, of j1 and j3 in the other; unpacking gives x and y.
    const __m256d even = _mm256_set_m128d(_mm_loadu_pd(x2), _mm_loadu_pd(x0));
    const __m256d odd = _mm256_set_m128d(_mm_loadu_pd(x3), _mm_loadu_pd(x1));
    c[0] = _mm256_unpacklo_pd(even, odd);
    c[1] = _mm256_unpackhi_pd(even, odd);
    if constexpr (Dim == 3) c[2] = _mm256_set_pd(x3[2], x2[2], x1[2], x0[2]);
  }
}

// The compress tables of filter_avx2, indexed by the 4-bit mask of accepted candidates: byte
// shuffles that move the selected 32-bit lanes of a 4-lane mask to the front.
alignas(16) inline constexpr std::int8_t kCompress[16][16] = {
    {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1},
    {4, 5, 6, 7, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 4, 5, 6, 7, -1, -1, -1, -1, -1, -1, -1, -1},
    {8, 9, 10, 11, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 8, 9, 10, 11, -1, -1, -1, -1, -1, -1, -1, -1},
    {4, 5, 6, 7, 8, 9, 10, 11, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, -1, -1, -1, -1},
    {12, 13, 14, 15, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 12, 13, 14, 15, -1, -1, -1, -1, -1, -1, -1, -1},
    {4, 5, 6, 7, 12, 13, 14, 15, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 4, 5, 6, 7, 12, 13, 14, 15, -1, -1, -1, -1},
    {8, 9, 10, 11, 12, 13, 14, 15, -1, -1, -1, -1, -1, -1, -1, -1},
    {0, 1, 2, 3, 8, 9, 10, 11, 12, 13, 14, 15, -1, -1, -1, -1},
    {4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, -1, -1, -1, -1},
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}};
// Permutations of 32-bit lanes that move the selected 64-bit lanes of a 4-lane mask to the
// front (for dx, r2 and hbar).
alignas(32) inline constexpr std::int32_t kCompress64[16][8] = {
    {0, 1, 0, 1, 0, 1, 0, 1}, {0, 1, 0, 1, 0, 1, 0, 1}, {2, 3, 0, 1, 0, 1, 0, 1},
    {0, 1, 2, 3, 0, 1, 0, 1}, {4, 5, 0, 1, 0, 1, 0, 1}, {0, 1, 4, 5, 0, 1, 0, 1},
    {2, 3, 4, 5, 0, 1, 0, 1}, {0, 1, 2, 3, 4, 5, 0, 1}, {6, 7, 0, 1, 0, 1, 0, 1},
    {0, 1, 6, 7, 0, 1, 0, 1}, {2, 3, 6, 7, 0, 1, 0, 1}, {0, 1, 2, 3, 6, 7, 0, 1},
    {4, 5, 6, 7, 0, 1, 0, 1}, {0, 1, 4, 5, 6, 7, 0, 1}, {2, 3, 4, 5, 6, 7, 0, 1},
    {0, 1, 2, 3, 4, 5, 6, 7}};

/// The accepted lanes (mask) of dx, r2 and (variable h) hbar, moved to the front and stored at
/// position m of the batch.
template <int Dim, bool kUniform>
BGRID_TARGET_AVX2 inline void store_packed_avx2(Batch<Dim>& b, int m, int mask, const __m256d* d,
                                                __m256d r2, __m256d hbar) {
  const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress64[mask]));
  for (int a = 0; a < Dim; ++a)
    _mm256_storeu_ps(reinterpret_cast<float*>(b.dx[a] + m),
                     _mm256_permutevar8x32_ps(_mm256_castpd_ps(d[a]), perm));
  _mm256_storeu_ps(reinterpret_cast<float*>(b.r2 + m),
                   _mm256_permutevar8x32_ps(_mm256_castpd_ps(r2), perm));
  if constexpr (!kUniform)
    _mm256_storeu_ps(reinterpret_cast<float*>(b.hbar + m),
                     _mm256_permutevar8x32_ps(_mm256_castpd_ps(hbar), perm));
}

/// Four candidates at a time: plain loads, the test, and a compress through a shuffle table.
template <int Dim, bool kUniform, bool kStore = true, bool kBits = false>
BGRID_TARGET_AVX2 inline void filter_avx2(const FilterInput& in, std::int32_t i, const double* xi,
                                          double hi, std::int64_t p, std::int64_t stop,
                                          Batch<Dim>& b, CandidateBits* bits = nullptr) {
  __m256d vxi[Dim];
  for (int d = 0; d < Dim; ++d) vxi[d] = _mm256_set1_pd(xi[d]);
  const __m256d threshold = _mm256_set1_pd(in.threshold);
  const __m256d vhi = _mm256_set1_pd(hi), half = _mm256_set1_pd(0.5);
  const __m256d scale = _mm256_set1_pd(in.scale);
  const __m128i vi = _mm_set1_epi32(i + 1), one = _mm_set1_epi32(1);
  int m = b.m;
  // Full vectors, then one masked vector for the last 1..3 candidates. The lanes that are off
  // take x_i itself, so that they compute dx = 0: x_i - 0 could overflow when squared (under
  // -ffpe-trap every lane's exceptions count). The full vectors skip the masks altogether.
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  const auto step = [&](auto full, std::int64_t left) BGRID_TARGET_AVX2 {
    constexpr bool kFull = decltype(full)::value;
    __m128i live32 = _mm_set1_epi32(-1);
    __m128i j;
    if constexpr (kFull) {
      (void)left;
      j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in.outer + p));
    } else {
      live32 = _mm_cmpgt_epi32(_mm_set1_epi32(static_cast<int>(left)), lane);
      j = _mm_maskload_epi32(in.outer + p, live32);
    }
    const __m256d live = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(live32));
    const __m256d zero = _mm256_setzero_pd();
    alignas(16) std::int32_t js[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(js), j);
    __m256d xj[Dim];
    load_coordinates_avx2<Dim>(in.x, js, xj);
    __m256d d[Dim];
    for (int a = 0; a < Dim; ++a)
      d[a] = _mm256_sub_pd(vxi[a], kFull ? xj[a] : _mm256_blendv_pd(vxi[a], xj[a], live));
    __m256d r2 = _mm256_mul_pd(d[0], d[0]);
    for (int a = 1; a < Dim; ++a) r2 = _mm256_add_pd(r2, _mm256_mul_pd(d[a], d[a]));
    __m256d ok, hbar = zero;
    if constexpr (kUniform) {
      ok = _mm256_cmp_pd(r2, threshold, _CMP_LT_OQ);
    } else {
      __m256d hj = _mm256_set_pd(in.h[js[3]], in.h[js[2]], in.h[js[1]], in.h[js[0]]);
      if constexpr (!kFull) hj = _mm256_and_pd(hj, live);
      hbar = _mm256_mul_pd(_mm256_add_pd(vhi, hj), half);
      ok = _mm256_cmp_pd(_mm256_sqrt_pd(r2), _mm256_mul_pd(scale, hbar), _CMP_LT_OQ);
    }
    const int mask = _mm256_movemask_pd(kFull ? ok : _mm256_and_pd(ok, live));
    if constexpr (kStore) {
      const __m128i packed = _mm_shuffle_epi8(
          _mm_add_epi32(j, one), _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress[mask])));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(b.j + m), packed);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(b.i + m), vi);
      store_packed_avx2<Dim, kUniform>(b, m, mask, d, r2, hbar);
    }
    if constexpr (kBits) bits->append(static_cast<unsigned>(mask), static_cast<int>(left));
    m += __builtin_popcount(static_cast<unsigned>(mask));
  };
  for (; p + 4 <= stop; p += 4) step(std::true_type{}, 4);
  if (p < stop) step(std::false_type{}, stop - p);
  b.m = m;
}

#endif  // BGRID_X86_SIMD

/// The filter of instruction set I (kStore false: count only; kBits: the outcomes to `bits`).
template <Isa I, int Dim, bool kUniform, bool kStore = true, bool kBits = false>
inline void filter_candidates(const FilterInput& in, std::int32_t i, const double* xi, double hi,
                              std::int64_t p, std::int64_t stop, Batch<Dim>& b,
                              CandidateBits* bits = nullptr) {
#if BGRID_X86_SIMD
  if constexpr (I == Isa::kAvx512 || I == Isa::kAvx2) {
    // The AVX-512 search tests its candidates four at a time, like the AVX2 one, and evaluates
    // the kernels of the accepted ones eight at a time. An 8-lane filter with gathers, or with
    // eight 16-byte loads split by a permutation, was slower here (the 1000^2 lattice on one
    // thread, CPU time: 4 lanes 61-79 ms, gathers 72-85 ms, loads 121-127 ms).
    filter_avx2<Dim, kUniform, kStore, kBits>(in, i, xi, hi, p, stop, b, bits);
  } else {
    filter_generic<Dim, kUniform, kStore, kBits>(in, i, xi, hi, p, stop, b, bits);
  }
#else
  filter_generic<Dim, kUniform, kStore, kBits>(in, i, xi, hi, p, stop, b, bits);
#endif
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_CANDIDATE_FILTER_HPP
