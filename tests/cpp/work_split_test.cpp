// The pipelined split of the parallel search: contiguous ranges that cover every block, with
// balanced work.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "work_split.hpp"

namespace {

// The work of each thread under the pipeline: W(0), then count_cost * W(t-1) + W(t).
std::vector<double> thread_work(const std::vector<std::int64_t>& prefix,
                                const std::vector<std::int64_t>& bounds, double count_cost) {
  std::vector<double> work;
  for (std::size_t t = 0; t + 1 < bounds.size(); ++t) {
    const double own = static_cast<double>(prefix[bounds[t + 1]] - prefix[bounds[t]]);
    const double before =
        t == 0 ? 0.0 : static_cast<double>(prefix[bounds[t]] - prefix[bounds[t - 1]]);
    work.push_back(own + count_cost * before);
  }
  return work;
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
      std::vector<std::int64_t> bounds(threads + 1, -1);
      bgrid::detail::split_pipelined(prefix.data(), blocks, threads, 0.35, bounds.data());
      EXPECT_EQ(bounds.front(), 0);
      EXPECT_EQ(bounds.back(), blocks);
      EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
      const std::vector<double> work = thread_work(prefix, bounds, 0.35);
      const double most = *std::max_element(work.begin(), work.end());
      double total = 0.0;
      for (double w : work) total += w;
      // Balanced up to the granularity of one block (the largest weighs 500).
      EXPECT_LE(most, total / threads + 1.35 * 500.0) << threads << " threads, pattern " << pattern;
    }
  }
}

TEST(WorkSplit, NoWorkGivesEmptyRanges) {
  std::vector<std::int64_t> prefix(11, 0);
  std::vector<std::int64_t> bounds(4, -1);
  bgrid::detail::split_pipelined(prefix.data(), 10, 3, 0.35, bounds.data());
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), 10);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
}

}  // namespace
