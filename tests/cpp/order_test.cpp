// The any-order mode (PairFinder::Order::kAny) against its contract, never against a particular
// order: the pair set is the brute force's and the canonical run's, each pair once with
// pair_i < pair_j; each pair keeps the bits of w and of every dwdx component of the same pair in
// the canonical run; countiac is the same. The order itself may be anything and may change with
// the thread count. Covered: 1-, 2- and 3-D, one h and one h per particle, skf 1 to 3, 1 and 2
// threads, lattices in order and shuffled, jittered, clustered and coincident particles, 0 to
// 140,000 particles (past the sizes where the search runs in parallel, 20,000, and writes with
// streaming stores, 131,072), pairs-only mode, overflow of the caller's arrays (guard cells past
// the capacity), and switching the order back and forth on one finder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "bgrid/kernel.hpp"
#include "bgrid/pair_finder.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid::PairFinder;
using bgrid::Status;
using bgrid_test::PairListData;
using bgrid_test::PointSet;
using bgrid_test::shuffled;
using Order = PairFinder::Order;

constexpr int kSentinelIndex = -7;
constexpr double kSentinelValue = -7.25;

// The bits of a double, so that equal values compare by their representation (-0 differs from
// +0).
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// One find's output, over arrays of capacity + guard entries; the guard cells are filled with
// sentinels before the call and must keep them.
struct Result {
  Status status = Status::kInternalError;
  int niac = -1;
  int capacity = 0;
  std::vector<int> pi, pj, countiac;
  std::vector<double> w, dwdx;
};

struct Settings {
  Order order = Order::kCanonical;
  int threads = 1;
  bool pairs_only = false;
};

std::string name(Order order) {
  return order == Order::kAny ? "any order" : "canonical order";
}

Result run(PairFinder& finder, const PointSet& s, int skf, const Settings& set, int capacity,
           int guard = 0) {
  finder.set_order(set.order);
  EXPECT_EQ(finder.set_threads(set.threads), Status::kOk);
  finder.set_pairs_only(set.pairs_only);
  Result r;
  r.capacity = capacity;
  const std::size_t room = static_cast<std::size_t>(capacity) + guard;
  r.pi.assign(room, kSentinelIndex);
  r.pj.assign(room, kSentinelIndex);
  if (!set.pairs_only) {
    r.w.assign(room, kSentinelValue);
    r.dwdx.assign(room * s.dim, kSentinelValue);
  }
  r.countiac.assign(s.n, kSentinelIndex);
  bgrid::Particles p;
  p.dim = s.dim;
  p.n = s.n;
  p.x = s.x.empty() ? nullptr : s.x.data();
  p.nh = static_cast<int>(s.h.size());
  p.h = s.h.data();
  bgrid::PairList out;
  out.capacity = capacity;
  out.pair_i = room == 0 ? nullptr : r.pi.data();
  out.pair_j = room == 0 ? nullptr : r.pj.data();
  out.w = set.pairs_only || room == 0 ? nullptr : r.w.data();
  out.dwdx = set.pairs_only || room == 0 ? nullptr : r.dwdx.data();
  out.countiac = s.n == 0 ? nullptr : r.countiac.data();
  r.status = finder.find(p, skf, out);
  r.niac = out.niac;
  return r;
}

// The number of pairs, from a call with no room at all (which must overflow, unless there are
// no pairs).
int required_pairs(PairFinder& finder, const PointSet& s, int skf, const Settings& set) {
  const Result probe = run(finder, s, skf, set, 0);
  if (probe.status == Status::kOk) {
    EXPECT_EQ(probe.niac, 0);
    return 0;
  }
  EXPECT_EQ(probe.status, Status::kCapacityExceeded) << finder.last_error();
  EXPECT_EQ(finder.required_pairs(), probe.niac);
  return probe.niac;
}

std::int64_t key(const PointSet& s, int i, int j) {
  return static_cast<std::int64_t>(i - 1) * s.n + (j - 1);
}

// The guard cells past the capacity hold their sentinels.
void expect_guard_intact(const PointSet& s, const Result& r, const std::string& what) {
  for (std::size_t k = r.capacity; k < r.pi.size(); ++k) {
    if (r.pi[k] != kSentinelIndex || r.pj[k] != kSentinelIndex) {
      ADD_FAILURE() << what << ": pair entry " << k + 1 << " past the capacity " << r.capacity
                    << " was written";
      return;
    }
    if (!r.w.empty() && bits(r.w[k]) != bits(kSentinelValue)) {
      ADD_FAILURE() << what << ": w entry " << k + 1 << " past the capacity was written";
      return;
    }
  }
  for (std::size_t k = static_cast<std::size_t>(r.capacity) * s.dim; k < r.dwdx.size(); ++k) {
    if (bits(r.dwdx[k]) != bits(kSentinelValue)) {
      ADD_FAILURE() << what << ": dwdx entry " << k + 1 << " past the capacity was written";
      return;
    }
  }
}

// The canonical list is sorted by pair_i then pair_j, strictly (so it holds no pair twice),
// with 1 <= pair_i < pair_j <= n.
void expect_canonical(const PointSet& s, const Result& c, const std::string& what) {
  ASSERT_EQ(c.status, Status::kOk) << what;
  for (int k = 0; k < c.niac; ++k) {
    ASSERT_TRUE(c.pi[k] >= 1 && c.pi[k] < c.pj[k] && c.pj[k] <= s.n)
        << what << ": pair " << k + 1 << " is (" << c.pi[k] << ", " << c.pj[k] << ")";
    if (k > 0) {
      ASSERT_LT(key(s, c.pi[k - 1], c.pj[k - 1]), key(s, c.pi[k], c.pj[k]))
          << what << ": pairs " << k << " and " << k + 1 << " are not in canonical order";
    }
  }
}

// The contract of the any order: `any` holds exactly the pairs of the canonical list `c` (which
// expect_canonical has checked to be sorted), each once, with pair_i < pair_j, the same
// countiac and (when both have them) the same bits of w and dwdx for each pair. With equal
// counts and no pair twice, every canonical pair is there.
void expect_same_set(const PointSet& s, const Result& c, const Result& any,
                     const std::string& what) {
  ASSERT_EQ(any.status, Status::kOk) << what;
  ASSERT_EQ(any.niac, c.niac) << what;
  EXPECT_EQ(any.countiac, c.countiac) << what << ": countiac";
  for (int k = 0; k < any.niac; ++k) {
    ASSERT_TRUE(any.pi[k] >= 1 && any.pi[k] < any.pj[k] && any.pj[k] <= s.n)
        << what << ": pair " << k + 1 << " is (" << any.pi[k] << ", " << any.pj[k] << ")";
  }
  // Each pair is looked up in the canonical list, whose pairs of particle i are the sorted row
  // starting at row[i - 1]; a pair found twice or not at all breaks the contract.
  std::vector<int> row(s.n + 1, 0);
  for (int k = 0; k < c.niac; ++k) ++row[c.pi[k]];
  for (int i = 1; i <= s.n; ++i) row[i] += row[i - 1];
  std::vector<char> seen(c.niac, 0);
  const bool kernel = !c.w.empty() && !any.w.empty();
  for (int m = 0; m < any.niac; ++m) {
    const int i = any.pi[m], j = any.pj[m];
    const auto first = c.pj.begin() + row[i - 1], last = c.pj.begin() + row[i];
    const auto at = std::lower_bound(first, last, j);
    if (at == last || *at != j) {
      ADD_FAILURE() << what << ": pair (" << i << ", " << j << ") is not in the canonical list";
      return;
    }
    const int k = static_cast<int>(at - c.pj.begin());
    if (seen[k]) {
      ADD_FAILURE() << what << ": pair (" << i << ", " << j << ") is written twice";
      return;
    }
    seen[k] = 1;
    if (!kernel) continue;
    if (bits(any.w[m]) != bits(c.w[k])) {
      ADD_FAILURE() << what << ": w of pair (" << i << ", " << j << ") is " << any.w[m]
                    << ", the canonical run's " << c.w[k];
      return;
    }
    for (int d = 0; d < s.dim; ++d) {
      const double a = any.dwdx[static_cast<std::size_t>(m) * s.dim + d];
      const double b = c.dwdx[static_cast<std::size_t>(k) * s.dim + d];
      if (bits(a) != bits(b)) {
        ADD_FAILURE() << what << ": dwdx(" << d + 1 << ") of pair (" << i << ", " << j << ") is "
                      << a << ", the canonical run's " << b;
        return;
      }
    }
  }
}

// The canonical list against the brute force: the same pairs in the same order, countiac, and
// w and dwdx to the bit.
void expect_oracle(const PointSet& s, int skf, const Result& c, const std::string& what) {
  const PairListData want = bgrid_test::brute_force(s, skf);
  PairListData got;
  got.niac = c.niac;
  got.pair_i.assign(c.pi.begin(), c.pi.begin() + c.niac);
  got.pair_j.assign(c.pj.begin(), c.pj.begin() + c.niac);
  got.countiac = c.countiac;
  if (!c.w.empty()) {
    got.w.assign(c.w.begin(), c.w.begin() + c.niac);
    got.dwdx.assign(c.dwdx.begin(), c.dwdx.begin() + static_cast<std::ptrdiff_t>(c.niac) * s.dim);
  }
  bgrid_test::expect_same_pairs(want, got, what + ", canonical against the brute force");
}

// For large sets, the brute force for a sample of particles: every partner j of a sampled
// particle i by the O(N) scan of direct_find's test, the count, and w and dwdx of each such
// pair to the bit, against the canonical list.
void expect_sampled_oracle(const PointSet& s, int skf, const Result& c, int samples,
                           const std::string& what) {
  ASSERT_EQ(c.status, Status::kOk);
  std::mt19937 rng(97);
  std::uniform_int_distribution<int> pick(0, s.n - 1);
  std::vector<int> sampled(s.n, -1);
  std::vector<int> chosen;
  for (int k = 0; k < samples; ++k) {
    const int i = pick(rng);
    if (sampled[i] < 0) {
      sampled[i] = static_cast<int>(chosen.size());
      chosen.push_back(i);
    }
  }
  // The canonical list's pairs of each sampled particle, as (partner, pair index).
  std::vector<std::vector<std::pair<int, int>>> found(chosen.size());
  for (int k = 0; k < c.niac; ++k) {
    const int i = c.pi[k] - 1, j = c.pj[k] - 1;
    if (sampled[i] >= 0) found[sampled[i]].push_back({j, k});
    if (sampled[j] >= 0) found[sampled[j]].push_back({i, k});
  }
  const int scale_k = skf == 1 ? 2 : 3;
  const bool one_h = s.h.size() == 1;
  for (std::size_t q = 0; q < chosen.size(); ++q) {
    const int p = chosen[q];
    std::sort(found[q].begin(), found[q].end());
    std::size_t next = 0;
    for (int o = 0; o < s.n; ++o) {
      if (o == p) continue;
      const int i = std::min(p, o), j = std::max(p, o);
      double dx[3] = {0.0, 0.0, 0.0};
      double r2 = 0.0;
      for (int d = 0; d < s.dim; ++d) {
        dx[d] = s.x[static_cast<std::size_t>(i) * s.dim + d] -
                s.x[static_cast<std::size_t>(j) * s.dim + d];
        r2 = r2 + dx[d] * dx[d];
      }
      const double hbar = one_h ? s.h[0] : (s.h[i] + s.h[j]) / 2;
      if (!(std::sqrt(r2) < scale_k * hbar)) continue;
      if (next >= found[q].size() || found[q][next].first != o) {
        ADD_FAILURE() << what << ": the brute force pairs particle " << p + 1 << " with " << o + 1
                      << ", the finder does not";
        return;
      }
      if (!c.w.empty()) {
        double w, dwdx[3];
        bgrid::kernel(s.dim, skf, std::sqrt(r2), dx, hbar, &w, dwdx);
        const int k = found[q][next].second;
        bool same = bits(w) == bits(c.w[k]);
        for (int d = 0; d < s.dim; ++d) {
          same = same && bits(dwdx[d]) == bits(c.dwdx[static_cast<std::size_t>(k) * s.dim + d]);
        }
        if (!same) {
          ADD_FAILURE() << what << ": w or dwdx of pair (" << i + 1 << ", " << j + 1
                        << ") differ from the brute force's";
          return;
        }
      }
      ++next;
    }
    if (next != found[q].size()) {
      ADD_FAILURE() << what << ": the finder pairs particle " << p + 1 << " with "
                    << found[q][next].first + 1 << ", the brute force does not";
      return;
    }
    EXPECT_EQ(c.countiac[p], static_cast<int>(next)) << what << ": countiac of " << p + 1;
  }
}

// ---- Point sets -------------------------------------------------------------------------------

// A lattice of spacing 1/8 (a power of two, so that many pairs sit exactly at the cutoff, where
// the strict test decides) and h = spacing.
PointSet lattice_set(int dim, int per_axis) {
  return bgrid_test::lattice(dim, per_axis, 0.125, 0.125);
}

// Every coordinate moved by up to +-fraction of the spacing.
PointSet jittered(PointSet s, double spacing, double fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-fraction * spacing, fraction * spacing);
  for (double& v : s.x) v += u(rng);
  return s;
}

// Eight Gaussian clusters in the unit box, and one particle in fifty far out in a box 10 wide:
// dense cells next to empty ones.
PointSet clustered(int dim, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), far(-5.0, 5.0);
  const double sigma = 0.02;
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> centres(8 * dim);
  for (double& v : centres) v = u(rng);
  PointSet s;
  s.dim = dim;
  s.n = n;
  s.x.resize(static_cast<std::size_t>(dim) * n);
  for (int k = 0; k < n; ++k) {
    const bool outlier = k % 50 == 49;
    for (int d = 0; d < dim; ++d) {
      s.x[static_cast<std::size_t>(k) * dim + d] =
          outlier ? far(rng) : centres[(k % 8) * dim + d] + g(rng);
    }
  }
  s.h = {2.0 * sigma * std::pow(8.0 / n, 1.0 / dim)};
  return s;
}

// A lattice in which every fourth particle sits on the previous one and every tenth on the
// one before that too: pairs at r = 0, and groups of three at one point.
PointSet coincident(int dim, int per_axis) {
  PointSet s = lattice_set(dim, per_axis);
  for (int k = 1; k < s.n; ++k) {
    if (k % 4 == 1 || k % 10 == 2) {
      for (int d = 0; d < dim; ++d) {
        s.x[static_cast<std::size_t>(k) * dim + d] = s.x[static_cast<std::size_t>(k - 1) * dim + d];
      }
    }
  }
  return s;
}

// Per-particle h (the direct_find form), from 0.7 to 1.3 times the one h.
PointSet with_h_each(PointSet s, unsigned seed) {
  bgrid_test::vary_h(s, 0.7, 1.3, seed);
  return s;
}

// ---- The cases ----------------------------------------------------------------------------------

// One set, one kernel: the canonical run against the brute force (all of it, or a sample for
// large sets), the canonical run on 2 threads and in pairs-only mode equal to that on 1, and the
// any order on 1 and 2 threads, with kernel values and in pairs-only mode, against the canonical
// run.
void check_set(const PointSet& s, int skf, const std::string& what, int oracle_samples = 0) {
  SCOPED_TRACE(what + ", skf " + std::to_string(skf) + ", n " + std::to_string(s.n) + ", nh " +
               std::to_string(s.h.size()));
  PairFinder finder;
  const int capacity = required_pairs(finder, s, skf, {Order::kAny, 2, true});
  const Result c1 = run(finder, s, skf, {Order::kCanonical, 1, false}, capacity);
  expect_canonical(s, c1, "canonical, 1 thread");
  if (oracle_samples == 0) {
    expect_oracle(s, skf, c1, "1 thread");
  } else {
    expect_sampled_oracle(s, skf, c1, oracle_samples, "1 thread");
  }
  const Result c2 = run(finder, s, skf, {Order::kCanonical, 2, false}, capacity);
  expect_canonical(s, c2, "canonical, 2 threads");
  EXPECT_TRUE(c2.pi == c1.pi && c2.pj == c1.pj && c2.countiac == c1.countiac)
      << "the canonical list on 2 threads differs from that on 1";
  for (int threads : {1, 2}) {
    const std::string t = ", " + std::to_string(threads) + " thread(s)";
    const Result p = run(finder, s, skf, {Order::kCanonical, threads, true}, capacity);
    EXPECT_TRUE(p.niac == c1.niac && p.pi == c1.pi && p.pj == c1.pj && p.countiac == c1.countiac)
        << "the canonical list in pairs-only mode differs from that with kernel values" << t;
    expect_same_set(s, c1, run(finder, s, skf, {Order::kAny, threads, false}, capacity),
                    "any order" + t);
    expect_same_set(s, c1, run(finder, s, skf, {Order::kAny, threads, true}, capacity),
                    "any order, pairs only" + t);
  }
}

TEST(Order, NoParticlesOneParticleAndTwo) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (Order order : {Order::kCanonical, Order::kAny}) {
      for (bool pairs_only : {false, true}) {
        SCOPED_TRACE("dim " + std::to_string(dim) + ", " + name(order) +
                     (pairs_only ? ", pairs only" : ""));
        PairFinder finder;
        PointSet s;
        s.dim = dim;
        s.h = {0.1};
        Result r = run(finder, s, 1, {order, 2, pairs_only}, 0);
        EXPECT_EQ(r.status, Status::kOk) << finder.last_error();
        EXPECT_EQ(r.niac, 0);

        s.n = 1;
        s.x.assign(dim, 0.5);
        r = run(finder, s, 1, {order, 2, pairs_only}, 4, 4);
        EXPECT_EQ(r.status, Status::kOk) << finder.last_error();
        EXPECT_EQ(r.niac, 0);
        EXPECT_EQ(r.countiac, std::vector<int>{0});

        // Two particles 0.15 apart: in range of 2h = 0.2 with h = 0.1, out of it with h = 0.07.
        s.n = 2;
        s.x.assign(2 * dim, 0.5);
        s.x[dim] = 0.65;
        const Result c = run(finder, s, 1, {Order::kCanonical, 1, false}, 1);
        expect_oracle(s, 1, c, "two particles");
        r = run(finder, s, 1, {order, 2, pairs_only}, 1, 4);
        expect_same_set(s, c, r, "two particles in range");
        expect_guard_intact(s, r, "two particles in range");
        EXPECT_EQ(r.countiac, (std::vector<int>{1, 1}));
        s.h = {0.07};
        r = run(finder, s, 1, {order, 2, pairs_only}, 1, 4);
        EXPECT_EQ(r.status, Status::kOk);
        EXPECT_EQ(r.niac, 0);
        EXPECT_EQ(r.countiac, (std::vector<int>{0, 0}));
        expect_guard_intact(s, r, "two particles out of range");
      }
    }
  }
}

// Every dimension, kernel and h form on small sets of every kind, against the full brute force.
TEST(Order, SmallSetsAgainstBruteForce) {
  const int per_axis[4] = {0, 600, 30, 10};
  for (int dim = 1; dim <= 3; ++dim) {
    const PointSet lat = lattice_set(dim, per_axis[dim]);
    const std::vector<std::pair<std::string, PointSet>> sets = {
        {"lattice", lat},
        {"shuffled lattice", shuffled(lat, 3 + dim)},
        {"jittered lattice", shuffled(jittered(lat, 0.125, 0.3, 5 + dim), 7 + dim)},
        {"clustered", clustered(dim, 1000, 11 + dim)},
        {"coincident", coincident(dim, per_axis[dim])},
    };
    for (const auto& [what, set] : sets) {
      for (int skf = 1; skf <= 3; ++skf) {
        check_set(set, skf, "dim " + std::to_string(dim) + ", " + what);
        check_set(with_h_each(set, 13 * dim + skf), skf,
                  "dim " + std::to_string(dim) + ", " + what + ", h per particle");
      }
    }
  }
}

// Past the size where the search runs in parallel (20,000 particles) and where the pair list
// is written with streaming stores (131,072), in each dimension, against a sampled brute force.
TEST(Order, Large1DJitteredShuffledLattice) {
  // 140,000 particles, one h per particle.
  check_set(with_h_each(shuffled(jittered(lattice_set(1, 140000), 0.125, 0.3, 21), 22), 23), 1,
            "1-D jittered shuffled lattice", 200);
}

// Particles numbered in increasing x (1-D): the run grid's sort leaves them in place, and the
// canonical order comes from its search in cell order (pair_finder.cpp). Against the bounding
// grid's search in the caller's order (explicit divisions), bit for bit in every array, on 1, 2
// and 3 threads, one h and h per particle, with coincident particles; and against the oracle.
TEST(Order, Sorted1DCanonicalMatchesTheBoundingGrid) {
  for (const int n : {900, 60000}) {
    for (const bool each : {false, true}) {
      PointSet s = jittered(lattice_set(1, n), 0.125, 0.45, 31);
      for (int k = 3; k < n; k += 7) s.x[k] = s.x[k - 1];  // coincident neighbours
      std::sort(s.x.begin(), s.x.end());
      if (each) s = with_h_each(s, 32);
      const std::string what = "n " + std::to_string(n) + (each ? ", h per particle" : ", one h");
      SCOPED_TRACE(what);
      for (const int skf : {1, 3}) {
        PairFinder grid;
        const int divisions[1] = {n / 8};
        ASSERT_EQ(grid.set_divisions(1, divisions), Status::kOk);
        const int capacity = required_pairs(grid, s, skf, {Order::kCanonical, 1, false});
        const Result want = run(grid, s, skf, {Order::kCanonical, 1, false}, capacity, 3);
        expect_canonical(s, want, "bounding grid");
        if (n < 1000) expect_oracle(s, skf, want, "bounding grid");
        PairFinder runs;
        for (const int threads : {1, 2, 3}) {
          for (const bool pairs_only : {false, true}) {
            const Result got =
                run(runs, s, skf, {Order::kCanonical, threads, pairs_only}, capacity, 3);
            const std::string t = ", skf " + std::to_string(skf) + ", " + std::to_string(threads) +
                                  " thread(s)" + (pairs_only ? ", pairs only" : "");
            ASSERT_EQ(got.status, Status::kOk) << t;
            EXPECT_EQ(got.niac, want.niac) << t;
            EXPECT_TRUE(got.pi == want.pi && got.pj == want.pj) << "the pairs differ" << t;
            EXPECT_EQ(got.countiac, want.countiac) << t;
            if (!pairs_only) {
              EXPECT_TRUE(std::equal(got.w.begin(), got.w.end(), want.w.begin(),
                                     [](double a, double b) { return bits(a) == bits(b); }))
                  << "w differs" << t;
              EXPECT_TRUE(std::equal(got.dwdx.begin(), got.dwdx.end(), want.dwdx.begin(),
                                     [](double a, double b) { return bits(a) == bits(b); }))
                  << "dwdx differs" << t;
            }
            expect_guard_intact(s, got, "run grid" + t);
          }
        }
      }
    }
  }
}

TEST(Order, Large2DJitteredShuffledLattice) {
  // 374^2 = 139,876 particles, one h.
  check_set(shuffled(jittered(lattice_set(2, 374), 0.125, 0.25, 24), 25), 1,
            "2-D jittered shuffled lattice", 200);
}

TEST(Order, Large2DClustered) {
  // 30,000 particles, h per particle, the quintic kernel.
  check_set(with_h_each(clustered(2, 30000, 26), 27), 3, "2-D clustered", 200);
}

TEST(Order, Large3DShuffledCoincidentLattice) {
  // 30^3 = 27,000 particles, h = 0.6 of the spacing: the six nearest neighbours and the
  // coincident particles.
  PointSet s = shuffled(coincident(3, 30), 28);
  s.h = {0.6 * 0.125};
  check_set(s, 1, "3-D shuffled coincident lattice", 200);
}

TEST(Order, Large3DJitteredLattice) {
  // 29^3 = 24,389 particles, the Gaussian kernel.
  check_set(jittered(lattice_set(3, 29), 0.125, 0.2, 29), 2, "3-D jittered lattice", 200);
}

// A 1-D set that misleads the estimates of the any-order search's slots (output_slots.hpp): 128
// stretches of 1024 particles, one for each block of the parallel search, each a sparse part
// (3h apart, no pairs) and a dense part (0.26h apart, 7 partners ahead). The estimate of a
// block comes from its first sixteenth. With the sparse part first the slots are far too small
// and nearly every pair is searched again; with a short dense part first they are far too large,
// and the holes are closed with the entries from the end (given the room; with an exact
// capacity the last thread's slot starts at its end, and all its pairs are searched again).
PointSet misleading_set(bool sparse_first) {
  PointSet s;
  s.dim = 1;
  s.h = {1.0};
  const int sparse = sparse_first ? 64 : 960;
  double x = 0.0;
  for (int block = 0; block < 128; ++block) {
    for (int part = 0; part < 2; ++part) {
      const bool dense = (part == 0) != sparse_first;
      const int count = dense ? 1024 - sparse : sparse;
      for (int k = 0; k < count; ++k) {
        s.x.push_back(x);
        x += dense ? 0.26 : 3.0;
      }
      x += 3.0 - (dense ? 0.26 : 3.0);
    }
  }
  s.n = static_cast<int>(s.x.size());
  return s;
}

TEST(Order, AnyOrderWhenTheSlotEstimatesMislead) {
  for (bool sparse_first : {true, false}) {
    const std::string what = sparse_first ? "sparse parts first" : "short dense parts first";
    const PointSet s = misleading_set(sparse_first);
    ASSERT_EQ(s.n, 131072);
    check_set(s, 1, what, 200);
    PairFinder finder;
    const Result c = run(finder, s, 1, {Order::kCanonical, 1, false},
                         required_pairs(finder, s, 1, {Order::kCanonical, 1, false}));
    ASSERT_GT(c.niac, 10000);
    for (bool pairs_only : {false, true}) {
      for (int room : {c.niac, 20 * c.niac}) {
        const std::string label = what + (pairs_only ? ", pairs only" : "") + ", capacity " +
                                  std::to_string(room) + " for " + std::to_string(c.niac);
        const Result r = run(finder, s, 1, {Order::kAny, 2, pairs_only}, room, 64);
        expect_same_set(s, c, r, label);
        expect_guard_intact(s, r, label);
      }
    }
  }
}

// More pairs than the capacity, in either order: the status, niac = the required count, nothing
// written past the capacity (guard cells), with kernel values and pairs only, on 1 and 2
// threads, small and large (past the parallel and streaming thresholds, on 2 threads); then a
// retry with room for every pair meets the contract. The sets are shuffled, so the canonical
// order comes from the any-order search and its rows (canonical_rows.hpp).
TEST(Order, CapacityOverflowInEitherOrder) {
  struct Case {
    std::string what;
    PointSet s;
    std::vector<int> threads;
  };
  const std::vector<Case> cases = {
      {"2-D shuffled lattice", shuffled(lattice_set(2, 30), 31), {1, 2}},
      {"3-D clustered", with_h_each(clustered(3, 2000, 32), 33), {1, 2}},
      {"2-D large shuffled lattice",
       shuffled(jittered(lattice_set(2, 374), 0.125, 0.25, 34), 35),
       {2}},
  };
  constexpr int kGuard = 1000;
  for (const auto& [what, s, thread_counts] : cases) {
    PairFinder finder;
    const Result c = run(finder, s, 1, {Order::kCanonical, 1, false},
                         required_pairs(finder, s, 1, {Order::kCanonical, 1, false}));
    expect_canonical(s, c, what + ", canonical");
    ASSERT_GT(c.niac, 10);
    for (Order order : {Order::kAny, Order::kCanonical}) {
      for (int threads : thread_counts) {
        for (bool pairs_only : {false, true}) {
          const std::string setting = what + ", " + name(order) + ", " + std::to_string(threads) +
                                      " thread(s)" + (pairs_only ? ", pairs only" : "");
          for (int capacity : {0, 1, c.niac / 2, c.niac - 1}) {
            const std::string label = setting + ", capacity " + std::to_string(capacity) + " of " +
                                      std::to_string(c.niac);
            const Result r = run(finder, s, 1, {order, threads, pairs_only}, capacity, kGuard);
            EXPECT_EQ(r.status, Status::kCapacityExceeded) << label;
            EXPECT_EQ(r.niac, c.niac) << label;
            EXPECT_EQ(finder.required_pairs(), c.niac) << label;
            expect_guard_intact(s, r, label);
          }
          const Result r = run(finder, s, 1, {order, threads, pairs_only}, c.niac, kGuard);
          const std::string label = setting + ": retry after the overflow";
          if (order == Order::kCanonical) {
            // The first niac entries (the rest are the guard).
            ASSERT_EQ(r.status, Status::kOk) << label;
            EXPECT_TRUE(std::equal(c.pi.begin(), c.pi.end(), r.pi.begin()) &&
                        std::equal(c.pj.begin(), c.pj.end(), r.pj.begin()) &&
                        r.countiac == c.countiac)
                << label << ": not the canonical list";
          } else {
            expect_same_set(s, c, r, label);
          }
          expect_guard_intact(s, r, label);
        }
      }
    }
  }
}

// Capacity 0 with no arrays at all: the overflow is reported and nothing is touched.
TEST(Order, ZeroCapacityWithoutArrays) {
  const PointSet s = shuffled(lattice_set(2, 20), 41);
  PairFinder finder;
  const Result r = run(finder, s, 1, {Order::kAny, 2, false}, 0);
  EXPECT_EQ(r.status, Status::kCapacityExceeded);
  EXPECT_GT(r.niac, 0);
}

// One finder, the order switched back and forth: each canonical run is the first one entry for
// entry, each any-order run meets the contract.
TEST(Order, SwitchingBackAndForthOnOneFinder) {
  for (int dim = 1; dim <= 3; ++dim) {
    const PointSet s = with_h_each(shuffled(jittered(lattice_set(dim, dim == 1   ? 3000
                                                                      : dim == 2 ? 60
                                                                                 : 15),
                                                     0.125, 0.3, 51),
                                            52),
                                   53);
    PairFinder finder;
    const int capacity = required_pairs(finder, s, 1, {Order::kCanonical, 1, false});
    const Result first = run(finder, s, 1, {Order::kCanonical, 1, false}, capacity);
    expect_oracle(s, 1, first, "the first canonical run");
    const Order sequence[] = {Order::kAny,       Order::kCanonical, Order::kAny, Order::kAny,
                              Order::kCanonical, Order::kCanonical, Order::kAny};
    int step = 0;
    for (Order order : sequence) {
      for (int threads : {2, 1}) {
        const std::string label = "dim " + std::to_string(dim) + ", step " +
                                  std::to_string(++step) + ", " + name(order) + ", " +
                                  std::to_string(threads) + " thread(s)";
        const Result r = run(finder, s, 1, {order, threads, false}, capacity);
        if (order == Order::kCanonical) {
          ASSERT_EQ(r.status, Status::kOk) << label;
          EXPECT_TRUE(r.pi == first.pi && r.pj == first.pj && r.countiac == first.countiac)
              << label << ": not the first canonical list";
          bool same_bits = true;
          for (std::size_t k = 0; k < r.w.size(); ++k)
            same_bits &= bits(r.w[k]) == bits(first.w[k]);
          for (std::size_t k = 0; k < r.dwdx.size(); ++k) {
            same_bits &= bits(r.dwdx[k]) == bits(first.dwdx[k]);
          }
          EXPECT_TRUE(same_bits) << label << ": w or dwdx differ from the first canonical run";
        } else {
          expect_same_set(s, first, r, label);
        }
      }
    }
  }
}

}  // namespace
