// The slots of the parallel any-order search, and the closing of their holes (output_slots.hpp).
#include "output_slots.hpp"

#include <cmath>

namespace bgrid::detail {

void plan_slots(const double* estimate, const std::int64_t* bounds, int team, std::int64_t capacity,
                OutputSlot* slots) {
  // The margin: a slot too large costs a move of the surplus, one too small a search again of
  // the rest of its range, several times dearer per pair.
  constexpr double kMargin = 1.0 / 128.0;
  constexpr std::int64_t kMinMargin = 256;
  std::int64_t at = 0;
  for (int t = 0; t < team; ++t) {
    double expected = 0.0;
    for (std::int64_t b = bounds[t]; b < bounds[t + 1]; ++b) expected += estimate[b];
    const std::int64_t start = std::min(at, capacity);
    slots[t] = OutputSlot{};
    slots[t].at = start;
    if (t + 1 == team) {
      slots[t].room = capacity - start;
      break;
    }
    // The estimate is at most a few times the particles' candidates, far below 2^62.
    const double size = std::ceil(expected * (1.0 + kMargin)) + static_cast<double>(kMinMargin);
    at = start + static_cast<std::int64_t>(size);
    slots[t].room = std::min(at, capacity) - start;
  }
}

std::int64_t compact_slots(const OutputSlot* slots, int team, int dim, bool values,
                           const SearchOutput& out) {
  std::int64_t total = 0;
  for (int t = 0; t < team; ++t) total += slots[t].written();
  const auto move = [&](std::int64_t to, std::int64_t from, std::int64_t count) {
    const auto n = static_cast<std::size_t>(count);
    if (out.pair_i != nullptr) std::memcpy(out.pair_i + to, out.pair_i + from, sizeof(int) * n);
    if (out.pair_j != nullptr) std::memcpy(out.pair_j + to, out.pair_j + from, sizeof(int) * n);
    if (!values) return;
    std::memcpy(out.w + to, out.w + from, sizeof(double) * n);
    std::memcpy(out.dwdx + to * dim, out.dwdx + from * dim, sizeof(double) * n * dim);
  };
  // The holes below `total` (after each slot's written part, up to the next slot) take, in
  // order, the written entries at or past `total`; the two have the same size, and a hole lies
  // below every entry it takes, so no copy overlaps another.
  int src = 0;                              // the slot whose entries move next
  std::int64_t from = 0;                    // the next of them
  const auto next_source = [&]() -> bool {  // advances src/from to an entry at or past total
    for (; src < team; ++src) {
      const std::int64_t lo = std::max(slots[src].at, total),
                         hi = slots[src].at + slots[src].written();
      if (from < lo) from = lo;
      if (from < hi) return true;
    }
    return false;
  };
  for (int t = 0; t + 1 < team; ++t) {
    std::int64_t hole = slots[t].at + slots[t].written();
    const std::int64_t hole_end = std::min(slots[t + 1].at, total);
    while (hole < hole_end && next_source()) {
      const std::int64_t count =
          std::min(hole_end - hole, slots[src].at + slots[src].written() - from);
      move(hole, from, count);
      hole += count;
      from += count;
    }
  }
  return total;
}

}  // namespace bgrid::detail
