// Thin OpenMP helpers, so that the rest of the code reads the same with OpenMP on or off.
#ifndef BGRID_SRC_PARALLEL_HPP
#define BGRID_SRC_PARALLEL_HPP

#include <atomic>
#include <cstdint>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bgrid::detail {

/// Below this many particles every phase of a find runs on one thread: a parallel region costs
/// more than it saves. One threshold for all phases, because a phase on one thread between
/// parallel ones runs beside the team's idle threads, which spin for a while before they sleep:
/// on this project's 2-vCPU machine the grid of the 200^2 lattice took 0.57 ms alone and
/// 1.18 ms beside a spinning thread. The output does not depend on it.
inline constexpr std::int64_t kParallelMin = 20000;

/// The number of threads a parallel region would get by default.
inline int default_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// The calling thread's number within its team (0 outside a parallel region).
inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// The size of the calling thread's team (1 outside a parallel region).
inline int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

/// Part `part` of `parts` contiguous, nearly equal parts of [0, n).
inline void split_range(std::int64_t n, int parts, int part, std::int64_t& begin,
                        std::int64_t& end) {
  const std::int64_t q = n / parts, r = n % parts;
  begin = part * q + (part < r ? part : r);
  end = begin + q + (part < r ? 1 : 0);
}

/// Calls body(c) for the chunks c = 0, 1, ..., chunks - 1 that the calling thread takes from the
/// shared counter `next` (zero before the first thread takes one): each thread takes the next
/// chunk when it has finished its last, so a thread on a slower or busier core takes fewer. The
/// caller makes what a chunk does independent of who takes it.
template <class Index, class Body>
inline void for_each_chunk(std::atomic<Index>& next, Index chunks, Body&& body) {
  for (Index c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) body(c);
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_PARALLEL_HPP
