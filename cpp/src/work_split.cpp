// The pipelined split of the parallel search (see work_split.hpp).
#include "work_split.hpp"

#include <algorithm>

namespace bgrid::detail {
namespace {

// Greedy ranges for a time budget tau: each thread takes blocks until its work reaches tau.
// Returns the work left for the last thread beyond tau (<= 0 when tau is enough).
double greedy(const std::int64_t* prefix, std::int64_t blocks, int threads, double count_cost,
              double tau, std::int64_t* bounds) {
  bounds[0] = 0;
  double previous = 0.0;
  for (int t = 0; t + 1 < threads; ++t) {
    const double budget = tau - count_cost * previous;
    const std::int64_t from = bounds[t];
    // The first boundary b >= from with prefix[b] - prefix[from] >= budget.
    const double target = static_cast<double>(prefix[from]) + std::max(0.0, budget);
    const std::int64_t* hit = std::lower_bound(prefix + from, prefix + blocks + 1, target,
                                               [](std::int64_t v, double x) { return v < x; });
    bounds[t + 1] = std::min<std::int64_t>(hit - prefix, blocks);
    previous = static_cast<double>(prefix[bounds[t + 1]] - prefix[from]);
  }
  bounds[threads] = blocks;
  const double last =
      count_cost * previous + static_cast<double>(prefix[blocks] - prefix[bounds[threads - 1]]);
  return last - tau;
}

}  // namespace

void split_pipelined(const std::int64_t* prefix, std::int64_t blocks, int threads,
                     double count_cost, std::int64_t* bounds) {
  if (threads <= 1) {
    bounds[0] = 0;
    bounds[1] = blocks;
    return;
  }
  // Bisection on the common finishing time.
  double lo = 0.0, hi = static_cast<double>(prefix[blocks]) * (1.0 + count_cost) + 1.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (greedy(prefix, blocks, threads, count_cost, mid, bounds) <= 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  greedy(prefix, blocks, threads, count_cost, hi, bounds);
}

}  // namespace bgrid::detail
