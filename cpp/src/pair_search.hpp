// The hot loop: for each particle i, test the candidates after i in the outer list of its inner
// cell, and write the accepted pairs with their kernel values in canonical order.
#ifndef BGRID_SRC_PAIR_SEARCH_HPP
#define BGRID_SRC_PAIR_SEARCH_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "bgrid/kernel.hpp"

namespace bgrid::detail {

/// What the search reads: the particles and the grid.
struct SearchInput {
  const double* x = nullptr;  // x(dim, n)
  const double* h = nullptr;  // per-particle h (variable-h searches only)
  double h0 = 0.0;            // the one h (uniform-h searches only)
  double scale = 0.0;         // scale_k
  double threshold = 0.0;     // uniform h: accept r2 < threshold (= sqrt(r2) < scale*h0)
  const std::int32_t* inner = nullptr;
  const std::int32_t* pos = nullptr;
  const std::int64_t* start = nullptr;
  const std::int32_t* outer = nullptr;
};

/// Where the search writes: the caller's pair list.
struct SearchOutput {
  std::int64_t capacity = 0;
  int* pair_i = nullptr;
  int* pair_j = nullptr;
  double* w = nullptr;
  double* dwdx = nullptr;
};

/// Pairs per batch: accepted candidates are gathered and their kernels evaluated together, in a
/// loop without branches that the compiler vectorises.
constexpr int kBatch = 256;

/**
 * The pair search of one dimension and kernel, for a uniform h (the link_list form, or a
 * per-particle h whose values are all equal) or a per-pair mean h, with or without kernel values.
 */
template <int Dim, KernelType Kind, bool kUniform, bool kKernel>
struct PairSearch {
  using Kernel = LiuKernel<Dim, Kind>;

  // The exact legacy test for one candidate; also yields dx, r2 and, for variable h, hbar.
  static inline bool accept(const SearchInput& in, const double* xi, double hi, std::int32_t j,
                            double* dx, double& r2, double& hbar) {
    const double* xj = in.x + static_cast<std::int64_t>(j) * Dim;
    dx[0] = xi[0] - xj[0];
    r2 = dx[0] * dx[0];
    if constexpr (Dim >= 2) {
      dx[1] = xi[1] - xj[1];
      r2 = r2 + dx[1] * dx[1];
    }
    if constexpr (Dim >= 3) {
      dx[2] = xi[2] - xj[2];
      r2 = r2 + dx[2] * dx[2];
    }
    if constexpr (kUniform) {
      (void)hi;
      (void)hbar;
      return r2 < in.threshold;
    } else {
      hbar = (hi + in.h[j]) * 0.5;
      return std::sqrt(r2) < in.scale * hbar;
    }
  }

  /**
   * Writes the pairs of particles [i0, i1) from position k0 of the output, never past its
   * capacity, and adds them to countiac when it is not null. Returns the number of pairs found
   * (also those that did not fit).
   */
  static std::int64_t fill(const SearchInput& in, std::int64_t i0, std::int64_t i1, std::int64_t k0,
                           const SearchOutput& out, int* countiac) {
    alignas(64) std::int32_t bi[kBatch];
    alignas(64) std::int32_t bj[kBatch];
    alignas(64) double bdx[Dim][kBatch];
    alignas(64) double br2[kBatch];
    alignas(64) double bh[kUniform ? 1 : kBatch];
    KernelFactors uniform_factors{};
    if constexpr (kUniform && kKernel) uniform_factors = Kernel::factors(in.h0);

    std::int64_t k = k0;
    int m = 0;
    auto flush = [&]() {
      const std::int64_t room = std::max<std::int64_t>(0, out.capacity - k);
      const int mw = static_cast<int>(std::min<std::int64_t>(m, room));
      int* pi = out.pair_i + k;
      int* pj = out.pair_j + k;
      for (int e = 0; e < mw; ++e) {
        pi[e] = bi[e] + 1;
        pj[e] = bj[e] + 1;
      }
      if constexpr (kKernel) {
        double* w = out.w + k;
        double* dwdx = out.dwdx + k * Dim;
        for (int e = 0; e < mw; ++e) {
          const double r = std::sqrt(br2[e]);
          KernelFactors f;
          if constexpr (kUniform) {
            f = uniform_factors;
          } else {
            f = Kernel::factors(bh[e]);
          }
          double we, c;
          int form;
          Kernel::value(r, f, we, c, form);
          w[e] = we;
          for (int d = 0; d < Dim; ++d)
            dwdx[e * Dim + d] = Kernel::gradient(c, form, bdx[d][e], r, f);
        }
      }
      if (countiac != nullptr) {
        for (int e = 0; e < m; ++e) {
          ++countiac[bi[e]];
          ++countiac[bj[e]];
        }
      }
      k += m;
      m = 0;
    };

    for (std::int64_t i = i0; i < i1; ++i) {
      double xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = in.x[i * Dim + d];
      const double hi = kUniform ? 0.0 : in.h[i];
      const std::int32_t cell = in.inner[i];
      std::int64_t p = in.start[cell] + in.pos[i] + 1;
      const std::int64_t end = in.start[cell + 1];
      while (p < end) {
        const std::int64_t stop = std::min<std::int64_t>(end, p + (kBatch - m));
        for (; p < stop; ++p) {
          const std::int32_t j = in.outer[p];
          double dx[Dim], r2, hbar;
          const bool ok = accept(in, xi, hi, j, dx, r2, hbar);
          // Store unconditionally and advance only on acceptance: no unpredictable branch.
          bi[m] = static_cast<std::int32_t>(i);
          bj[m] = j;
          for (int d = 0; d < Dim; ++d) bdx[d][m] = dx[d];
          br2[m] = r2;
          if constexpr (!kUniform) bh[m] = hbar;
          m += ok ? 1 : 0;
        }
        if (m == kBatch) flush();
      }
    }
    flush();
    return k - k0;
  }

  /**
   * Counts the pairs of particles [i0, i1) without writing them, adding each pair to
   * counts[i] and counts[j] (a countiac, or a thread's private part of it).
   */
  static std::int64_t count(const SearchInput& in, std::int64_t i0, std::int64_t i1, int* counts) {
    std::int64_t total = 0;
    for (std::int64_t i = i0; i < i1; ++i) {
      double xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = in.x[i * Dim + d];
      const double hi = kUniform ? 0.0 : in.h[i];
      const std::int32_t cell = in.inner[i];
      const std::int64_t end = in.start[cell + 1];
      int row = 0;
      for (std::int64_t p = in.start[cell] + in.pos[i] + 1; p < end; ++p) {
        const std::int32_t j = in.outer[p];
        double dx[Dim], r2, hbar;
        const int ok = accept(in, xi, hi, j, dx, r2, hbar) ? 1 : 0;
        counts[j] += ok;
        row += ok;
      }
      counts[i] += row;
      total += row;
    }
    return total;
  }
};

}  // namespace bgrid::detail

#endif  // BGRID_SRC_PAIR_SEARCH_HPP
