// The slots of the parallel any-order search (output_slots.hpp): their plan stays within the
// capacity, and closing the holes leaves every written entry once in [0, W).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "output_slots.hpp"

namespace {

using bgrid::detail::compact_slots;
using bgrid::detail::OutputSlot;
using bgrid::detail::plan_slots;
using bgrid::detail::SearchOutput;

TEST(OutputSlots, PlanCoversTheCapacityInOrderWithAMargin) {
  const std::vector<double> estimate = {100.0, 0.0, 2500.5, 7.0, 0.0, 1e6};
  const std::vector<std::int64_t> bounds = {0, 2, 3, 6};
  for (std::int64_t capacity : {0, 50, 3000, 10000000}) {
    std::vector<OutputSlot> slots(3);
    plan_slots(estimate.data(), bounds.data(), 3, capacity, slots.data());
    EXPECT_EQ(slots[0].at, 0);
    for (int t = 0; t < 3; ++t) {
      EXPECT_GE(slots[t].room, 0);
      EXPECT_LE(slots[t].at + slots[t].room, capacity);
      if (t > 0) {
        EXPECT_EQ(slots[t].at, std::min(slots[t - 1].at + slots[t - 1].room, capacity));
      }
    }
    if (capacity == 10000000) {
      EXPECT_GE(slots[0].room, 100 + 256);  // the estimate, with its margin
      EXPECT_GE(slots[1].room, 2501 + 256);
      EXPECT_EQ(slots[2].room, capacity - slots[2].at);  // the last takes the rest
    }
  }
}

// Random slots, each with fewer, as many or more entries found than it has room for; the entries
// written are tagged with their original place, and after the compaction [0, W) holds each tag
// once, in all four arrays.
TEST(OutputSlots, CompactionMovesEveryWrittenEntryIntoTheHolesOnce) {
  std::mt19937 rng(5);
  for (int round = 0; round < 300; ++round) {
    const int team = 1 + static_cast<int>(rng() % 40);
    const int dim = 1 + static_cast<int>(rng() % 3);
    std::vector<OutputSlot> slots(team);
    std::int64_t at = 0;
    for (int t = 0; t < team; ++t) {
      slots[t].at = at;
      slots[t].room = static_cast<std::int64_t>(rng() % 50);
      const std::int64_t found = static_cast<std::int64_t>(rng() % 60);
      slots[t].found = rng() % 4 == 0 ? slots[t].room : found;
      at += slots[t].room;
    }
    const auto size = static_cast<std::size_t>(at);
    std::vector<int> pi(size, -1), pj(size, -1);
    std::vector<double> w(size, -1.0), dwdx(size * dim, -1.0);
    std::vector<int> want;
    for (const OutputSlot& s : slots) {
      for (std::int64_t k = s.at; k < s.at + s.written(); ++k) {
        const int tag = static_cast<int>(k);
        pi[k] = tag;
        pj[k] = tag + 1000000;
        w[k] = tag + 0.5;
        for (int d = 0; d < dim; ++d) dwdx[k * dim + d] = tag * 4.0 + d;
        want.push_back(tag);
      }
    }
    SearchOutput out;
    out.capacity = at;
    out.pair_i = pi.data();
    out.pair_j = pj.data();
    out.w = w.data();
    out.dwdx = dwdx.data();
    const std::int64_t written = compact_slots(slots.data(), team, dim, true, out);
    ASSERT_EQ(written, static_cast<std::int64_t>(want.size()));
    std::vector<int> got(pi.begin(), pi.begin() + written);
    for (std::int64_t k = 0; k < written; ++k) {
      ASSERT_EQ(pj[k], pi[k] + 1000000) << "entry " << k;
      ASSERT_EQ(w[k], pi[k] + 0.5) << "entry " << k;
      for (int d = 0; d < dim; ++d) ASSERT_EQ(dwdx[k * dim + d], pi[k] * 4.0 + d);
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "round " << round;
  }
}

// Without `values` (pairs only), w and dwdx are not touched, even when they are given.
TEST(OutputSlots, PairsOnlyCompactionLeavesTheValuesAlone) {
  std::vector<OutputSlot> slots(2);
  slots[0] = {0, 10, 4, -1, 0};
  slots[1] = {10, 10, 10, -1, 0};
  std::vector<int> pi(20), pj(20);
  for (int k = 0; k < 20; ++k) pi[k] = pj[k] = k;
  std::vector<double> w(20, 7.0), dwdx(40, 8.0);
  SearchOutput out;
  out.capacity = 20;
  out.pair_i = pi.data();
  out.pair_j = pj.data();
  out.w = w.data();
  out.dwdx = dwdx.data();
  EXPECT_EQ(compact_slots(slots.data(), 2, 2, false, out), 14);
  EXPECT_EQ(w, std::vector<double>(20, 7.0));
  EXPECT_EQ(dwdx, std::vector<double>(40, 8.0));
  std::vector<int> got(pi.begin(), pi.begin() + 14);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<int>{0, 1, 2, 3, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19}));
}

}  // namespace
