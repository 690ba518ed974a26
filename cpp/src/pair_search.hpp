// The hot loop: for each particle i, test the candidates after i in the outer list of its inner
// cell, and hand the accepted pairs, in canonical order, to a sink that writes or counts them.
#ifndef BGRID_SRC_PAIR_SEARCH_HPP
#define BGRID_SRC_PAIR_SEARCH_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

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
  // The run search instead (run_grid.hpp): the coordinates in cell order, one array per axis
  // (in.filter.h is then in cell order too), each particle's cell and caller's index, the first
  // particle of each cell, and the strides of the cell rows and planes.
  const double* axis[3] = {nullptr, nullptr, nullptr};
  const std::int32_t* run_cell = nullptr;
  const std::int32_t* run_perm = nullptr;  // per particle: the caller's index
  const std::int64_t* start = nullptr;
  std::int64_t row = 0, plane = 0;
};

/// Where the search writes: the caller's pair list.
struct SearchOutput {
  std::int64_t capacity = 0;
  int* pair_i = nullptr;
  int* pair_j = nullptr;
  double* w = nullptr;
  double* dwdx = nullptr;
};

/// Runs the filter of instruction set I over particles [i0, i1) and calls sink.flush<I>(batch)
/// whenever the batch is full, and once at the end.
template <Isa I, int Dim, bool kUniform, class Sink>
inline void scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
  Batch<Dim> b;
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
        sink.template flush<I>(b);
        b.m = 0;
      }
    }
    sink.row(i, accepted + b.m);
  }
  if (b.m > 0) sink.template flush<I>(b);
}

/// The number of pairs of particles [i0, i1), nothing written.
template <Isa I, int Dim, bool kUniform>
inline std::int64_t count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  Batch<Dim> b;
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

/**
 * A sink takes the batches (flush<I>()) and, after each particle i, the number of its pairs
 * (row()); counting a row at once, rather than once per pair, avoids a chain of increments of
 * one counter.
 *
 * Writes pairs from position k of the output, never past its capacity (the rest is only
 * counted), with kernel values when kKernel, and adds them to countiac when it is not null.
 * With `perm` (a cell-ordered grid) the batches hold new numbers: countiac is counted by new
 * number, and the pair list receives the caller's indices perm[.] + 1.
 *
 * kRuns is the sink of the run search (run_search.hpp), which counts the partners j in countiac
 * itself and hands over its pairs in the caller's indices already.
 */
template <int Dim, KernelType Kind, bool kUniform, bool kKernel, bool kRuns = false>
struct WriteSink {
  using Kernel = LiuKernel<Dim, Kind>;
  static constexpr bool kValues = kKernel;  // whether the batches need dx, r2 and hbar
  const SearchInput& in;
  const SearchOutput& out;
  int* countiac;
  std::int64_t k;
  bool stream;  // streaming stores (large outputs); finish() must be called after the last batch
  const std::int32_t* perm = nullptr;
  std::int32_t* rows = nullptr;  // when set: rows[i] = the number of pairs of particle i
  KernelFactors uniform_factors{};
  bool have_factors = false;

  WriteSink(const SearchInput& input, const SearchOutput& output, int* counts, std::int64_t k0,
            bool streaming, const std::int32_t* renumber = nullptr)
      : in(input), out(output), countiac(counts), k(k0), stream(streaming), perm(renumber) {}

  // The factors of the one h, once there is a pair: the legacy code computes them for each pair,
  // and for no pair at all it raises none of the exceptions that, say, 15/(7 pi h h) with
  // h*h = 0 would.
  inline void need_factors(int pairs) {
    if constexpr (kUniform && kKernel) {
      if (!have_factors && pairs > 0) {
        uniform_factors = Kernel::factors(in.h0);
        have_factors = true;
      }
    }
  }

  // The caller's indices of the first mw pairs of a batch in new numbers.
  inline void renumber(Batch<Dim>& b, int mw) const {
    for (int e = 0; e < mw; ++e) {
      b.i[e] = perm[b.i[e] - 1] + 1;
      b.j[e] = perm[b.j[e] - 1] + 1;
    }
  }

  template <Isa I>
  inline void flush(Batch<Dim>& b) {
    const std::int64_t room = std::max<std::int64_t>(0, out.capacity - k);
    const int mw = static_cast<int>(std::min<std::int64_t>(b.m, room));
    need_factors(mw);
    // Counted before the renumbering: with perm, countiac is by new number.
    if (countiac != nullptr && !kRuns) {
      for (int e = 0; e < b.m; ++e) ++countiac[b.j[e] - 1];
    }
    if (perm != nullptr) renumber(b, mw);
    // Nothing to write (the capacity is used up, or the caller passed no arrays because it only
    // counts): the arrays may be null, and memcpy does not take a null pointer even for 0 bytes.
    if (mw > 0 && stream) {
      if (out.pair_i != nullptr) stream_copy_isa<I>(out.pair_i + k, b.i, mw);
      stream_copy_isa<I>(out.pair_j + k, b.j, mw);
      if constexpr (kKernel) {
        alignas(64) double w[kBatchRoom], dwdx[Dim * kBatchRoom];
        evaluate<I>(b, mw, w, dwdx, true);
        stream_copy_isa<I>(out.w + k, w, mw);
        stream_copy_isa<I>(out.dwdx + k * Dim, dwdx, mw * Dim);
      }
    } else if (mw > 0) {
      if (out.pair_i != nullptr) std::memcpy(out.pair_i + k, b.i, sizeof(int) * mw);
      std::memcpy(out.pair_j + k, b.j, sizeof(int) * mw);
      if constexpr (kKernel) evaluate<I>(b, mw, out.w + k, out.dwdx + k * Dim, false);
    }
    k += b.m;
  }

  inline void row(std::int64_t i, std::int64_t pairs) {
    if (rows != nullptr) rows[i] = static_cast<std::int32_t>(pairs);
    if (countiac != nullptr) countiac[i] += static_cast<int>(pairs);
  }

  void finish() const {
    if (stream) stream_fence();
  }

  // The kernels of the first mw pairs of the batch, in groups of L (see kernel_batch.hpp). Lanes
  // past mw repeat the last pair, so that they perform only operations a real pair performs
  // (made-up values could raise a floating-point exception of their own, e.g. q = 1/h
  // overflowing q*q for a tiny h). With `room`, w and dwdx have space for whole groups;
  // otherwise the last group goes through a local buffer.
  template <Isa I>
  inline void evaluate(Batch<Dim>& b, int mw, double* w, double* dwdx, bool room) const {
#if BGRID_X86_SIMD
    constexpr bool kWide = I == Isa::kAvx512;
    using Factors =
        std::conditional_t<kWide, avx512::VecFactors<Dim, Kind, 8>, VecFactors<Dim, Kind, kLanes>>;
#else
    constexpr bool kWide = false;
    using Factors = VecFactors<Dim, Kind, kLanes>;
#endif
    constexpr int L = kWide ? 8 : kLanes;
    static_assert(kBatchRoom % L == 0);
    if (mw <= 0) return;
    const int groups = (mw + L - 1) / L;
    for (int e = mw; e < groups * L; ++e) {
      for (int d = 0; d < Dim; ++d) b.dx[d][e] = b.dx[d][mw - 1];
      b.r2[e] = b.r2[mw - 1];
      if constexpr (!kUniform) b.hbar[e] = b.hbar[mw - 1];
    }
    const Factors fu(uniform_factors);
    const auto group = [&](int e, double* wg, double* gg) {
      const double* dx[Dim];
      for (int d = 0; d < Dim; ++d) dx[d] = b.dx[d] + e;
#if BGRID_X86_SIMD
      if constexpr (kWide) {
        avx512::kernel_group<Dim, Kind, kUniform, 8>(dx, b.r2 + e, b.hbar + e, fu, wg, gg);
      } else {
        kernel_group<Dim, Kind, kUniform, kLanes>(dx, b.r2 + e, b.hbar + e, fu, wg, gg);
      }
#else
      kernel_group<Dim, Kind, kUniform, kLanes>(dx, b.r2 + e, b.hbar + e, fu, wg, gg);
#endif
    };
    const int full = room ? groups : mw / L;
    int e = 0;
    for (; e < full * L; e += L) group(e, w + e, dwdx + e * Dim);
    if (e < mw) {
      alignas(64) double wl[L], gl[Dim * L];
      group(e, wl, gl);
      std::memcpy(w + e, wl, sizeof(double) * (mw - e));
      std::memcpy(dwdx + e * Dim, gl, sizeof(double) * (mw - e) * Dim);
    }
  }
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_PAIR_SEARCH_HPP
