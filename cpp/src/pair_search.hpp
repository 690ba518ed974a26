// The hot loop: for each particle i, test the candidates after i in the outer list of its inner
// cell, and hand the accepted pairs, in canonical order, to a sink that writes or counts them.
#ifndef BGRID_SRC_PAIR_SEARCH_HPP
#define BGRID_SRC_PAIR_SEARCH_HPP

#include <algorithm>
#include <atomic>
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

/// keep_body publishes its progress every this many particles.
constexpr std::int64_t kKeepPublishEvery = 64;

/**
 * The pairs of particles [i0, i1), as count_body counts them, with the outcome of every
 * candidate kept for replay_body: one bit per candidate (CandidateBits), from words[0] on, for
 * each particle in turn, while they fit `room` words. `progress` receives, every
 * kKeepPublishEvery particles and at the end, the first particle whose bits are not yet all
 * stored (with release order: another thread may replay the particles before it while this one
 * goes on); once a particle does not fit, the rest are only counted.
 */
template <Isa I, int Dim, bool kUniform>
inline std::int64_t keep_body(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                              std::uint64_t* words, std::int64_t room,
                              std::atomic<std::int64_t>& progress) {
  Batch<Dim> b;
  CandidateBits bits;
  bits.words = words;
  std::int64_t total = 0, i = i0, complete = i0;
  const double* x = in.filter.x;
  for (; i < i1; ++i) {
    const std::int64_t first = in.pos[i] + 1, end = in.end[in.inner[i]];
    if (bits.stored + (bits.held + (end - first) + 63) / 64 > room) break;
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x[i * Dim + d];
    const double hi = kUniform ? 0.0 : in.filter.h[i];
    const std::int64_t before = bits.stored;
    b.m = 0;
    filter_candidates<I, Dim, kUniform, false, true>(in.filter, static_cast<std::int32_t>(i), xi,
                                                     hi, first, end, b, &bits);
    total += b.m;
    // A word stored now holds bits of particle i: those of the particles before it are all
    // stored, and i's too when none is held.
    if (bits.stored != before) complete = bits.held == 0 ? i + 1 : i;
    if ((i + 1 - i0) % kKeepPublishEvery == 0) progress.store(complete, std::memory_order_release);
  }
  bits.finish();
  progress.store(i, std::memory_order_release);
  return i < i1 ? total + count_body<I, Dim, kUniform>(in, i, i1) : total;
}

#if BGRID_X86_SIMD
/**
 * Appends to the batch the pairs of particle i among its candidates outer[p, p + take) (take <=
 * 64) whose bits in `accepted` are set: first their j, four candidates at a time through the
 * compress table, then dx, r2 and hbar four pairs at a time, with the filter's operations
 * (filter_avx2). The batch must have room for 64 more pairs and its slack.
 */
template <int Dim, bool kUniform, bool kValues>
BGRID_TARGET_AVX2 inline void replay_run_avx2(const FilterInput& in, std::int32_t i,
                                              const double* xi, double hi, std::int64_t p, int take,
                                              std::uint64_t accepted, Batch<Dim>& b) {
  alignas(16) std::int32_t js[64 + 4];
  int count = 0;
  const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
  for (int g = 0; g < take; g += 4) {
    const auto mask = static_cast<unsigned>((accepted >> g) & 15);
    if (mask == 0) continue;
    const __m128i live = _mm_cmpgt_epi32(_mm_set1_epi32(take - g), lane);
    const __m128i j = _mm_maskload_epi32(in.outer + p + g, live);
    _mm_storeu_si128(
        reinterpret_cast<__m128i*>(js + count),
        _mm_shuffle_epi8(j, _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress[mask]))));
    count += __builtin_popcount(mask);
  }
  const __m128i one = _mm_set1_epi32(1);
  const __m128i vi = _mm_set1_epi32(i + 1);
  __m256d vxi[Dim];
  for (int d = 0; d < Dim; ++d) vxi[d] = _mm256_set1_pd(xi[d]);
  const __m256d vhi = _mm256_set1_pd(hi), half = _mm256_set1_pd(0.5);
  for (int g = 0; g < count; g += 4) {
    const int m = b.m;
    const __m128i jv = _mm_loadu_si128(reinterpret_cast<const __m128i*>(js + g));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(b.j + m), _mm_add_epi32(jv, one));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(b.i + m), vi);
    if constexpr (kValues) {
      // The lanes past the pairs read particle 0 and take x_i, as the filter's do.
      const int left = count - g;
      alignas(16) std::int32_t jl[4];
      for (int e = 0; e < 4; ++e) jl[e] = e < left ? js[g + e] : 0;
      __m256d xj[Dim];
      load_coordinates_avx2<Dim>(in.x, jl, xj);
      const __m256d live =
          _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpgt_epi32(_mm_set1_epi32(left), lane)));
      __m256d dv[Dim];
      for (int a = 0; a < Dim; ++a) {
        dv[a] = _mm256_sub_pd(vxi[a], _mm256_blendv_pd(vxi[a], xj[a], live));
        _mm256_storeu_pd(b.dx[a] + m, dv[a]);
      }
      __m256d r2 = _mm256_mul_pd(dv[0], dv[0]);
      for (int a = 1; a < Dim; ++a) r2 = _mm256_add_pd(r2, _mm256_mul_pd(dv[a], dv[a]));
      _mm256_storeu_pd(b.r2 + m, r2);
      if constexpr (!kUniform) {
        __m256d hj = _mm256_set_pd(in.h[jl[3]], in.h[jl[2]], in.h[jl[1]], in.h[jl[0]]);
        hj = _mm256_and_pd(hj, live);
        _mm256_storeu_pd(b.hbar + m, _mm256_mul_pd(_mm256_add_pd(vhi, hj), half));
      }
    }
    b.m = m + std::min(4, count - g);
  }
}
#endif

/**
 * The pairs of particles [i0, i1) to the sink, as scan_body hands them over, from the bits that
 * keep_body kept (particle i0's first at bit `bit` of `words`): each accepted candidate's dx,
 * r2 and hbar computed as the filter computes them, and no candidate tested again. Returns the
 * bit after particle i1 - 1's last.
 */
template <Isa I, int Dim, bool kUniform, class Sink>
inline std::int64_t replay_body(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                                const std::uint64_t* words, std::int64_t bit, Sink& sink) {
  Batch<Dim> b;
  const double* x = in.filter.x;
  const double* h = in.filter.h;
  const std::int32_t* outer = in.filter.outer;
  for (std::int64_t i = i0; i < i1; ++i) {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x[i * Dim + d];
    const double hi = kUniform ? 0.0 : h[i];
    std::int64_t p = in.pos[i] + 1;
    const std::int64_t end = in.end[in.inner[i]];
    std::int64_t pairs = -b.m;  // the batch growth, across flushes
    while (p < end) {
      const int offset = static_cast<int>(bit & 63);
      const int take = static_cast<int>(std::min<std::int64_t>(end - p, 64 - offset));
      std::uint64_t accepted = words[bit >> 6] >> offset;
      if (take < 64) accepted &= (std::uint64_t{1} << take) - 1;
      if (b.m > kBatch - 64) {
        pairs += b.m;
        sink.template flush<I>(b);
        b.m = 0;
      }
#if BGRID_X86_SIMD
      if constexpr (I == Isa::kAvx512 || I == Isa::kAvx2) {
        replay_run_avx2<Dim, kUniform, Sink::kValues>(in.filter, static_cast<std::int32_t>(i), xi,
                                                      hi, p, take, accepted, b);
      } else
#endif
      {
        for (; accepted != 0; accepted &= accepted - 1) {
          const std::int32_t j = outer[p + __builtin_ctzll(accepted)];
          const int m = b.m;
          if constexpr (Sink::kValues) {
            double dx[Dim];
            b.r2[m] = squared_distance<Dim>(xi, x + static_cast<std::int64_t>(j) * Dim, dx);
            for (int d = 0; d < Dim; ++d) b.dx[d][m] = dx[d];
            if constexpr (!kUniform) b.hbar[m] = (hi + h[j]) * 0.5;
          }
          b.i[m] = static_cast<std::int32_t>(i + 1);
          b.j[m] = j + 1;
          b.m = m + 1;
        }
      }
      p += take;
      bit += take;
    }
    sink.row(i, pairs + b.m);
  }
  if (b.m > 0) sink.template flush<I>(b);
  return bit;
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
