// The driver of a search over all particles, whatever walks the candidates (a Walk: the outer
// lists of the bounding grid, pipelined_search.cpp, or the runs of the run grid,
// run_search.cpp): on one thread for small inputs; otherwise, in canonical order, pipelined
// over contiguous ranges of particles, one per thread (the split is in work_split.hpp), and in
// any order (the run grid's) in chunks with estimated slots of the output (output_slots.hpp);
// and the dispatch to the (dimension, kernel, h form, output) instantiation of the hot loop.
//
// A Walk provides weight<Dim>(in, i) (the candidates of particle i, for the split),
// count_body<I, Dim, kUniform>(in, i0, i1) (the pairs of a range, nothing written),
// scan_body<I, Dim, kUniform>(in, i0, i1, sink) (the pairs of a range, to a WriteSink), both for
// the instruction set I, count_in_order<Dim, kUniform>(isa, in, i0, i1) (the pipeline's count:
// count_body's, through count_pairs, or one that the canonical order's input allows), kRuns
// (the WriteSink's; a Walk with kRuns searches in any order, unless options.caller_order says
// its cell order is the caller's) and kKeeps (the pipeline's count keeps the outcome of every
// candidate, for the fill to replay: keep_body and replay_body of pair_search.hpp, which walk
// the outer lists).
#ifndef BGRID_SRC_SEARCH_DRIVER_HPP
#define BGRID_SRC_SEARCH_DRIVER_HPP

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>

#include "output_slots.hpp"
#include "parallel.hpp"
#include "pipelined_search.hpp"
#include "simd_isa.hpp"
#include "work_split.hpp"

namespace bgrid::detail::driver {

// One entry point per instruction set; `flatten` inlines the walk's loop, the sink and the
// kernel batch into it, so that all of them are compiled for that instruction set.
template <class Walk, int Dim, bool kUniform, class Sink>
BGRID_FLATTEN void scan_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                                Sink& sink) {
  Walk::template scan_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1, sink);
}
template <class Walk, int Dim, bool kUniform>
BGRID_FLATTEN std::int64_t count_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  return Walk::template count_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1);
}
#if BGRID_X86_SIMD
template <class Walk, int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX2 void scan_avx2(const SearchInput& in, std::int64_t i0,
                                               std::int64_t i1, Sink& sink) {
  Walk::template scan_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1, sink);
}
template <class Walk, int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX512 void scan_avx512(const SearchInput& in, std::int64_t i0,
                                                   std::int64_t i1, Sink& sink) {
  Walk::template scan_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1, sink);
}
template <class Walk, int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX2 std::int64_t count_avx2(const SearchInput& in, std::int64_t i0,
                                                        std::int64_t i1) {
  return Walk::template count_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1);
}
template <class Walk, int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX512 std::int64_t count_avx512(const SearchInput& in, std::int64_t i0,
                                                            std::int64_t i1) {
  return Walk::template count_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1);
}
#endif

// The same for keeping the candidates' outcomes and replaying them (pair_search.hpp:
// keep_body, replay_body).
template <int Dim, bool kUniform>
BGRID_FLATTEN std::int64_t keep_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                                        std::uint64_t* words, std::int64_t room,
                                        std::atomic<std::int64_t>& progress) {
  return keep_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1, words, room, progress);
}
template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN std::int64_t replay_generic(const SearchInput& in, std::int64_t i0, std::int64_t i1,
                                          const std::uint64_t* words, std::int64_t bit,
                                          Sink& sink) {
  return replay_body<Isa::kGeneric, Dim, kUniform>(in, i0, i1, words, bit, sink);
}
#if BGRID_X86_SIMD
template <int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX2 std::int64_t keep_avx2(const SearchInput& in, std::int64_t i0,
                                                       std::int64_t i1, std::uint64_t* words,
                                                       std::int64_t room,
                                                       std::atomic<std::int64_t>& progress) {
  return keep_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1, words, room, progress);
}
template <int Dim, bool kUniform>
BGRID_FLATTEN BGRID_TARGET_AVX512 std::int64_t keep_avx512(const SearchInput& in, std::int64_t i0,
                                                           std::int64_t i1, std::uint64_t* words,
                                                           std::int64_t room,
                                                           std::atomic<std::int64_t>& progress) {
  return keep_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1, words, room, progress);
}
template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX2 std::int64_t replay_avx2(const SearchInput& in, std::int64_t i0,
                                                         std::int64_t i1,
                                                         const std::uint64_t* words,
                                                         std::int64_t bit, Sink& sink) {
  return replay_body<Isa::kAvx2, Dim, kUniform>(in, i0, i1, words, bit, sink);
}
template <int Dim, bool kUniform, class Sink>
BGRID_FLATTEN BGRID_TARGET_AVX512 std::int64_t replay_avx512(const SearchInput& in, std::int64_t i0,
                                                             std::int64_t i1,
                                                             const std::uint64_t* words,
                                                             std::int64_t bit, Sink& sink) {
  return replay_body<Isa::kAvx512, Dim, kUniform>(in, i0, i1, words, bit, sink);
}
#endif

/// keep_body with the instruction set `isa`.
template <int Dim, bool kUniform>
std::int64_t keep_pairs(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1,
                        std::uint64_t* words, std::int64_t room,
                        std::atomic<std::int64_t>& progress) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return keep_avx512<Dim, kUniform>(in, i0, i1, words, room, progress);
  if (isa == Isa::kAvx2) return keep_avx2<Dim, kUniform>(in, i0, i1, words, room, progress);
#endif
  (void)isa;
  return keep_generic<Dim, kUniform>(in, i0, i1, words, room, progress);
}

/// replay_body with the instruction set `isa`.
template <int Dim, bool kUniform, class Sink>
std::int64_t replay_pairs(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1,
                          const std::uint64_t* words, std::int64_t bit, Sink& sink) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return replay_avx512<Dim, kUniform>(in, i0, i1, words, bit, sink);
  if (isa == Isa::kAvx2) return replay_avx2<Dim, kUniform>(in, i0, i1, words, bit, sink);
#endif
  (void)isa;
  return replay_generic<Dim, kUniform>(in, i0, i1, words, bit, sink);
}

/// The search of particles [i0, i1) with the instruction set `isa`.
template <class Walk, int Dim, bool kUniform, class Sink>
void scan_particles(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return scan_avx512<Walk, Dim, kUniform>(in, i0, i1, sink);
  if (isa == Isa::kAvx2) return scan_avx2<Walk, Dim, kUniform>(in, i0, i1, sink);
#endif
  (void)isa;
  scan_generic<Walk, Dim, kUniform>(in, i0, i1, sink);
}

/// The number of pairs of particles [i0, i1), with the instruction set `isa`.
template <class Walk, int Dim, bool kUniform>
std::int64_t count_pairs(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1) {
#if BGRID_X86_SIMD
  if (isa == Isa::kAvx512) return count_avx512<Walk, Dim, kUniform>(in, i0, i1);
  if (isa == Isa::kAvx2) return count_avx2<Walk, Dim, kUniform>(in, i0, i1);
#endif
  (void)isa;
  return count_generic<Walk, Dim, kUniform>(in, i0, i1);
}

// Below this many particles the search runs on one thread (parallel.hpp).
constexpr std::int64_t kParallelSearchMin = kParallelMin;

// The parallel search splits the particles into blocks, weighs them by their candidates (from
// every kWeightSample-th particle, plus kParticleWork per particle) and gives each thread a
// contiguous range of blocks (work_split.hpp). kCountCost[walk][dim-1] is the time of counting a
// range relative to filling it, as the pipelined search measured it on the benchmark's
// 10^6-particle lattices, for the outer lists (walk 0: the counting filter stores nothing and
// evaluates no kernel) and the run grid (walk 1: pipelined only in 1-D, where the count is the
// sweep of count_sorted_1d, 0.047 to 0.050 of the fill); it serves the first call, after which
// each call's own measurement refines it (learn_pace).
constexpr std::int64_t kMinBlock = 1024;
constexpr int kBlocksPerThread = 64;
constexpr std::int64_t kWeightSample = 8;
constexpr std::int64_t kParticleWork = 8;
constexpr double kCountCost[2][3] = {{0.22, 0.3, 0.3}, {0.05, 0.3, 0.3}};
// The replay cost (work_split.hpp) of the outer lists before a call has measured it, and the
// least that learn_pace accepts.
constexpr double kReplayCost = 0.6;
constexpr double kMinReplayCost = 0.2;

// The state a pipelined search shares among its threads.
struct Pipeline {
  std::int64_t n = 0;
  std::int64_t blocks = 0;
  std::int64_t* prefix = nullptr;      // blocks + 1: the block weights, then their prefix sums
  std::int64_t* bounds = nullptr;      // per thread: its first block (team + 1 values)
  std::int64_t* begins = nullptr;      // per thread: its first particle (team + 1 values)
  std::int64_t* mid_blocks = nullptr;  // per thread: where it publishes its output position
  std::int64_t* mids = nullptr;        // the same as particles (team values)
  std::int64_t* filled = nullptr;      // per thread: the end of its pairs in the output
  int* priv = nullptr;                 // (threads - 1) * n: the counts of threads 1, 2, ...
  std::atomic<std::int64_t>* at_mid = nullptr;     // per thread: its output position at its mid,
                                                   // -1 until it gets there
  std::atomic<std::int64_t>* kept_upto = nullptr;  // per thread t >= 1: the first particle of
                                                   // range t-1's tail not yet kept
  std::uint64_t* kept = nullptr;  // thread t's kept bits at kept + (t - 1) * kept_room
  std::int64_t kept_room = 0;     // words per thread (0: nothing kept)
  int team = 1;                   // the threads the region got
  SearchPace* pace = nullptr;     // the speeds learnt from the last calls
};

// The blocks and the scratch space for a search of n particles on up to `threads` threads.
inline Pipeline prepare(std::int64_t n, int threads, SearchScratch& scratch) {
  Pipeline p;
  p.n = n;
  p.blocks = std::max<std::int64_t>(
      threads, std::min<std::int64_t>(n / kMinBlock, threads * kBlocksPerThread));
  p.prefix = scratch.block_pairs.ensure(static_cast<std::size_t>(p.blocks) + 1 + 5 * (threads + 1));
  p.bounds = p.prefix + p.blocks + 1;
  p.begins = p.bounds + threads + 1;
  p.filled = p.begins + threads + 1;
  p.mid_blocks = p.filled + threads + 1;
  p.mids = p.mid_blocks + threads + 1;
  p.priv = scratch.private_counts.ensure(static_cast<std::size_t>(threads - 1) * n);
  if (scratch.published_size < 2 * threads) {
    scratch.published.reset(new std::atomic<std::int64_t>[2 * threads]);
    scratch.published_size = 2 * threads;
  }
  p.at_mid = scratch.published.get();
  p.kept_upto = p.at_mid + threads;
  SearchPace& pace = scratch.pace;
  if (pace.pace.size() < static_cast<std::size_t>(threads)) {
    pace.pace.assign(static_cast<std::size_t>(threads), 1.0);
    pace.count_time.assign(static_cast<std::size_t>(threads), 0.0);
    pace.fill_time.assign(static_cast<std::size_t>(threads), 0.0);
    pace.head_time.assign(static_cast<std::size_t>(threads), 0.0);
    pace.team = 0;
  }
  p.pace = &pace;
  return p;
}

// The work of each block, from a sample of its particles: candidates plus a per-particle cost.
// A worksharing loop of the calling team.
template <class Walk, int Dim>
void weigh_blocks(const SearchInput& in, const Pipeline& p) {
#pragma omp for schedule(static)
  for (std::int64_t b = 0; b < p.blocks; ++b) {
    std::int64_t i0, i1, work = 0;
    split_range(p.n, static_cast<int>(p.blocks), static_cast<int>(b), i0, i1);
    for (std::int64_t i = i0; i < i1; i += kWeightSample)
      work += Walk::template weight<Dim>(in, i) + kParticleWork;
    p.prefix[b + 1] = work;
  }
}

// The block weights become their prefix sums (one thread runs this).
inline void sum_weights(Pipeline& p, int team) {
  p.team = team;
  p.prefix[0] = 0;
  for (std::int64_t b = 0; b < p.blocks; ++b) p.prefix[b + 1] += p.prefix[b];
}

// The ranges of the team's threads (p.team, set by sum_weights), from the summed block weights
// and, with `paced`, the paces learnt for this team (one thread runs this).
inline void split_ranges(Pipeline& p, double count_cost, bool paced, double replay_cost = 1.0) {
  const int team = p.team;
  const double* pace = paced && p.pace->team == team ? p.pace->pace.data() : nullptr;
  split_pipelined(p.prefix, p.blocks, team, count_cost, pace, p.bounds, p.mid_blocks, replay_cost);
  // The first particle of a block; block `blocks` starts at n.
  const auto first = [&p](std::int64_t b) {
    std::int64_t i0, i1;
    split_range(p.n, static_cast<int>(p.blocks), static_cast<int>(b), i0, i1);
    return i0;
  };
  for (int u = 0; u <= team; ++u) p.begins[u] = first(p.bounds[u]);
  for (int u = 0; u < team; ++u) p.mids[u] = first(p.mid_blocks[u]);
  for (int u = 0; u < team; ++u) p.at_mid[u].store(-1, std::memory_order_relaxed);
  for (int u = 1; u < team; ++u) p.kept_upto[u].store(p.mids[u - 1], std::memory_order_relaxed);
}

// Room for the bits that the threads after the first keep (keep_body), thread t's for the tail
// of range t-1: as many as the candidates of 3/(2 team) of the work, from the block weights
// (each sampled particle's candidates plus kParticleWork, every kWeightSample-th), so that a
// split by uneven paces still fits most of its tail. An input's weights change little from call
// to call, so the room rarely grows; where a tail does not fit, its rest is counted and
// searched as without keeping. One thread runs this, after the weights are summed; a failed
// allocation keeps nothing rather than fail the call.
inline void plan_kept(Pipeline& p, SearchScratch& scratch) {
  p.kept = nullptr;
  p.kept_room = 0;
  const int team = p.team;
  if (team < 2) return;
  const double candidates = static_cast<double>(kWeightSample * p.prefix[p.blocks]);
  const auto room = static_cast<std::int64_t>(1.5 * candidates / team / 64.0) + 1;
  try {
    p.kept =
        scratch.kept.ensure(static_cast<std::size_t>(room) * static_cast<std::size_t>(team - 1));
    p.kept_room = room;
  } catch (const std::bad_alloc&) {
    p.kept = nullptr;
  }
}

// Where thread t's pairs start in the output, once the tail of range t-1 has been counted:
// thread t-1 publishes its output position at the mid. Thread t spins rather than blocks: the
// split sized the tail so that the position arrives about when the count ends, so the waits are
// short (with more threads than free cores a descheduled thread makes the later ones spin until
// it runs again; the result is the same).
inline std::int64_t wait_for_offset(const Pipeline& p, int t, std::int64_t tail) {
  std::int64_t at;
  while ((at = p.at_mid[t - 1].load(std::memory_order_acquire)) < 0) {
  }
  return at + tail;
}

// Seconds between two instants.
inline double seconds_between(std::chrono::steady_clock::time_point a,
                              std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Learns from the last call's times (pace.count_time, pace.fill_time): each thread's time per
// unit of work filling, relative to the team's mean, becomes its pace; the time per unit of work
// counting, relative to filling on the same thread, the counting cost of `walk` (0: the outer
// lists, 1: the run grid) in dimension `dim`. Half of the old values stays, so that one
// disturbed call moves the next split half way; the cost stays within a factor 2 of
// `default_cost` (measured on lattices) and the paces within 4 of each other's mean. A thread
// that had no work, or no measurable time, leaves all as it was. With the tails kept at
// `replay_cost` (the split's), each tail's time per unit of work relative to its head's
// (pace.head_time) refines the replay cost of dimension `dim`, kept within [kMinReplayCost, 1].
inline void learn_pace(const Pipeline& p, int walk, int dim, double default_cost,
                       double replay_cost) {
  SearchPace& s = *p.pace;
  const int team = p.team;
  if (team < 2) return;
  const auto work = [&p](std::int64_t a, std::int64_t b) {
    return static_cast<double>(p.prefix[b] - p.prefix[a]);
  };
  // With kept tails (replay_cost < 1), a tail's filling time against its head's teaches the
  // replay cost; a range's work counts its tail at the replay cost the split assumed.
  if (replay_cost < 1.0) {
    double sum = 0.0;
    int measured = 0;
    for (int t = 0; t + 1 < team; ++t) {
      const double head = work(p.bounds[t], p.mid_blocks[t]);
      const double tail = work(p.mid_blocks[t], p.bounds[t + 1]);
      const double head_time = s.head_time[t], tail_time = s.fill_time[t] - s.head_time[t];
      if (head <= 0.0 || tail <= 0.0 || head_time <= 0.0 || tail_time <= 0.0) continue;
      sum += (tail_time / tail) / (head_time / head);
      ++measured;
    }
    if (measured > 0) {
      double& learnt = s.replay_cost[dim - 1];
      const double cost = sum / measured;
      learnt = std::clamp(learnt > 0.0 ? 0.5 * (learnt + cost) : cost, kMinReplayCost, 1.0);
    }
  }
  double mean = 0.0;
  for (int t = 0; t < team; ++t) {
    double w = work(p.bounds[t], p.bounds[t + 1]);
    if (t + 1 < team) w -= (1.0 - replay_cost) * work(p.mid_blocks[t], p.bounds[t + 1]);
    if (w <= 0.0 || s.fill_time[t] <= 0.0) return;
    s.fill_time[t] /= w;  // now per unit of work
    mean += s.fill_time[t] / team;
  }
  if (s.team != team) {
    std::fill(s.pace.begin(), s.pace.begin() + team, 1.0);
    s.team = team;
  }
  double sum = 0.0;
  for (int t = 0; t < team; ++t) {
    s.pace[t] = std::clamp(0.5 * s.pace[t] + 0.5 * s.fill_time[t] / mean, 0.25, 4.0);
    sum += s.pace[t];
  }
  for (int t = 0; t < team; ++t) s.pace[t] *= team / sum;
  double cost = 0.0;
  int measured = 0;
  for (int t = 1; t < team; ++t) {
    const double w = work(p.mid_blocks[t - 1], p.bounds[t]);
    if (w <= 0.0 || s.count_time[t] <= 0.0) continue;
    cost += s.count_time[t] / w / s.fill_time[t];
    ++measured;
  }
  if (measured == 0) return;
  cost /= measured;
  double& learnt = s.count_cost[walk][dim - 1];
  learnt = std::clamp(learnt > 0.0 ? 0.5 * (learnt + cost) : cost, 0.5 * default_cost,
                      2.0 * default_cost);
}

// countiac += the counts of threads 1, 2, ... In index order thread u counted only from its
// first particle on (every partner comes after the particle); in cell order (`everywhere`) it
// may have counted any particle. The entries that some thread u >= 1 counted are split evenly
// among the team, and each thread adds the private counts to its share one thread at a time
// (a loop that vectorises). A worksharing loop of the calling team.
inline void sum_counts(int* countiac, const Pipeline& p, bool everywhere) {
  std::int64_t low = p.n;
  for (int u = 1; u < p.team; ++u) low = std::min(low, everywhere ? 0 : p.begins[u]);
#pragma omp for schedule(static)
  for (int part = 0; part < p.team; ++part) {
    std::int64_t i0, i1;
    split_range(p.n - low, p.team, part, i0, i1);
    i0 += low;
    i1 += low;
    for (int u = 1; u < p.team; ++u) {
      const int* mine = p.priv + static_cast<std::size_t>(u - 1) * p.n;
      for (std::int64_t i = std::max(i0, everywhere ? 0 : p.begins[u]); i < i1; ++i)
        countiac[i] += mine[i];
    }
  }
}

// Pipelined over contiguous ranges of particles (see work_split.hpp): thread 0 fills the first
// range right away; thread t counts the tail of range t-1, adds it to the output position that
// thread t-1 publishes when it reaches that tail, and fills range t from there. The ranges come
// from the block weights and the paces learnt in the last calls (learn_pace); the output does
// not depend on them, since each range's pairs follow the previous range's. Each thread adds its
// pairs to its own part of countiac (thread 0 to countiac itself), summed at the end.
//
// With a Walk that keeps (kKeeps), the count is not work thrown away: thread t keeps one bit per
// candidate it tests (keep_body), and thread t-1, on reaching the tail, fills it from those bits
// (replay_body) without testing a candidate again, as far as they reach when it gets there. The
// split then gives range t-1 the more work that its cheaper tail allows (the replay cost, learnt
// as the counting cost is). It is used in 3-D only (see kKeeps below).
template <class Walk, int Dim, KernelType Kind, bool kUniform, bool kKernel>
std::int64_t pipelined_search(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                              int* countiac, int threads, const std::int32_t* perm,
                              std::int32_t* rows, bool zero_counts, SearchScratch& scratch) {
  using Writer = WriteSink<Dim, Kind, kUniform, kKernel, Walk::kRuns>;
  using Clock = std::chrono::steady_clock;
  const Isa isa = active_isa();
  const bool stream = n >= kStreamingStoresMin;
  Pipeline p = prepare(n, threads, scratch);
  constexpr int kWalk = Walk::kRuns ? 1 : 0;
  const double learnt_cost = p.pace->count_cost[kWalk][Dim - 1];
  const double count_cost = learnt_cost > 0.0 ? learnt_cost : kCountCost[kWalk][Dim - 1];
  // Keeping pays where the candidate test is a large part of filling a pair: in 3-D (7
  // candidates a pair on the lattice) the two threads' time fell by 8 to 12 %; in 2-D (3.4) it
  // ranged from 9 % slower to 7 % faster between runs, no gain; 1-D has fewer still.
  constexpr bool kKeeps = Walk::kKeeps && Dim == 3;
  const double learnt_replay = p.pace->replay_cost[Dim - 1];
  bool keeps = false;  // whether thread t keeps the bits of the tail it counts
  double replay_cost = 1.0;
#pragma omp parallel num_threads(threads)
  {
    const int t = thread_index();
    if (zero_counts) {
      // Each thread clears a part; weigh_blocks ends with a barrier.
#pragma omp for schedule(static) nowait
      for (int part = 0; part < team_size(); ++part) {
        std::int64_t i0, i1;
        split_range(n, team_size(), part, i0, i1);
        std::fill(countiac + i0, countiac + i1, 0);
      }
    }
    weigh_blocks<Walk, Dim>(in, p);
#pragma omp single
    {
      sum_weights(p, team_size());
      if constexpr (kKeeps) {
        plan_kept(p, scratch);
        keeps = p.kept_room > 0;
        if (keeps) replay_cost = learnt_replay > 0.0 ? learnt_replay : kReplayCost;
      }
      split_ranges(p, count_cost, true, replay_cost);
    }
    const std::int64_t begin = p.begins[t], mid = p.mids[t], stop = p.begins[t + 1];
    // Thread t >= 1 counts the tail of range t-1 (from that thread's mid on) to learn where its
    // own pairs start.
    const Clock::time_point counting = Clock::now();
    std::int64_t offset = 0;
    if (t > 0) {
      std::int64_t tail;
      if constexpr (kKeeps) {
        tail = keeps ? keep_pairs<Dim, kUniform>(isa, in, p.mids[t - 1], begin,
                                                 p.kept + (t - 1) * p.kept_room, p.kept_room,
                                                 p.kept_upto[t])
                     : Walk::template count_in_order<Dim, kUniform>(isa, in, p.mids[t - 1], begin);
      } else {
        tail = Walk::template count_in_order<Dim, kUniform>(isa, in, p.mids[t - 1], begin);
      }
      p.pace->count_time[t] = seconds_between(counting, Clock::now());
      offset = wait_for_offset(p, t, tail);
    }
    int* counts = t == 0 ? countiac : p.priv + static_cast<std::size_t>(t - 1) * n;
    if (t > 0) std::fill(counts + (perm != nullptr ? 0 : begin), counts + n, 0);
    const Clock::time_point filling = Clock::now();
    Writer sink(in, out, counts, offset, stream, perm);
    sink.rows = rows;
    // Up to the mid, where sink.k is the output position of the tail that thread t + 1 counted.
    scan_particles<Walk, Dim, kUniform>(isa, in, begin, mid, sink);
    p.at_mid[t].store(sink.k, std::memory_order_release);
    p.pace->head_time[t] = seconds_between(filling, Clock::now());
    // The tail: what thread t + 1 kept of it is replayed (it is ahead: counting is faster than
    // filling), and once this thread catches up with it, the rest is searched.
    std::int64_t from = mid;
    if constexpr (kKeeps) {
      if (keeps && t + 1 < team_size()) {
        const std::uint64_t* words = p.kept + t * p.kept_room;
        std::int64_t bit = 0;
        for (;;) {
          const std::int64_t upto =
              std::min(stop, p.kept_upto[t + 1].load(std::memory_order_acquire));
          if (upto <= from) break;
          bit = replay_pairs<Dim, kUniform>(isa, in, from, upto, words, bit, sink);
          from = upto;
        }
      }
    }
    scan_particles<Walk, Dim, kUniform>(isa, in, from, stop, sink);
    sink.finish();
    p.pace->fill_time[t] = seconds_between(filling, Clock::now());
    p.filled[t] = sink.k;
#pragma omp barrier
    sum_counts(countiac, p, perm != nullptr);
  }
  learn_pace(p, kWalk, Dim, kCountCost[kWalk][Dim - 1], replay_cost);
  return p.filled[p.team - 1];
}

// Each thread fills its own range into its own output (outs[t], from its start): there is no
// offset to count and nothing to wait for, for outputs that are put in order afterwards
// (canonical_rows.hpp). The ranges split the work evenly, without the learnt paces; they, and
// so the part each output receives, depend only on the thread count (so that lists grown for
// one call fit the next). totals[t] = the pairs of range t (written up to
// outs[t].capacity). Returns the number of parts.
template <class Walk, int Dim, KernelType Kind, bool kUniform, bool kKernel>
int search_in_parts(const SearchInput& in, std::int64_t n, const SearchOutput* outs,
                    std::int64_t* totals, int* countiac, int threads, SearchScratch& scratch) {
  using Writer = WriteSink<Dim, Kind, kUniform, kKernel, Walk::kRuns>;
  const Isa isa = active_isa();
  const bool stream = n >= kStreamingStoresMin;
  if (threads <= 1 || n < kParallelSearchMin) {
    Writer sink(in, outs[0], countiac, 0, stream);
    scan_particles<Walk, Dim, kUniform>(isa, in, 0, n, sink);
    sink.finish();
    totals[0] = sink.k;
    return 1;
  }
  Pipeline p = prepare(n, threads, scratch);
#pragma omp parallel num_threads(threads)
  {
    const int t = thread_index();
    weigh_blocks<Walk, Dim>(in, p);
#pragma omp single
    {
      sum_weights(p, team_size());
      split_ranges(p, 0.0, false);
    }
    const std::int64_t begin = p.begins[t], stop = p.begins[t + 1];
    int* counts = t == 0 ? countiac : p.priv + static_cast<std::size_t>(t - 1) * n;
    if (t > 0) std::fill(counts + begin, counts + n, 0);
    Writer sink(in, outs[t], counts, 0, stream);
    scan_particles<Walk, Dim, kUniform>(isa, in, begin, stop, sink);
    sink.finish();
    totals[t] = sink.k;
#pragma omp barrier
    sum_counts(countiac, p, false);
  }
  return p.team;
}

// The parallel any-order search estimates its slots from the exact pairs of one particle in
// kSampleEvery of each block, taken as kSampleStretches contiguous stretches spread over it:
// stretches, so that a periodic arrangement (such as the places of a lattice's particles in
// their cells) is sampled in proportion; spread, so that a density that changes across the
// block is too.
constexpr std::int64_t kSampleEvery = 16;
constexpr std::int64_t kSampleStretches = 8;

// estimate[b] = the expected pairs of block b, from stretches of its particles counted exactly.
// A worksharing loop of the calling team.
template <class Walk, int Dim, bool kUniform>
void estimate_blocks(Isa isa, const SearchInput& in, const Pipeline& p, double* estimate) {
#pragma omp for schedule(static)
  for (std::int64_t b = 0; b < p.blocks; ++b) {
    std::int64_t i0, i1;
    split_range(p.n, static_cast<int>(p.blocks), static_cast<int>(b), i0, i1);
    const std::int64_t size = i1 - i0;
    const std::int64_t stretch =
        std::max<std::int64_t>(1, size / (kSampleEvery * kSampleStretches));
    std::int64_t pairs = 0, sampled = 0;
    for (std::int64_t s = 0; s < kSampleStretches; ++s) {
      const std::int64_t a = i0 + s * size / kSampleStretches;
      const std::int64_t e = std::min(i1, a + stretch);
      if (a >= e) continue;
      pairs += count_pairs<Walk, Dim, kUniform>(isa, in, a, e);
      sampled += e - a;
    }
    estimate[b] = sampled > 0 ? static_cast<double>(pairs) * static_cast<double>(size) /
                                    static_cast<double>(sampled)
                              : 0.0;
  }
}

// The pairs of particles [i0, i1) once more, the first `skip` of them left out, written from
// position k of `out`; counted into `junk`, whose entries [i0, n) must hold small values.
template <class Walk, int Dim, KernelType Kind, bool kUniform, bool kKernel>
void search_again(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1,
                  std::int64_t skip, std::int64_t k, const SearchOutput& out, int* junk) {
  SlotSink<Dim, Kind, kUniform, kKernel> sink(in, out, junk, k, false);
  sink.skip = skip;
  scan_particles<Walk, Dim, kUniform>(isa, in, i0, i1, sink);
  sink.finish();
}

// The parallel any-order search cuts the particles into kChunksPerThread chunks of equal work
// per thread, each with its own slot of the output, and the threads take the chunks in turn as
// they become free: a thread on a slower or busier core takes fewer, and where a chunk's pairs
// go does not depend on who found them.
constexpr int kChunksPerThread = 16;

// Any order on several threads (see output_slots.hpp): the blocks are weighed and sampled and
// grouped into chunks, each with its slot; the threads take the chunks in order, write their
// pairs into the chunks' slots with nothing to count ahead, and afterwards the holes are closed
// and what did not fit is searched again. The chunks, the slots and so the output depend only on
// the thread count.
template <class Walk, int Dim, KernelType Kind, bool kUniform, bool kKernel>
std::int64_t slotted_search(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                            int* countiac, int threads, SearchScratch& scratch) {
  const Isa isa = active_isa();
  const bool stream = n >= kStreamingStoresMin;
  Pipeline p = prepare(n, threads, scratch);
  const auto most = static_cast<std::size_t>(threads) * kChunksPerThread;
  double* estimate = scratch.block_estimates.ensure(static_cast<std::size_t>(p.blocks));
  OutputSlot* slots = scratch.slots.ensure(most);
  std::int64_t* chunk_bounds = scratch.chunk_bounds.ensure(2 * (most + 1));
  std::int64_t* chunk_mids = chunk_bounds + most + 1;  // split_pipelined's, unused here
  std::atomic<std::int64_t> next_chunk{0};
  std::int64_t chunks = 0;
  // The first particle of a chunk; chunk `chunks` starts at n.
  const auto first = [&p, chunk_bounds](std::int64_t c) {
    std::int64_t i0, i1;
    split_range(p.n, static_cast<int>(p.blocks), static_cast<int>(chunk_bounds[c]), i0, i1);
    return i0;
  };
#pragma omp parallel num_threads(threads)
  {
    const int t = thread_index();
    weigh_blocks<Walk, Dim>(in, p);
    estimate_blocks<Walk, Dim, kUniform>(isa, in, p, estimate);
#pragma omp single
    {
      sum_weights(p, team_size());
      chunks =
          std::min<std::int64_t>(p.blocks, static_cast<std::int64_t>(p.team) * kChunksPerThread);
      split_pipelined(p.prefix, p.blocks, static_cast<int>(chunks), 0.0, nullptr, chunk_bounds,
                      chunk_mids);
      plan_slots(estimate, chunk_bounds, static_cast<int>(chunks), out.capacity, slots);
    }
    // Thread t >= 1 counts into its own array from its first chunk on: the chunks come in order,
    // and every partner of a particle comes after it.
    int* counts = t == 0 ? countiac : p.priv + static_cast<std::size_t>(t - 1) * n;
    std::int64_t begin = n;
    for_each_chunk(next_chunk, chunks, [&](std::int64_t c) {
      const std::int64_t i0 = first(c), i1 = first(c + 1);
      if (begin == n && t > 0) std::fill(counts + i0, counts + n, 0);
      begin = std::min(begin, i0);
      OutputSlot& slot = slots[c];
      SearchOutput mine = out;
      mine.capacity = slot.at + slot.room;
      SlotSink<Dim, Kind, kUniform, kKernel> sink(in, mine, counts, slot.at, stream);
      sink.room = slot.room;
      scan_particles<Walk, Dim, kUniform>(isa, in, i0, i1, sink);
      sink.finish();
      slot.found = sink.k - slot.at;
      slot.over_particle = sink.over_particle;
      slot.over_skip = sink.over_skip;
    });
    p.begins[t] = t == 0 ? 0 : begin;
#pragma omp barrier
    sum_counts(countiac, p, false);
  }
  std::int64_t total = 0;
  for (std::int64_t c = 0; c < chunks; ++c) total += slots[c].found;
  if (total > out.capacity) return total;  // the caller retries with room for all
  std::int64_t k = compact_slots(slots, static_cast<int>(chunks), Dim, kKernel, out);
  // The counts are in countiac now: the second thread's private counts serve as scratch.
  int* junk = p.priv;
  for (std::int64_t c = 0; c < chunks; ++c) {
    const OutputSlot& s = slots[c];
    if (s.found <= s.room) continue;
    std::fill(junk + s.over_particle, junk + n, 0);
    search_again<Walk, Dim, Kind, kUniform, kKernel>(isa, in, s.over_particle, first(c + 1),
                                                     s.over_skip, k, out, junk);
    k += s.found - s.room;
  }
  return total;
}

template <class Walk, int Dim, KernelType Kind, bool kUniform, bool kKernel>
std::int64_t search(const SearchInput& in, std::int64_t n, const SearchOutput& out, int* countiac,
                    const SearchOptions& o, SearchScratch& scratch) {
  const int threads = o.threads;
  const bool stream = n >= kStreamingStoresMin;
  const bool parallel = threads > 1 && n >= kParallelSearchMin;
  // The pipelined search clears countiac itself, in parallel; every other path here first.
  const bool pipelined = parallel && (!Walk::kRuns || o.caller_order);
  if (o.zero_counts && !pipelined) std::fill(countiac, countiac + n, 0);
  if constexpr (Walk::kRuns) {
    // Any order on a run grid: in slots on several threads (nothing is counted ahead).
    if (!o.caller_order) {
      if (parallel)
        return slotted_search<Walk, Dim, Kind, kUniform, kKernel>(in, n, out, countiac, threads,
                                                                  scratch);
      SlotSink<Dim, Kind, kUniform, kKernel> sink(in, out, countiac, 0, stream);
      scan_particles<Walk, Dim, kUniform>(active_isa(), in, 0, n, sink);
      sink.finish();
      return sink.k;
    }
  }
  // The canonical order: in the caller's order, pipelined on several threads.
  if (pipelined)
    return pipelined_search<Walk, Dim, Kind, kUniform, kKernel>(
        in, n, out, countiac, threads, o.perm, o.rows, o.zero_counts, scratch);
  WriteSink<Dim, Kind, kUniform, kKernel, Walk::kRuns> sink(in, out, countiac, 0, stream, o.perm);
  sink.rows = o.rows;
  scan_particles<Walk, Dim, kUniform>(active_isa(), in, 0, n, sink);
  sink.finish();
  return sink.k;
}

template <class Walk, int Dim, KernelType Kind>
std::int64_t search_values(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                           int* countiac, const SearchOptions& o, SearchScratch& scratch) {
  return o.uniform ? search<Walk, Dim, Kind, true, true>(in, n, out, countiac, o, scratch)
                   : search<Walk, Dim, Kind, false, true>(in, n, out, countiac, o, scratch);
}

/// The search with the kernel of options.kind; in pairs-only mode the kernel plays no part
/// (its support radius is in in.filter), so one instantiation serves all three.
template <class Walk, int Dim>
std::int64_t search_with_kernel(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                                int* countiac, const SearchOptions& o, SearchScratch& scratch) {
  constexpr KernelType kAny = KernelType::kCubicSpline;
  if (o.pairs_only) {
    return o.uniform ? search<Walk, Dim, kAny, true, false>(in, n, out, countiac, o, scratch)
                     : search<Walk, Dim, kAny, false, false>(in, n, out, countiac, o, scratch);
  }
  switch (o.kind) {
    case KernelType::kCubicSpline:
      return search_values<Walk, Dim, KernelType::kCubicSpline>(in, n, out, countiac, o, scratch);
    case KernelType::kGaussian:
      return search_values<Walk, Dim, KernelType::kGaussian>(in, n, out, countiac, o, scratch);
    case KernelType::kQuinticSpline:
      break;
  }
  return search_values<Walk, Dim, KernelType::kQuinticSpline>(in, n, out, countiac, o, scratch);
}

}  // namespace bgrid::detail::driver

#endif  // BGRID_SRC_SEARCH_DRIVER_HPP
