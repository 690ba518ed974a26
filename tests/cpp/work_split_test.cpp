// The pipelined split of the parallel search: contiguous ranges that cover every block, with
// balanced work.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "work_split.hpp"

namespace {

// The finishing time of each thread under the pipeline, thread t taking pace[t] per unit of work
// (1 without paces): it starts filling at Q(t) = max(Q(t-1) + pace[t-1] W(bounds[t-1],
// mids[t-1]), pace[t] c W(mids[t-1], bounds[t])), Q(0) = 0, and finishes at Q(t) + pace[t]
// W(range t).
std::vector<double> finish_times(const std::vector<std::int64_t>& prefix,
                                 const std::vector<std::int64_t>& bounds,
                                 const std::vector<std::int64_t>& mids, double count_cost,
                                 const std::vector<double>& pace = {}) {
  const auto work = [&](std::int64_t a, std::int64_t b) {
    return static_cast<double>(prefix[b] - prefix[a]);
  };
  const auto r = [&](std::size_t t) { return pace.empty() ? 1.0 : pace[t]; };
  std::vector<double> finish;
  double start = 0.0;
  for (std::size_t t = 0; t + 1 < bounds.size(); ++t) {
    if (t > 0)
      start = std::max(start + r(t - 1) * work(bounds[t - 1], mids[t - 1]),
                       r(t) * count_cost * work(mids[t - 1], bounds[t]));
    finish.push_back(start + r(t) * work(bounds[t], bounds[t + 1]));
  }
  return finish;
}

// The checks every split must pass: contiguous ranges in order that cover all blocks, each mid
// within its range, the last one at the end.
void expect_valid(const std::vector<std::int64_t>& bounds, const std::vector<std::int64_t>& mids,
                  std::int64_t blocks) {
  const std::size_t threads = mids.size();
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), blocks);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
  for (std::size_t t = 0; t < threads; ++t) {
    EXPECT_GE(mids[t], bounds[t]);
    EXPECT_LE(mids[t], bounds[t + 1]);
  }
  EXPECT_EQ(mids.back(), blocks);
}

TEST(WorkSplit, RangesCoverAllBlocksInOrderAndBalanceTheWork) {
  for (int threads : {1, 2, 3, 8}) {
    for (int pattern = 0; pattern < 3; ++pattern) {
      const std::int64_t blocks = 200;
      std::vector<std::int64_t> prefix(blocks + 1, 0);
      for (std::int64_t b = 0; b < blocks; ++b) {
        const std::int64_t w = pattern == 0 ? 100 : (pattern == 1 ? 1 + b : (b % 7 == 0 ? 500 : 3));
        prefix[b + 1] = prefix[b] + w;
      }
      std::vector<std::int64_t> bounds(threads + 1, -1), mids(threads, -1);
      bgrid::detail::split_pipelined(prefix.data(), blocks, threads, 0.35, nullptr, bounds.data(),
                                     mids.data());
      expect_valid(bounds, mids, blocks);
      const std::vector<double> finish = finish_times(prefix, bounds, mids, 0.35);
      const double last = *std::max_element(finish.begin(), finish.end());
      const double total = static_cast<double>(prefix[blocks]);
      // Counting a tail of each range: the ideal time is at most that of counting whole ranges,
      // total (1 + c (threads - 1) / threads) / threads, up to the granularity of a few blocks
      // (the largest weighs 500).
      const double whole = total * (1.0 + 0.35 * (threads - 1) / threads) / threads;
      EXPECT_LE(last, whole + 3.0 * 500.0) << threads << " threads, pattern " << pattern;
      if (threads == 2 && pattern == 0) {
        // Even weights on two threads: (1 + c) / (2 + c) of the work, as work_split.hpp derives.
        EXPECT_NEAR(last, total * 1.35 / 2.35, 2.0 * 100.0);
      }
    }
  }
}

TEST(WorkSplit, PacesGiveTheSlowerThreadsLessWork) {
  // Two threads on even weights: with c' = pace[1] c, thread 0 fills head + tail with
  // pace[0] head = c' tail, thread 1 starts at c' tail and ends with thread 0 at
  // T = pace[0] (head + tail), so T = total (c' + pace[0]) / (c' / pace[0] + 1 + pace[0] /
  // pace[1]).
  const std::int64_t blocks = 400;
  std::vector<std::int64_t> prefix(blocks + 1, 0);
  for (std::int64_t b = 0; b < blocks; ++b) prefix[b + 1] = prefix[b] + 100;
  const double total = static_cast<double>(prefix[blocks]), c = 0.3;
  for (const std::vector<double>& pace :
       {std::vector<double>{1.0, 1.0}, {1.0, 1.5}, {1.5, 1.0}, {0.25, 4.0}, {4.0, 0.25}}) {
    std::vector<std::int64_t> bounds(3, -1), mids(2, -1);
    bgrid::detail::split_pipelined(prefix.data(), blocks, 2, c, pace.data(), bounds.data(),
                                   mids.data());
    expect_valid(bounds, mids, blocks);
    const std::vector<double> finish = finish_times(prefix, bounds, mids, c, pace);
    const double count = pace[1] * c;
    const double ideal = total * (count + pace[0]) / (count / pace[0] + 1.0 + pace[0] / pace[1]);
    const double slack = 2.0 * 100.0 * std::max(pace[0], pace[1]);
    EXPECT_NEAR(std::max(finish[0], finish[1]), ideal, slack) << pace[0] << " " << pace[1];
    EXPECT_NEAR(finish[0], finish[1], slack) << pace[0] << " " << pace[1];
  }
  // Without counting, each thread's work is in inverse proportion to its pace; on uneven
  // weights, for 3 and 5 threads, the finishing times agree to within a few blocks' time.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pick(0.25, 4.0);
  for (int threads : {3, 5}) {
    for (double cost : {0.0, 0.4}) {
      std::vector<std::int64_t> uneven(blocks + 1, 0);
      for (std::int64_t b = 0; b < blocks; ++b) uneven[b + 1] = uneven[b] + 10 + (b * 37) % 90;
      std::vector<double> pace(threads);
      for (double& v : pace) v = pick(rng);
      std::vector<std::int64_t> bounds(threads + 1, -1), mids(threads, -1);
      bgrid::detail::split_pipelined(uneven.data(), blocks, threads, cost, pace.data(),
                                     bounds.data(), mids.data());
      expect_valid(bounds, mids, blocks);
      const std::vector<double> finish = finish_times(uneven, bounds, mids, cost, pace);
      const double slack = 3.0 * 100.0 * *std::max_element(pace.begin(), pace.end());
      EXPECT_LE(*std::max_element(finish.begin(), finish.end()) -
                    *std::min_element(finish.begin(), finish.end()),
                slack)
          << threads << " threads, cost " << cost;
    }
  }
}

TEST(WorkSplit, KeptTailsGiveTheFirstThreadMoreWork) {
  // Two threads on even weights, thread 1 keeping what it counts and thread 0 filling its tail
  // from that at rho per unit: thread 0 fills head A then tail X - A with A = c (X - A) (the
  // count meets it at the mid), thread 1 starts there and fills the rest; both end at
  // T = X (1 - (1 - rho) / (1 + c)) with X = total / (2 - (1 - rho + c) / (1 + c)).
  const std::int64_t blocks = 400;
  std::vector<std::int64_t> prefix(blocks + 1, 0);
  for (std::int64_t b = 0; b < blocks; ++b) prefix[b + 1] = prefix[b] + 100;
  const double total = static_cast<double>(prefix[blocks]), c = 0.3;
  const auto work = [&](std::int64_t a, std::int64_t b) {
    return static_cast<double>(prefix[b] - prefix[a]);
  };
  double first_range = 0.0;
  for (double rho : {1.0, 0.8, 0.6, 0.4}) {
    std::vector<std::int64_t> bounds(3, -1), mids(2, -1);
    bgrid::detail::split_pipelined(prefix.data(), blocks, 2, c, nullptr, bounds.data(), mids.data(),
                                   rho);
    expect_valid(bounds, mids, blocks);
    const double head = work(0, mids[0]), tail = work(mids[0], bounds[1]);
    const double finish0 = head + rho * tail;
    const double finish1 = std::max(head, c * tail) + work(bounds[1], blocks);
    const double x = total / (2.0 - (1.0 - rho + c) / (1.0 + c));
    const double ideal = x * (1.0 - (1.0 - rho) / (1.0 + c));
    EXPECT_NEAR(finish0, finish1, 2.0 * 100.0) << rho;
    EXPECT_NEAR(std::max(finish0, finish1), ideal, 2.0 * 100.0) << rho;
    EXPECT_NEAR(work(0, bounds[1]), x, 2.0 * 100.0) << rho;
    // The cheaper the replay, the larger the first range.
    EXPECT_GT(work(0, bounds[1]), first_range) << rho;
    first_range = work(0, bounds[1]);
  }
}

TEST(WorkSplit, NoWorkGivesEmptyRanges) {
  std::vector<std::int64_t> prefix(11, 0);
  std::vector<std::int64_t> bounds(4, -1), mids(3, -1);
  bgrid::detail::split_pipelined(prefix.data(), 10, 3, 0.35, nullptr, bounds.data(), mids.data());
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), 10);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
}

}  // namespace
