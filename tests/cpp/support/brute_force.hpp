// The oracle: the legacy direct_find (and link_list) pair contract, followed literally in O(N^2).
#ifndef BGRID_TESTS_BRUTE_FORCE_HPP
#define BGRID_TESTS_BRUTE_FORCE_HPP

#include <cmath>
#include <vector>

#include "bgrid/kernel.hpp"
#include "pair_list.hpp"

namespace bgrid_test {

/**
 * For i = 1..n-1, j = i+1..n: dx(d) = x(d,i) - x(d,j); r2 = 0; r2 = r2 + dx(d)*dx(d);
 * hbar = (h(i)+h(j))/2 (or the one h); accept when sqrt(r2) < scale_k*hbar; then count both,
 * r = sqrt(r2) and kernel(r, dx, hbar, w, dwdx). Exactly the Fortran, built without FMA.
 */
inline PairListData brute_force(int dim, int n, const double* x, int nh, const double* h, int skf,
                                bool with_kernel = true) {
  PairListData out;
  out.countiac.assign(n, 0);
  const int scale_k = skf == 1 ? 2 : 3;
  for (int i = 0; i < n - 1; ++i) {
    for (int j = i + 1; j < n; ++j) {
      double dx[3] = {0.0, 0.0, 0.0};
      double r2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        dx[d] = x[i * dim + d] - x[j * dim + d];
        r2 = r2 + dx[d] * dx[d];
      }
      const double hbar = nh == 1 ? h[0] : (h[i] + h[j]) / 2;
      if (std::sqrt(r2) < scale_k * hbar) {
        out.pair_i.push_back(i + 1);
        out.pair_j.push_back(j + 1);
        ++out.countiac[i];
        ++out.countiac[j];
        if (with_kernel) {
          const double r = std::sqrt(r2);
          double w, dwdx[3];
          bgrid::kernel(dim, skf, r, dx, hbar, &w, dwdx);
          out.w.push_back(w);
          for (int d = 0; d < dim; ++d) out.dwdx.push_back(dwdx[d]);
        }
      }
    }
  }
  out.niac = static_cast<int>(out.pair_i.size());
  return out;
}

inline PairListData brute_force(const PointSet& s, int skf, bool with_kernel = true) {
  return brute_force(s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data(), skf,
                     with_kernel);
}

}  // namespace bgrid_test

#endif  // BGRID_TESTS_BRUTE_FORCE_HPP
