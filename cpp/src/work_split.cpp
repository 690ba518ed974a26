// The pipelined split of the parallel search (see work_split.hpp).
#include "work_split.hpp"

#include <algorithm>

namespace bgrid::detail {
namespace {

// The first block boundary b >= from with prefix[b] - prefix[from] >= budget (blocks if none).
std::int64_t boundary(const std::int64_t* prefix, std::int64_t blocks, std::int64_t from,
                      double budget) {
  const double target = static_cast<double>(prefix[from]) + std::max(0.0, budget);
  const std::int64_t* hit = std::lower_bound(prefix + from, prefix + blocks + 1, target,
                                             [](std::int64_t v, double x) { return v < x; });
  return std::min<std::int64_t>(hit - prefix, blocks);
}

// The pace of thread t: its time per unit of work (1 for all when pace is null).
double pace_of(const double* pace, int t) {
  return pace != nullptr ? pace[t] : 1.0;
}

// Greedy ranges for a time budget tau: each thread takes blocks until its time reaches tau.
// Returns the last thread's finishing time beyond tau (<= 0 when tau is enough).
double greedy(const std::int64_t* prefix, std::int64_t blocks, int threads, double count_cost,
              double replay_cost, const double* pace, double tau, std::int64_t* bounds,
              std::int64_t* mids) {
  const auto work = [prefix](std::int64_t a, std::int64_t b) {
    return static_cast<double>(prefix[b] - prefix[a]);
  };
  bounds[0] = 0;
  double start = 0.0;  // Q(t): when thread t can start filling
  for (int t = 0; t + 1 < threads; ++t) {
    const double r = pace_of(pace, t), count = count_cost * pace_of(pace, t + 1);
    const std::int64_t a = bounds[t];
    // The work X of range t that ends at tau: thread t fills A = W(a, mid) at r per unit and
    // the tail after it at r * replay_cost, where the mid meets thread t + 1's count:
    // start + r A = count (X - A). With the tail at full cost this is X = (tau - start) / r.
    const double full = (tau - start) / r;
    double budget = full;
    if (replay_cost < 1.0) {
      const double k = r * (1.0 - replay_cost) / (r + count);
      budget = (tau - start * (1.0 - k)) / (r * replay_cost + k * count);
      // A mid at a (the count done before thread t starts): all of range t replayed.
      if (count * budget < start) budget = (tau - start) / (r * replay_cost);
      budget = std::max(budget, full);
    }
    const std::int64_t b = boundary(prefix, blocks, a, budget);
    bounds[t + 1] = b;
    // The mid where thread t reaches it as thread t + 1 finishes counting the tail after it:
    // start + r W(a, m) = count W(m, b), at the block boundary nearest to it.
    const double ahead = (count * work(a, b) - start) / (r + count);
    std::int64_t m = boundary(prefix, b, a, ahead);
    const auto ready = [&](std::int64_t mid) {
      return std::max(start + r * work(a, mid), count * work(mid, b));
    };
    if (m > a && ready(m - 1) <= ready(m)) --m;
    mids[t] = m;
    start = ready(m);
  }
  bounds[threads] = blocks;
  mids[threads - 1] = blocks;
  return start + pace_of(pace, threads - 1) * work(bounds[threads - 1], blocks) - tau;
}

}  // namespace

void split_pipelined(const std::int64_t* prefix, std::int64_t blocks, int threads,
                     double count_cost, const double* pace, std::int64_t* bounds,
                     std::int64_t* mids, double replay_cost) {
  if (threads <= 1) {
    bounds[0] = 0;
    bounds[1] = blocks;
    mids[0] = blocks;
    return;
  }
  double slowest = 1.0;
  for (int t = 0; pace != nullptr && t < threads; ++t) slowest = std::max(slowest, pace[t]);
  // Bisection on the common finishing time.
  double lo = 0.0, hi = static_cast<double>(prefix[blocks]) * (1.0 + count_cost) * slowest + 1.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (greedy(prefix, blocks, threads, count_cost, replay_cost, pace, mid, bounds, mids) <= 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  greedy(prefix, blocks, threads, count_cost, replay_cost, pace, hi, bounds, mids);
}

}  // namespace bgrid::detail
