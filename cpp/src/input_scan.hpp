// One pass over the caller's coordinates (or smoothing lengths): bounds and validity, four
// values at a time with vector extensions.
#ifndef BGRID_SRC_INPUT_SCAN_HPP
#define BGRID_SRC_INPUT_SCAN_HPP

#include <cmath>
#include <cstdint>
#include <cstring>

#include "simd_isa.hpp"
#include "simd_vectors.hpp"

namespace bgrid::detail {

/// The lanes of v that are finite, decided on the bits: arithmetic on +-Inf (Inf - Inf) or a
/// comparison with NaN would raise "invalid", which traps under -ffpe-trap.
/// (Out-parameter: vectors are not returned by value, see simd_vectors.hpp.)
inline void finite_lanes(const VecD& v, VecM& finite) {
  VecM bits;
  std::memcpy(&bits, &v, sizeof bits);
  const std::int64_t exponent = 0x7ff0000000000000;
  finite = (bits & exponent) != exponent;
}

/// Bounds of x(Dim, j) for j in [j0, j1): lo and hi per axis. Returns false if any of the
/// coordinates is NaN or infinite (the bounds are then meaningless). In 1-D, `increasing` tells
/// whether x[j - 1] <= x[j] for every j in [max(j0, 1), j1) (elsewhere it is false): whether
/// the particles are numbered in increasing x, which the canonical order's fastest 1-D path
/// needs (pair_finder.cpp), found in the same pass.
template <int Dim>
inline bool scan_coordinate_bounds(const double* x, std::int64_t j0, std::int64_t j1, double* lo,
                                   double* hi, bool& increasing) {
  // The first finite value of each axis seeds its bounds (any will do if some are not finite).
  for (int d = 0; d < Dim; ++d) {
    lo[d] = hi[d] = 0.0;
    for (std::int64_t j = j0; j < j1; ++j) {
      if (std::isfinite(x[j * Dim + d])) {
        lo[d] = hi[d] = x[j * Dim + d];
        break;
      }
    }
  }
  // Dim vectors of kLanes values cover kLanes particles; lane l of vector k holds axis
  // (k * kLanes + l) % Dim, the same in every block.
  VecD vlo[Dim], vhi[Dim];
  for (int k = 0; k < Dim; ++k) {
    for (int l = 0; l < kLanes; ++l) vlo[k][l] = vhi[k][l] = lo[(k * kLanes + l) % Dim];
  }
  VecM finite = VecM{} == 0;  // all lanes true
  VecM rising = VecM{} == 0;
  // 1-D: the value before the next one, x[j0 - 1] first (it is the caller's), a finite stand-in
  // where it is not finite, so that no NaN reaches a comparison (the scan fails then anyway).
  [[maybe_unused]] double last = Dim == 1 && j0 > 0 ? x[j0 - 1] : lo[0];
  if (!std::isfinite(last)) last = lo[0];
  const double* p = x + j0 * Dim;
  const double* end = x + j1 * Dim;
  for (; p + Dim * kLanes <= end; p += Dim * kLanes) {
    for (int k = 0; k < Dim; ++k) {
      VecD v;
      std::memcpy(&v, p + k * kLanes, sizeof v);
      VecM ok;
      finite_lanes(v, ok);
      finite &= ok;
      v = ok ? v : vlo[k];
      vlo[k] = v < vlo[k] ? v : vlo[k];
      vhi[k] = v > vhi[k] ? v : vhi[k];
      if constexpr (Dim == 1) {
        // Each value against the one before it, from the values already made finite above.
        VecD before;
        before[0] = last;
        for (int l = 1; l < kLanes; ++l) before[l] = v[l - 1];
        rising &= before <= v;
        last = v[kLanes - 1];
      }
    }
  }
  bool ok = true;
  increasing = Dim == 1;
  for (int l = 0; l < kLanes; ++l) {
    ok = ok && finite[l] != 0;
    increasing = increasing && rising[l] != 0;
  }
  for (int k = 0; k < Dim; ++k) {
    for (int l = 0; l < kLanes; ++l) {
      const int d = (k * kLanes + l) % Dim;
      lo[d] = vlo[k][l] < lo[d] ? vlo[k][l] : lo[d];
      hi[d] = vhi[k][l] > hi[d] ? vhi[k][l] : hi[d];
    }
  }
  for (std::int64_t e = p - x; e < j1 * Dim; ++e) {
    const double v = x[e];
    const int d = static_cast<int>(e % Dim);
    if (!std::isfinite(v)) {
      ok = false;
      continue;
    }
    lo[d] = v < lo[d] ? v : lo[d];
    hi[d] = v > hi[d] ? v : hi[d];
    if constexpr (Dim == 1) {
      increasing = increasing && last <= v;
      last = v;
    }
  }
  return ok;
}

/// The largest of h[j0, j1), whether all are finite and > 0, and whether all equal h0. (hmax is
/// meaningful only when they are valid.)
inline void scan_smoothing_lengths(const double* h, std::int64_t j0, std::int64_t j1, double h0,
                                   double& hmax, bool& valid, bool& equal) {
  VecD vmax{};
  VecM good = VecM{} == 0, same = VecM{} == 0;
  std::int64_t j = j0;
  for (; j + kLanes <= j1; j += kLanes) {
    VecD v;
    std::memcpy(&v, h + j, sizeof v);
    VecM ok;
    finite_lanes(v, ok);
    v = ok ? v : VecD{};  // a NaN must not reach a comparison; 0 is invalid anyway
    good &= ok & (v > 0.0);
    same &= v == h0;
    vmax = v > vmax ? v : vmax;
  }
  hmax = 0.0;
  valid = equal = true;
  for (int l = 0; l < kLanes; ++l) {
    valid = valid && good[l] != 0;
    equal = equal && same[l] != 0;
    hmax = vmax[l] > hmax ? vmax[l] : hmax;
  }
  for (; j < j1; ++j) {
    const double v = h[j];
    if (!std::isfinite(v)) {
      valid = false;
      continue;
    }
    valid = valid && v > 0.0;
    equal = equal && v == h0;
    hmax = v > hmax ? v : hmax;
  }
}

// Entry points per instruction set (see simd_isa.hpp): the four-lane vectors need at least
// AVX to stay in registers.
template <int Dim>
BGRID_FLATTEN bool coordinate_bounds_generic(const double* x, std::int64_t j0, std::int64_t j1,
                                             double* lo, double* hi, bool& increasing) {
  return scan_coordinate_bounds<Dim>(x, j0, j1, lo, hi, increasing);
}
BGRID_FLATTEN inline void smoothing_lengths_generic(const double* h, std::int64_t j0,
                                                    std::int64_t j1, double h0, double& hmax,
                                                    bool& valid, bool& equal) {
  scan_smoothing_lengths(h, j0, j1, h0, hmax, valid, equal);
}
#if BGRID_X86_SIMD
template <int Dim>
BGRID_FLATTEN BGRID_TARGET_AVX2 bool coordinate_bounds_avx2(const double* x, std::int64_t j0,
                                                            std::int64_t j1, double* lo, double* hi,
                                                            bool& increasing) {
  return scan_coordinate_bounds<Dim>(x, j0, j1, lo, hi, increasing);
}
BGRID_FLATTEN BGRID_TARGET_AVX2 inline void smoothing_lengths_avx2(const double* h, std::int64_t j0,
                                                                   std::int64_t j1, double h0,
                                                                   double& hmax, bool& valid,
                                                                   bool& equal) {
  scan_smoothing_lengths(h, j0, j1, h0, hmax, valid, equal);
}
#endif

/// scan_coordinate_bounds with the instruction set `isa`.
template <int Dim>
bool coordinate_bounds(Isa isa, const double* x, std::int64_t j0, std::int64_t j1, double* lo,
                       double* hi, bool& increasing) {
#if BGRID_X86_SIMD
  if (isa != Isa::kGeneric) return coordinate_bounds_avx2<Dim>(x, j0, j1, lo, hi, increasing);
#endif
  (void)isa;
  return coordinate_bounds_generic<Dim>(x, j0, j1, lo, hi, increasing);
}

/// scan_smoothing_lengths with the instruction set `isa`.
inline void smoothing_lengths(Isa isa, const double* h, std::int64_t j0, std::int64_t j1, double h0,
                              double& hmax, bool& valid, bool& equal) {
#if BGRID_X86_SIMD
  if (isa != Isa::kGeneric) return smoothing_lengths_avx2(h, j0, j1, h0, hmax, valid, equal);
#endif
  (void)isa;
  smoothing_lengths_generic(h, j0, j1, h0, hmax, valid, equal);
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_INPUT_SCAN_HPP
