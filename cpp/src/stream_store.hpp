// Copies into the caller's pair list with non-temporal (streaming) stores.
//
// A large pair list does not fit in cache, and ordinary stores first read every line they write
// (read for ownership), which doubles the memory traffic of the output. Streaming stores write
// whole lines without reading them. They are only used for large outputs: a small pair list is
// better left in cache for the caller.
#ifndef BGRID_SRC_STREAM_STORE_HPP
#define BGRID_SRC_STREAM_STORE_HPP

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "simd_isa.hpp"

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#define BGRID_STREAM_STORES 1
#else
#define BGRID_STREAM_STORES 0
#endif

#if BGRID_X86_SIMD
#include <immintrin.h>
#endif

namespace bgrid::detail {

/// From this many particles on, the pair list is far larger than the caches, and the search and
/// the canonical gather write it with streaming stores.
inline constexpr std::int64_t kStreamingStoresMin = 1 << 17;

/// dst[0, n) = src[0, n), with streaming stores where dst is 16-byte aligned.
inline void stream_copy(double* dst, const double* src, int n) {
#if BGRID_STREAM_STORES
  int e = 0;
  if ((reinterpret_cast<std::uintptr_t>(dst) & 7) == 0) {
    if ((reinterpret_cast<std::uintptr_t>(dst) & 15) != 0 && n > 0) {
      std::int64_t bits;
      std::memcpy(&bits, src, sizeof bits);
      _mm_stream_si64(reinterpret_cast<long long*>(dst), bits);
      e = 1;
    }
    for (; e + 2 <= n; e += 2) _mm_stream_pd(dst + e, _mm_loadu_pd(src + e));
    for (; e < n; ++e) {
      std::int64_t bits;
      std::memcpy(&bits, src + e, sizeof bits);
      _mm_stream_si64(reinterpret_cast<long long*>(dst + e), bits);
    }
    return;
  }
#endif
  std::memcpy(dst, src, sizeof(double) * n);
}

/// dst[0, n) = src[0, n), with streaming stores.
inline void stream_copy(int* dst, const int* src, int n) {
#if BGRID_STREAM_STORES
  if ((reinterpret_cast<std::uintptr_t>(dst) & 3) == 0) {
    int e = 0;
    for (; e < n && (reinterpret_cast<std::uintptr_t>(dst + e) & 15) != 0; ++e)
      _mm_stream_si32(dst + e, src[e]);
    for (; e + 4 <= n; e += 4)
      _mm_stream_si128(reinterpret_cast<__m128i*>(dst + e),
                       _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + e)));
    for (; e < n; ++e) _mm_stream_si32(dst + e, src[e]);
    return;
  }
#endif
  std::memcpy(dst, src, sizeof(int) * n);
}

#if BGRID_X86_SIMD
// The same copies with whole-register streaming stores (32 bytes for AVX2, a whole 64-byte line
// for AVX-512) once dst is aligned to them: fewer instructions per byte than the 16-byte form.
// The unaligned head and the tail go through the 16-byte form.
template <int kBytes, class T>
inline int stream_head(const T* dst, int n) {
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(dst);
  if ((a & (sizeof(T) - 1)) != 0) return n;  // not even element-aligned: all in the plain form
  return std::min<int>(
      n, static_cast<int>(((kBytes - (a & (kBytes - 1))) & (kBytes - 1)) / sizeof(T)));
}

BGRID_TARGET_AVX2 inline void stream_copy_avx2(double* dst, const double* src, int n) {
  int e = stream_head<32>(dst, n);
  stream_copy(dst, src, e);
  for (; e + 4 <= n; e += 4) _mm256_stream_pd(dst + e, _mm256_loadu_pd(src + e));
  stream_copy(dst + e, src + e, n - e);
}

BGRID_TARGET_AVX2 inline void stream_copy_avx2(int* dst, const int* src, int n) {
  int e = stream_head<32>(dst, n);
  stream_copy(dst, src, e);
  for (; e + 8 <= n; e += 8)
    _mm256_stream_si256(reinterpret_cast<__m256i*>(dst + e),
                        _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + e)));
  stream_copy(dst + e, src + e, n - e);
}

BGRID_TARGET_AVX512 inline void stream_copy_avx512(double* dst, const double* src, int n) {
  int e = stream_head<64>(dst, n);
  stream_copy(dst, src, e);
  for (; e + 8 <= n; e += 8) _mm512_stream_pd(dst + e, _mm512_loadu_pd(src + e));
  stream_copy(dst + e, src + e, n - e);
}

BGRID_TARGET_AVX512 inline void stream_copy_avx512(int* dst, const int* src, int n) {
  int e = stream_head<64>(dst, n);
  stream_copy(dst, src, e);
  for (; e + 16 <= n; e += 16)
    _mm512_stream_si512(reinterpret_cast<__m512i*>(dst + e),
                        _mm512_loadu_si512(reinterpret_cast<const void*>(src + e)));
  stream_copy(dst + e, src + e, n - e);
}
#endif

/// stream_copy with the widest streaming stores of instruction set I.
template <Isa I, class T>
inline void stream_copy_isa(T* dst, const T* src, int n) {
#if BGRID_X86_SIMD
  if constexpr (I == Isa::kAvx512) {
    stream_copy_avx512(dst, src, n);
  } else if constexpr (I == Isa::kAvx2) {
    stream_copy_avx2(dst, src, n);
  } else {
    stream_copy(dst, src, n);
  }
#else
  stream_copy(dst, src, n);
#endif
}

/// Orders the streaming stores before whatever the thread does next (and before the data are
/// read by another thread after a barrier).
inline void stream_fence() {
#if BGRID_STREAM_STORES
  _mm_sfence();
#endif
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_STREAM_STORE_HPP
