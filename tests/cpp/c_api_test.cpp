// The C API: the same pairs as the oracle through bgrid_find, status codes, messages, NULL
// handling and the getters.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "bgrid/bgrid.h"
#include "support/brute_force.hpp"

namespace {

using bgrid_test::brute_force;
using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;

// A finder that is destroyed at the end of the scope.
struct Finder {
  bgrid_finder* f = nullptr;
  Finder() { EXPECT_EQ(bgrid_create(&f), BGRID_OK); }
  ~Finder() { bgrid_destroy(f); }
};

struct Arrays {
  std::vector<int> pi, pj, count;
  std::vector<double> w, dwdx;
  int niac = -1;
  Arrays(int dim, int n, int capacity)
      : pi(capacity), pj(capacity), count(n), w(capacity), dwdx(dim * capacity) {}
};

int find(bgrid_finder* f, const PointSet& s, int skf, int capacity, Arrays& a) {
  return bgrid_find(f, s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data(), skf,
                    capacity, &a.niac, a.pi.data(), a.pj.data(), a.w.data(), a.dwdx.data(),
                    a.count.data());
}

PairListData as_list(const Arrays& a, int dim) {
  PairListData d;
  d.niac = a.niac;
  d.pair_i.assign(a.pi.begin(), a.pi.begin() + a.niac);
  d.pair_j.assign(a.pj.begin(), a.pj.begin() + a.niac);
  d.w.assign(a.w.begin(), a.w.begin() + a.niac);
  d.dwdx.assign(a.dwdx.begin(), a.dwdx.begin() + static_cast<std::ptrdiff_t>(dim) * a.niac);
  d.countiac = a.count;
  return d;
}

TEST(CApi, FindMatchesBruteForceInBothHForms) {
  Finder f;
  PointSet s = bgrid_test::random_box(2, 1000, 1.0, 0.02, 3);
  for (int form = 0; form < 2; ++form) {
    if (form == 1) bgrid_test::vary_h(s, 0.7, 1.3, 4);
    for (int skf = 1; skf <= 3; ++skf) {
      const PairListData want = brute_force(s, skf);
      Arrays a(2, s.n, want.niac);
      ASSERT_EQ(find(f.f, s, skf, want.niac, a), BGRID_OK) << bgrid_last_error(f.f);
      expect_same_pairs(want, as_list(a, 2), "C API");
      EXPECT_STREQ(bgrid_last_error(f.f), "");
    }
  }
}

TEST(CApi, SetDivisionsAndReadThemBack) {
  Finder f;
  int used[3] = {-1, -1, -1};
  ASSERT_EQ(bgrid_divisions_used(f.f, used), BGRID_OK);
  EXPECT_EQ(used[0], 0);
  const int div[2] = {6, 4};
  ASSERT_EQ(bgrid_set_divisions(f.f, 2, div), BGRID_OK);
  const PointSet s = bgrid_test::random_box(2, 500, 1.0, 0.01, 5);
  Arrays a(2, s.n, 10000);
  ASSERT_EQ(find(f.f, s, 1, 10000, a), BGRID_OK);
  ASSERT_EQ(bgrid_divisions_used(f.f, used), BGRID_OK);
  EXPECT_EQ(used[0], 6);
  EXPECT_EQ(used[1], 4);
  EXPECT_EQ(used[2], 1);
  const int automatic[2] = {0, 0};
  ASSERT_EQ(bgrid_set_divisions(f.f, 2, automatic), BGRID_OK);
  const int bad[2] = {0, 3};
  EXPECT_EQ(bgrid_set_divisions(f.f, 2, bad), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(bgrid_last_error(f.f)), "");
  EXPECT_EQ(bgrid_set_divisions(f.f, 5, div), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_set_divisions(f.f, 2, nullptr), BGRID_ERROR_INVALID_ARGUMENT);
}

TEST(CApi, PairsOnlyAcceptsNullKernelArrays) {
  Finder f;
  ASSERT_EQ(bgrid_set_pairs_only(f.f, 1), BGRID_OK);
  const PointSet s = bgrid_test::random_box(3, 500, 1.0, 0.05, 6);
  const PairListData want = brute_force(s, 1, false);
  std::vector<int> pi(want.niac), pj(want.niac), count(s.n);
  int niac = -1;
  ASSERT_EQ(bgrid_find(f.f, 3, s.n, s.x.data(), 1, s.h.data(), 1, want.niac, &niac, pi.data(),
                       pj.data(), nullptr, nullptr, count.data()),
            BGRID_OK)
      << bgrid_last_error(f.f);
  EXPECT_EQ(niac, want.niac);
  EXPECT_EQ(pi, want.pair_i);
  EXPECT_EQ(pj, want.pair_j);
  EXPECT_EQ(count, want.countiac);
  ASSERT_EQ(bgrid_set_pairs_only(f.f, 0), BGRID_OK);
  EXPECT_EQ(bgrid_find(f.f, 3, s.n, s.x.data(), 1, s.h.data(), 1, want.niac, &niac, pi.data(),
                       pj.data(), nullptr, nullptr, count.data()),
            BGRID_ERROR_INVALID_ARGUMENT);
}

// Whether the pairs of a find are sorted by pair_i, then pair_j (the canonical order).
bool sorted_by_i_then_j(const Arrays& a) {
  for (int k = 1; k < a.niac; ++k) {
    if (a.pi[k - 1] > a.pi[k] || (a.pi[k - 1] == a.pi[k] && a.pj[k - 1] >= a.pj[k])) return false;
  }
  return true;
}

// bgrid_set_order takes BGRID_ORDER_CANONICAL (0) and BGRID_ORDER_ANY (1) only. A NULL finder,
// -1 and 2 are invalid arguments with a message, and leave the setting as it was: after the
// canonical order was set, a find still gives the brute force's list in its order. (The any
// order may be the canonical one, so its survival can be checked only by its contract.)
TEST(CApi, SetOrderChecksItsArgument) {
  EXPECT_EQ(BGRID_ORDER_CANONICAL, 0);
  EXPECT_EQ(BGRID_ORDER_ANY, 1);
  EXPECT_EQ(bgrid_set_order(nullptr, BGRID_ORDER_ANY), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_set_order(nullptr, BGRID_ORDER_CANONICAL), BGRID_ERROR_INVALID_ARGUMENT);

  Finder f;
  const PointSet s = bgrid_test::random_box(2, 2000, 1.0, 0.02, 8);
  const PairListData want = brute_force(s, 1);
  ASSERT_GT(want.niac, 1000);
  for (int first : {BGRID_ORDER_CANONICAL, BGRID_ORDER_ANY}) {
    ASSERT_EQ(bgrid_set_order(f.f, first), BGRID_OK);
    EXPECT_STREQ(bgrid_last_error(f.f), "");
    for (int bad : {-1, 2, 1000, INT_MIN}) {
      EXPECT_EQ(bgrid_set_order(f.f, bad), BGRID_ERROR_INVALID_ARGUMENT) << "order " << bad;
      EXPECT_NE(std::string(bgrid_last_error(f.f)), "") << "order " << bad;
    }
    Arrays a(2, s.n, want.niac);
    ASSERT_EQ(find(f.f, s, 1, want.niac, a), BGRID_OK) << bgrid_last_error(f.f);
    ASSERT_EQ(a.niac, want.niac);
    EXPECT_EQ(a.count, want.countiac);
    if (first == BGRID_ORDER_CANONICAL) {
      expect_same_pairs(want, as_list(a, 2), "canonical order kept after bad orders");
    } else {
      // The any order's contract: the brute force's pairs, each once, with i < j.
      std::vector<std::pair<int, int>> got, expected;
      for (int k = 0; k < a.niac; ++k) {
        EXPECT_LT(a.pi[k], a.pj[k]);
        got.push_back({a.pi[k], a.pj[k]});
        expected.push_back({want.pair_i[k], want.pair_j[k]});
      }
      std::sort(got.begin(), got.end());
      EXPECT_TRUE(got == expected)
          << "any order kept after bad orders: not the brute force's pairs";
    }
  }
  // Back to canonical from any: sorted again.
  ASSERT_EQ(bgrid_set_order(f.f, BGRID_ORDER_CANONICAL), BGRID_OK);
  Arrays a(2, s.n, want.niac);
  ASSERT_EQ(find(f.f, s, 1, want.niac, a), BGRID_OK);
  EXPECT_TRUE(sorted_by_i_then_j(a));
  expect_same_pairs(want, as_list(a, 2), "canonical after any");
}

TEST(CApi, StatusCodesAndMessages) {
  Finder f;
  PointSet s = bgrid_test::random_box(2, 30, 1.0, 0.2, 7);
  Arrays a(2, s.n, 1000);
  EXPECT_EQ(find(f.f, s, 0, 1000, a), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(std::string(bgrid_last_error(f.f)), "skf = 0 is not 1, 2 or 3");
  EXPECT_EQ(find(f.f, s, 1, -5, a), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_find(f.f, 2, s.n, s.x.data(), 1, s.h.data(), 1, 1000, nullptr, a.pi.data(),
                       a.pj.data(), a.w.data(), a.dwdx.data(), a.count.data()),
            BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(std::string(bgrid_last_error(f.f)), "niac is NULL");
  s.x[2 * 16 + 1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(find(f.f, s, 1, 1000, a), BGRID_ERROR_NONFINITE_COORDINATE);
  EXPECT_EQ(std::string(bgrid_last_error(f.f)), "particle 17: x(2) is NaN");
  s.x[2 * 16 + 1] = 0.5;
  bgrid_test::per_particle_h(s);
  s.h[3] = -0.5;
  EXPECT_EQ(find(f.f, s, 1, 1000, a), BGRID_ERROR_INVALID_SMOOTHING_LENGTH);
  EXPECT_EQ(std::string(bgrid_last_error(f.f)), "particle 4: h = -0.5 is not positive");
  s.h[3] = 0.2;
  ASSERT_EQ(find(f.f, s, 1, 1000, a), BGRID_OK);
  const int needed = a.niac;
  ASSERT_GT(needed, 1);
  a.niac = -1;
  EXPECT_EQ(find(f.f, s, 1, needed - 1, a), BGRID_ERROR_CAPACITY_EXCEEDED);
  EXPECT_EQ(a.niac, needed);
  EXPECT_EQ(bgrid_required_pairs(f.f), needed);
  EXPECT_EQ(find(f.f, s, 1, needed, a), BGRID_OK);
  EXPECT_STREQ(bgrid_last_error(f.f), "");
}

TEST(CApi, NullFinderIsHandledEverywhere) {
  EXPECT_EQ(bgrid_create(nullptr), BGRID_ERROR_INVALID_ARGUMENT);
  bgrid_destroy(nullptr);
  const int div[1] = {2};
  EXPECT_EQ(bgrid_set_divisions(nullptr, 1, div), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_set_pairs_only(nullptr, 1), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_set_order(nullptr, BGRID_ORDER_ANY), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_set_threads(nullptr, 1), BGRID_ERROR_INVALID_ARGUMENT);
  int niac = 0;
  EXPECT_EQ(bgrid_find(nullptr, 1, 0, nullptr, 1, nullptr, 1, 0, &niac, nullptr, nullptr, nullptr,
                       nullptr, nullptr),
            BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(bgrid_last_error(nullptr)), "");
  int used[3];
  EXPECT_EQ(bgrid_divisions_used(nullptr, used), BGRID_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bgrid_memory_bytes(nullptr), 0.0);
  EXPECT_EQ(bgrid_required_pairs(nullptr), 0.0);
}

TEST(CApi, ThreadSettingKeepsTheResult) {
  Finder one, two;
  ASSERT_EQ(bgrid_set_threads(one.f, 1), BGRID_OK);
  ASSERT_EQ(bgrid_set_threads(two.f, 2), BGRID_OK);
  EXPECT_EQ(bgrid_set_threads(two.f, -2), BGRID_ERROR_INVALID_ARGUMENT);
  const PointSet s = bgrid_test::lattice(2, 230, 1.0, 1.0);
  Arrays a(2, s.n, 6 * s.n), b(2, s.n, 6 * s.n);
  ASSERT_EQ(find(one.f, s, 1, 6 * s.n, a), BGRID_OK);
  ASSERT_EQ(find(two.f, s, 1, 6 * s.n, b), BGRID_OK);
  expect_same_pairs(as_list(a, 2), as_list(b, 2), "1 vs 2 threads");
  EXPECT_GT(bgrid_memory_bytes(one.f), 0.0);
}

TEST(CApi, StatusNamesAreStable) {
  EXPECT_STREQ(bgrid_status_name(BGRID_OK), "ok");
  EXPECT_STREQ(bgrid_status_name(BGRID_ERROR_CAPACITY_EXCEEDED), "capacity exceeded");
  EXPECT_STREQ(bgrid_status_name(12345), "unknown status");
  EXPECT_STREQ(bgrid::status_name(bgrid::Status::kOutOfMemory), "out of memory");
}

TEST(CApi, CreateAndDestroyManyTimes) {
  for (int k = 0; k < 200; ++k) {
    Finder f;
    const PointSet s = bgrid_test::random_box(1, 50, 1.0, 0.05, k);
    Arrays a(1, s.n, 2000);
    ASSERT_EQ(find(f.f, s, 1 + k % 3, 2000, a), BGRID_OK);
  }
}

}  // namespace
