// The output of the parallel any-order search, cut into slots ahead of time: each thread writes
// its range of particles from an estimate of where its pairs start, so that no thread counts
// pairs before it writes or waits for another (the canonical order cannot do this: its pairs
// must follow one another exactly, and search_driver.hpp pipelines it instead).
//
// A thread's slot is an estimate of its pairs (a sample of its blocks, counted exactly) plus a
// margin. What the estimates miss is put right afterwards, at a cost that grows with the miss
// and not with the output:
// - a slot that was too large leaves a hole, which the entries from the end of the output fill
//   (they move, which any order allows);
// - a slot that was too small leaves pairs unwritten: its thread notes the first particle whose
//   pairs went past the slot's end, and that particle's range is searched again, its pairs before
//   the slot's end skipped, and the rest written after everything else.
// The slots depend only on the input and the thread count, and so does the output.
#ifndef BGRID_SRC_OUTPUT_SLOTS_HPP
#define BGRID_SRC_OUTPUT_SLOTS_HPP

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include "pair_search.hpp"

namespace bgrid::detail {

/// One thread's part of the output.
struct OutputSlot {
  std::int64_t at = 0;              // where its pairs start
  std::int64_t room = 0;            // how many it may write there (within the caller's capacity)
  std::int64_t found = 0;           // how many it found
  std::int64_t over_particle = -1;  // the first particle whose pairs went past the room, or -1
  std::int64_t over_skip = 0;       // how many of that particle's pairs fitted

  std::int64_t written() const { return std::min(found, room); }
};

/**
 * The slots of `team` threads whose ranges of blocks are bounds[0..team] (bounds[0] = 0), from
 * estimate[b], the expected pairs of block b: slot t holds its estimate plus a margin of 1/128 and
 * 256 pairs, the last slot the rest of the capacity. No slot reaches past `capacity`.
 */
void plan_slots(const double* estimate, const std::int64_t* bounds, int team, std::int64_t capacity,
                OutputSlot* slots);

/**
 * Moves the entries of the slots' written parts that lie at or past W (the number of written
 * entries) into the holes below W, so that [0, W) holds every written entry once. Copies
 * pair_i and pair_j where not null, and with `values` w and dwdx (dim values per entry; in
 * pairs-only mode these are not the search's to touch). Returns W.
 */
std::int64_t compact_slots(const OutputSlot* slots, int team, int dim, bool values,
                           const SearchOutput& out);

/**
 * The sink of the any-order run search (WriteSink with kRuns): it also notes, in `slot`, the
 * first particle whose pairs go past `room` entries of its output, and it can skip the first
 * `skip` pairs it is given (the pairs that a search again of a range already wrote).
 */
template <int Dim, KernelType Kind, bool kUniform, bool kKernel>
struct SlotSink : WriteSink<Dim, Kind, kUniform, kKernel, true> {
  using Base = WriteSink<Dim, Kind, kUniform, kKernel, true>;
  std::int64_t room = std::numeric_limits<std::int64_t>::max();
  std::int64_t seen = 0;  // pairs so far
  std::int64_t skip = 0;
  std::int64_t over_particle = -1, over_skip = 0;

  using Base::Base;

  template <Isa I>
  inline void flush(Batch<Dim>& b) {
    if (skip > 0) drop_front(b);
    Base::template flush<I>(b);
  }

  inline void row(std::int64_t a, std::int64_t pairs) {
    if (over_particle < 0 && seen + pairs > room) {
      over_particle = a;
      over_skip = room - seen;
    }
    seen += pairs;
    Base::row(a, pairs);
  }

 private:
  // Drops the first min(skip, b.m) pairs of the batch.
  inline void drop_front(Batch<Dim>& b) {
    const int drop = static_cast<int>(std::min<std::int64_t>(skip, b.m));
    const int keep = b.m - drop;
    const auto shift = [drop, keep](auto* v) {
      std::memmove(v, v + drop, sizeof(*v) * static_cast<std::size_t>(keep));
    };
    shift(b.i);
    shift(b.j);
    if constexpr (Base::kValues) {
      for (int d = 0; d < Dim; ++d) shift(b.dx[d]);
      shift(b.r2);
      if constexpr (!kUniform) shift(b.hbar);
    }
    b.m = keep;
    skip -= drop;
  }
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_OUTPUT_SLOTS_HPP
