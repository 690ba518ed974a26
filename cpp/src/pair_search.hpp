// The hot loop: for each particle i, test the candidates after i in the outer list of its inner
// cell, and hand the accepted pairs, in canonical order, to a sink that writes or counts them.
#ifndef BGRID_SRC_PAIR_SEARCH_HPP
#define BGRID_SRC_PAIR_SEARCH_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "bgrid/kernel.hpp"
#include "candidate_filter.hpp"
#include "kernel_batch.hpp"
#include "simd_isa.hpp"
#include "stream_store.hpp"

namespace bgrid::detail {

/// What the search reads: the particles and the grid.
struct SearchInput {
  FilterInput filter;                   // coordinates, h, the radius test, the outer lists
  double h0 = 0.0;                      // the one h (uniform-h searches only)
  const std::int32_t* inner = nullptr;  // per particle: its inner cell
  const std::int64_t* pos = nullptr;    // per particle: its position in its own outer list
  const std::int64_t* end = nullptr;    // per cell: one past the end of its outer list
};

/// Where the search writes: the caller's pair list.
struct SearchOutput {
  std::int64_t capacity = 0;
  int* pair_i = nullptr;
  int* pair_j = nullptr;
  double* w = nullptr;
  double* dwdx = nullptr;
};

/// Runs the filter of instruction set I over particles [i0, i1) and calls sink(batch) whenever
/// the batch is full, and once at the end.
template <Isa I, int Dim, bool kUniform, class Sink>
inline void scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
  Batch b;
  const double* x = in.filter.x;
  for (std::int64_t i = i0; i < i1; ++i) {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x[i * Dim + d];
    const double hi = kUniform ? 0.0 : in.filter.h[i];
    std::int64_t p = in.pos[i] + 1;
    const std::int64_t end = in.end[in.inner[i]];
    std::int64_t accepted = -b.m;  // pairs of i: the batch growth, across flushes
    while (p < end) {
      const std::int64_t stop = std::min<std::int64_t>(end, p + (kBatch - b.m));
      filter_candidates<I, Dim, kUniform>(in.filter, static_cast<std::int32_t>(i), xi, hi, p, stop,
                                          b);
      p = stop;
      if (b.m == kBatch) {
        accepted += b.m;
        sink(b);
        b.m = 0;
      }
    }
    sink.row(i, accepted + b.m);
  }
  if (b.m > 0) sink(b);
}

/// The number of pairs of particles [i0, i1), nothing written.
template <Isa I, int Dim, bool kUniform>
inline std::int64_t count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  Batch b;
  std::int64_t total = 0;
  const double* x = in.filter.x;
  for (std::int64_t i = i0; i < i1; ++i) {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x[i * Dim + d];
    const double hi = kUniform ? 0.0 : in.filter.h[i];
    b.m = 0;
    filter_candidates<I, Dim, kUniform, false>(in.filter, static_cast<std::int32_t>(i), xi, hi,
                                               in.pos[i] + 1, in.end[in.inner[i]], b);
    total += b.m;
  }
  return total;
}

// One entry point per instruction set; `flatten` inlines the filter, the sink and the kernel
// batch into it, so that all of them are compiled for that instruction set.
template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN void scan_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                                Sink& sink) {
  scan_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1, sink);
}
template <int Dim, bool kUniform>
BGRID_FLATTEN std::int64_t count_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  return count_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1);
}

#if BGRID_X86_SIMD
template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX2 void scan_avx2(const SearchInput& in, std::int64_t i0,
                                               std::int64_t i1, Sink& sink) {
  scan_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1, sink);
}

template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX512 void scan_avx512(const SearchInput& in, std::int64_t i0,
                                                   std::int64_t i1, Sink& sink) {
  scan_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1, sink);
}
template <int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX2 std::int64_t count_avx2(const SearchInput& in, std::int64_t i0,
                                                        std::int64_t i1) {
  return count_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1);
}
template <int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX512 std::int64_t count_avx512(const SearchInput& in, std::int64_t i0,
                                                            std::int64_t i1) {
  return count_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1);
}
#endif

/// The search of particles [i0, i1) with the instruction set `isa`.
template <int Dim, bool kUniform, class Sink>
void scan_particles(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return scan_avx512<Dim, kUniform>(in, i0, i1, sink);
  if (isa == Isa::kAvx2) return scan_avx2<Dim, kUniform>(in, i0, i1, sink);
#endif
  (void)isa;
  scan_generic<Dim, kUniform>(in, i0, i1, sink);
}

/// The number of pairs of particles [i0, i1), with the instruction set `isa`.
template <int Dim, bool kUniform>
std::int64_t count_pairs(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return count_avx512<Dim, kUniform>(in, i0, i1);
  if (isa == Isa::kAvx2) return count_avx2<Dim, kUniform>(in, i0, i1);
#endif
  (void)isa;
  return count_generic<Dim, kUniform>(in, i0, i1);
}

/**
 * A sink takes the batches (operator()) and, after each particle i, the number of its pairs
 * (row()); counting a row at once, rather than once per pair, avoids a chain of increments of
 * one counter.
 *
 * Writes pairs from position k of the output, never past its capacity (the rest is only
 * counted), with kernel values when kKernel, and adds them to countiac when it is not null.
 */
template <int Dim, KernelType Kind, bool kUniform, bool kKernel>
struct WriteSink {
  using Kernel = LiuKernel<Dim, Kind>;
  const SearchInput& in;
  const SearchOutput& out;
  int* countiac;
  std::int64_t k;
  bool stream;  // streaming stores (large outputs); finish() must be called after the last batch
  KernelFactors uniform_factors{};
  bool have_factors = false;

  WriteSink(const SearchInput& input, const SearchOutput& output, int* counts, std::int64_t k0,
            bool streaming)
      : in(input), out(output), countiac(counts), k(k0), stream(streaming) {}

  inline void operator()(const Batch& b) {
    const std::int64_t room = std::max<std::int64_t>(0, out.capacity - k);
    const int mw = static_cast<int>(std::min<std::int64_t>(b.m, room));
    if constexpr (kUniform && kKernel) {
      // Only once there is a pair: the legacy code computes the factors for each pair, and for
      // no pair at all it raises none of the exceptions that, say, 15/(7 pi h h) with h*h = 0
      // would.
      if (!have_factors && mw > 0) {
        uniform_factors = Kernel::factors(in.h0);
        have_factors = true;
      }
    }
    if (stream) {
      alignas(64) int pi[kBatch], pj[kBatch];
      for (int e = 0; e < mw; ++e) {
        pi[e] = b.i[e] + 1;
        pj[e] = b.j[e] + 1;
      }
      stream_copy(out.pair_i + k, pi, mw);
      stream_copy(out.pair_j + k, pj, mw);
      if constexpr (kKernel) {
        alignas(64) double w[kBatch], dwdx[Dim * kBatch];
        evaluate(b, mw, w, dwdx);
        stream_copy(out.w + k, w, mw);
        stream_copy(out.dwdx + k * Dim, dwdx, mw * Dim);
      }
    } else {
      int* pi = out.pair_i + k;
      int* pj = out.pair_j + k;
      for (int e = 0; e < mw; ++e) {
        pi[e] = b.i[e] + 1;
        pj[e] = b.j[e] + 1;
      }
      if constexpr (kKernel) evaluate(b, mw, out.w + k, out.dwdx + k * Dim);
    }
    if (countiac != nullptr) {
      for (int e = 0; e < b.m; ++e) ++countiac[b.j[e]];
    }
    k += b.m;
  }

  inline void row(std::int64_t i, std::int64_t pairs) {
    if (countiac != nullptr) countiac[i] += static_cast<int>(pairs);
  }

  void finish() const {
    if (stream) stream_fence();
  }

  // The kernels of the first mw pairs of the batch. dx and r2 are recomputed with the same
  // operations as in the filter, which is cheaper than storing them for every candidate; the
  // gather comes first, so that the arithmetic runs on plain arrays.
  inline void evaluate(const Batch& b, int mw, double* w, double* dwdx) const {
    alignas(64) double dx[Dim][kBatch];
    alignas(64) double r2[kBatch];
    alignas(64) double hbar[kBatch];
    const double* x = in.filter.x;
    for (int e = 0; e < mw; ++e) {
      const std::int64_t i = b.i[e], j = b.j[e];
      double d[Dim];
      r2[e] = squared_distance<Dim>(x + i * Dim, x + j * Dim, d);
      for (int a = 0; a < Dim; ++a) dx[a][e] = d[a];
      if constexpr (!kUniform) hbar[e] = (in.filter.h[i] + in.filter.h[j]) * 0.5;
    }
    kernel_batch<Dim, Kind, kUniform, kBatch>(mw, dx, r2, hbar, uniform_factors, w, dwdx);
  }
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_PAIR_SEARCH_HPP
