// The pipelined split of the parallel search: contiguous ranges that cover every block, with
// balanced work.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "work_split.hpp"

namespace {

// The finishing time of each thread under the pipeline: thread t starts filling at
// Q(t) = max(Q(t-1) + W(bounds[t-1], mids[t-1]), c W(mids[t-1], bounds[t])), Q(0) = 0, and
// finishes at Q(t) + W(range t).
std::vector<double> finish_times(const std::vector<std::int64_t>& prefix,
                                 const std::vector<std::int64_t>& bounds,
                                 const std::vector<std::int64_t>& mids, double count_cost) {
  const auto work = [&](std::int64_t a, std::int64_t b) {
    return static_cast<double>(prefix[b] - prefix[a]);
  };
  std::vector<double> finish;
  double start = 0.0;
  for (std::size_t t = 0; t + 1 < bounds.size(); ++t) {
    if (t > 0)
      start = std::max(start + work(bounds[t - 1], mids[t - 1]),
                       count_cost * work(mids[t - 1], bounds[t]));
    finish.push_back(start + work(bounds[t], bounds[t + 1]));
  }
  return finish;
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
      bgrid::detail::split_pipelined(prefix.data(), blocks, threads, 0.35, bounds.data(),
                                     mids.data());
      EXPECT_EQ(bounds.front(), 0);
      EXPECT_EQ(bounds.back(), blocks);
      EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
      for (int t = 0; t < threads; ++t) {
        EXPECT_GE(mids[t], bounds[t]);
        EXPECT_LE(mids[t], bounds[t + 1]);
      }
      EXPECT_EQ(mids.back(), blocks);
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

TEST(WorkSplit, NoWorkGivesEmptyRanges) {
  std::vector<std::int64_t> prefix(11, 0);
  std::vector<std::int64_t> bounds(4, -1), mids(3, -1);
  bgrid::detail::split_pipelined(prefix.data(), 10, 3, 0.35, bounds.data(), mids.data());
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), 10);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
}

}  // namespace
