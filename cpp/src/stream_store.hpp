// Copies into the caller's pair list with non-temporal (streaming) stores.
//
// A large pair list does not fit in cache, and ordinary stores first read every line they write
// (read for ownership), which doubles the memory traffic of the output. Streaming stores write
// whole lines without reading them. They are only used for large outputs: a small pair list is
// better left in cache for the caller.
#ifndef BGRID_SRC_STREAM_STORE_HPP
#define BGRID_SRC_STREAM_STORE_HPP

#include <cstdint>
#include <cstring>

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#define BGRID_STREAM_STORES 1
#else
#define BGRID_STREAM_STORES 0
#endif

namespace bgrid::detail {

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

/// Orders the streaming stores before whatever the thread does next (and before the data are
/// read by another thread after a barrier).
inline void stream_fence() {
#if BGRID_STREAM_STORES
  _mm_sfence();
#endif
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_STREAM_STORE_HPP
