// Point sets and pair lists for the tests, and the checks that compare pair lists bit for bit.
#ifndef BGRID_TESTS_PAIR_LIST_HPP
#define BGRID_TESTS_PAIR_LIST_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "bgrid/pair_finder.hpp"

namespace bgrid_test {

/// Particles in the layout the finder takes: x(dim, n) column-major, h of length 1 or n.
struct PointSet {
  int dim = 0;
  int n = 0;
  std::vector<double> x;
  std::vector<double> h;
};

/// A legacy pair list held in vectors (only the first niac pairs).
struct PairListData {
  int niac = 0;
  std::vector<int> pair_i, pair_j, countiac;
  std::vector<double> w, dwdx;
};

/// n particles uniformly at random in [0, side]^dim, one h for all.
inline PointSet random_box(int dim, int n, double side, double h, unsigned seed) {
  PointSet s;
  s.dim = dim;
  s.n = n;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  s.x.resize(static_cast<std::size_t>(dim) * n);
  for (double& v : s.x) v = u(rng);
  s.h = {h};
  return s;
}

/// A lattice of cell centres (i + 1/2) * spacing, per_axis points per axis, numbered with the
/// first axis fastest; one h for all.
inline PointSet lattice(int dim, int per_axis, double spacing, double h) {
  PointSet s;
  s.dim = dim;
  int n = 1;
  for (int d = 0; d < dim; ++d) n *= per_axis;
  s.n = n;
  s.x.resize(static_cast<std::size_t>(dim) * n);
  for (int k = 0; k < n; ++k) {
    int rest = k;
    for (int d = 0; d < dim; ++d) {
      s.x[static_cast<std::size_t>(k) * dim + d] = (rest % per_axis + 0.5) * spacing;
      rest /= per_axis;
    }
  }
  s.h = {h};
  return s;
}

/// The same particles in a random index order (the positions, and the h of each, permuted).
inline PointSet shuffled(const PointSet& s, unsigned seed) {
  std::vector<int> perm(s.n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(seed));
  PointSet t = s;
  for (int k = 0; k < s.n; ++k) {
    for (int d = 0; d < s.dim; ++d) {
      t.x[static_cast<std::size_t>(k) * s.dim + d] =
          s.x[static_cast<std::size_t>(perm[k]) * s.dim + d];
    }
    if (s.h.size() > 1) t.h[k] = s.h[perm[k]];
  }
  return t;
}

/// Gives every particle its own h, uniform in [lo, hi] * the current one.
inline void vary_h(PointSet& s, double lo, double hi, unsigned seed) {
  const double h0 = s.h[0];
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  s.h.resize(s.n);
  for (double& v : s.h) v = h0 * u(rng);
}

/// Gives every particle the same h, in the per-particle (direct_find) form.
inline void per_particle_h(PointSet& s) {
  s.h.assign(s.n, s.h[0]);
}

/// Runs the finder on s with room for `capacity` pairs; expects success.
inline PairListData run_finder(bgrid::PairFinder& finder, const PointSet& s, int skf, int capacity,
                               bool with_kernel = true, bgrid::Status expect = bgrid::Status::kOk) {
  PairListData out;
  out.pair_i.assign(capacity, 0);
  out.pair_j.assign(capacity, 0);
  if (with_kernel) {
    out.w.assign(capacity, 0.0);
    out.dwdx.assign(static_cast<std::size_t>(capacity) * s.dim, 0.0);
  }
  out.countiac.assign(s.n, -1);
  bgrid::Particles p;
  p.dim = s.dim;
  p.n = s.n;
  p.x = s.x.data();
  p.nh = static_cast<int>(s.h.size());
  p.h = s.h.data();
  bgrid::PairList pl;
  pl.capacity = capacity;
  pl.pair_i = out.pair_i.data();
  pl.pair_j = out.pair_j.data();
  pl.w = with_kernel ? out.w.data() : nullptr;
  pl.dwdx = with_kernel ? out.dwdx.data() : nullptr;
  pl.countiac = out.countiac.data();
  const bgrid::Status st = finder.find(p, skf, pl);
  EXPECT_EQ(st, expect) << finder.last_error();
  out.niac = pl.niac;
  if (st == bgrid::Status::kOk) {
    out.pair_i.resize(out.niac);
    out.pair_j.resize(out.niac);
    if (with_kernel) {
      out.w.resize(out.niac);
      out.dwdx.resize(static_cast<std::size_t>(out.niac) * s.dim);
    }
  }
  return out;
}

/// A pair list of any order put into canonical order (by pair_i, then pair_j), each pair with its
/// own w and dwdx, so that expect_same_pairs can compare it with a canonical list. Pairs with
/// pair_i >= pair_j, or twice, stay as they are and fail that comparison.
inline PairListData sorted_into_canonical_order(const PairListData& any, int dim) {
  std::vector<int> order(any.niac);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return any.pair_i[a] != any.pair_i[b] ? any.pair_i[a] < any.pair_i[b]
                                          : any.pair_j[a] < any.pair_j[b];
  });
  PairListData out = any;
  for (int k = 0; k < any.niac; ++k) {
    out.pair_i[k] = any.pair_i[order[k]];
    out.pair_j[k] = any.pair_j[order[k]];
    if (!any.w.empty()) {
      out.w[k] = any.w[order[k]];
      for (int d = 0; d < dim; ++d) out.dwdx[k * dim + d] = any.dwdx[order[k] * dim + d];
    }
  }
  return out;
}

/// Bitwise equality of two doubles (so that -0 differs from +0 and NaNs compare by payload).
inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Expects two pair lists to be identical: pairs in the same order, countiac, and w/dwdx to the
/// bit (when both hold them). Reports the first difference only.
inline void expect_same_pairs(const PairListData& want, const PairListData& got,
                              const std::string& what) {
  ASSERT_EQ(want.niac, got.niac) << what;
  for (int k = 0; k < want.niac; ++k) {
    if (want.pair_i[k] != got.pair_i[k] || want.pair_j[k] != got.pair_j[k]) {
      ADD_FAILURE() << what << ": pair " << k + 1 << " is (" << got.pair_i[k] << ", "
                    << got.pair_j[k] << "), want (" << want.pair_i[k] << ", " << want.pair_j[k]
                    << ")";
      return;
    }
  }
  ASSERT_EQ(want.countiac, got.countiac) << what;
  if (want.w.empty() || got.w.empty()) return;
  for (int k = 0; k < want.niac; ++k) {
    if (!same_bits(want.w[k], got.w[k])) {
      ADD_FAILURE() << what << ": w of pair " << k + 1 << " is " << got.w[k] << ", want "
                    << want.w[k];
      return;
    }
  }
  for (std::size_t k = 0; k < want.dwdx.size(); ++k) {
    if (!same_bits(want.dwdx[k], got.dwdx[k])) {
      ADD_FAILURE() << what << ": dwdx entry " << k + 1 << " is " << got.dwdx[k] << ", want "
                    << want.dwdx[k];
      return;
    }
  }
}

}  // namespace bgrid_test

#endif  // BGRID_TESTS_PAIR_LIST_HPP
