// The Liu kernels for a batch of pairs, four at a time with explicit SIMD (GCC/Clang vector
// extensions), bit-identical to LiuKernel::evaluate for every pair.
//
// Every lane performs exactly the operations of the scalar code in kernel.hpp, in the same
// order; vector division and square root are correctly rounded like their scalar forms, and the
// library is built with -ffp-contract=off, so nothing is fused. Branches become selects between
// values that are all computed, which changes no lane's result.
#ifndef BGRID_SRC_KERNEL_BATCH_HPP
#define BGRID_SRC_KERNEL_BATCH_HPP

#include <cmath>
#include <cstdint>
#include <cstring>

#include "bgrid/kernel.hpp"

namespace bgrid::detail {

constexpr int kLanes = 4;
typedef double VecD __attribute__((vector_size(kLanes * sizeof(double))));
typedef std::int64_t VecM __attribute__((vector_size(kLanes * sizeof(double))));

// Vectors are passed by reference only: by value they would change the ABI between the
// instruction sets the functions are compiled for (everything here is inlined anyway).

/// The KernelFactors of four h at once (variable-h pairs), as LiuKernel::factors computes them.
template <int Dim, KernelType Kind>
struct VecFactors {
  VecD h, h2, factor, f6, f6x3;
  explicit VecFactors(const VecD& hv) : h(hv), h2(hv * hv) {
    using namespace kernel_constants;
    if constexpr (Kind == KernelType::kCubicSpline) {
      if constexpr (Dim == 1) factor = 1.0 / hv;
      if constexpr (Dim == 2) factor = 15.0 / ((hv * (7.0 * kPi)) * hv);
      if constexpr (Dim == 3) factor = 3.0 / (((hv * (2.0 * kPi)) * hv) * hv);
    } else if constexpr (Kind == KernelType::kGaussian) {
      if constexpr (Dim == 1) factor = 1.0 / (hv * kPiPow05);
      if constexpr (Dim == 2) factor = 1.0 / ((hv * hv) * kPi);
      if constexpr (Dim == 3) factor = 1.0 / (((hv * hv) * hv) * kPiPow15);
    } else {
      if constexpr (Dim == 1) factor = 1.0 / (hv * 120.0);
      if constexpr (Dim == 2) factor = 7.0 / ((hv * (478.0 * kPi)) * hv);
      if constexpr (Dim == 3) factor = 1.0 / (((hv * (120.0 * kPi)) * hv) * hv);
    }
    f6 = factor / 6.0;
    f6x3 = f6 * 3.0;
  }
  explicit VecFactors(const KernelFactors& f) {
    const VecD zero{};
    h = zero + f.h;
    h2 = zero + f.h2;
    factor = zero + f.factor;
    f6 = zero + f.f6;
    f6x3 = zero + f.f6x3;
  }
};

/**
 * W and dW/dx_i of kLanes pairs: dx[d] and r2 per lane, f the factors of their h. Mirrors
 * LiuKernel::value and LiuKernel::gradient operation for operation.
 */
// m ? a : b lane by lane (a macro, so that no function returns a vector).
#define SELECT(m, a, b) ((m) ? (a) : (b))

// Lanes of a and b (numbered 0-3 and 4-7) picked into one vector.
#if defined(__clang__)
#define BGRID_SHUFFLE(a, b, i0, i1, i2, i3) __builtin_shufflevector(a, b, i0, i1, i2, i3)
#else
#define BGRID_SHUFFLE(a, b, i0, i1, i2, i3) __builtin_shuffle(a, b, VecM{i0, i1, i2, i3})
#endif

template <int Dim, KernelType Kind>
inline void kernel_lanes(const VecD* dx, const VecD& r2, const VecFactors<Dim, Kind>& f, VecD& w,
                         VecD* g) {
  const VecD zero{}, one = zero + 1.0;
  VecD r;
  for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(r2[l]);
  const VecD q = r / f.h;
  if constexpr (Kind == KernelType::kCubicSpline) {
    const VecM b1 = (q >= 0.0) & (q <= 1.0);
    const VecM b2 = (q > 1.0) & (q <= 2.0);
    const VecD qq = q * q;
    const VecD w1 = ((kernel_constants::kTwoThirds - qq) + (q * qq) * 0.5) * f.factor;
    const VecD t = 2.0 - q;
    const VecD tt = t * t;
    const VecD w2 = f.f6 * (t * tt);
    const VecD num = SELECT(b1, (q * 1.5 - 2.0) * f.factor, -(f.f6x3 * tt));
    const VecD c = num / SELECT(b1, f.h2, f.h);
    w = SELECT(b1, w1, SELECT(b2, w2, zero));
    const VecM none = ~(b1 | b2);
    // dx/r only where the Fortran divides (r > 0 there): another lane's r may be 0.
    const VecD r_safe = SELECT(b2, r, one);
    for (int d = 0; d < Dim; ++d) {
      const VecD dx_r = dx[d] / r_safe;
      g[d] = SELECT(none, zero, c * SELECT(b1, dx[d], dx_r));
    }
  } else if constexpr (Kind == KernelType::kGaussian) {
    const VecM b = (q >= 0.0) & (q <= 3.0);
    VecD e;
    for (int l = 0; l < kLanes; ++l) e[l] = std::exp(-(q[l] * q[l]));
    w = SELECT(b, e * f.factor, zero);
    for (int d = 0; d < Dim; ++d) g[d] = SELECT(b, w * (-(((dx[d] * 2.0) / f.h) / f.h)), zero);
  } else {
    const VecM b1 = (q >= 0.0) & (q <= 1.0);
    const VecM b2 = (q > 1.0) & (q <= 2.0);
    const VecM b3 = (q > 2.0) & (q <= 3.0);
    const VecD a = 3.0 - q, b = 2.0 - q, e = 1.0 - q;
    const VecD a2 = a * a, bb = b * b, e2 = e * e;
    const VecD a5 = a2 * (a * a2), b5 = bb * (b * bb), e5 = e2 * (e * e2);
    const VecD a4 = a2 * a2, b4 = bb * bb;
    const VecD w1 = ((a5 - b5 * 6.0) + e5 * 15.0) * f.factor;
    const VecD w2 = (a5 - b5 * 6.0) * f.factor;
    const VecD w3 = a5 * f.factor;
    const VecD poly = (q * 120.0 - 120.0) - (q * q) * 50.0;
    const VecD num =
        SELECT(b1, poly, SELECT(b2, (b4 * 30.0 - a4 * 5.0) * f.factor, (-(a4 * 5.0)) * f.factor));
    const VecD c = num / SELECT(b1, f.h2, f.h);
    w = SELECT(b1, w1, SELECT(b2, w2, SELECT(b3, w3, zero)));
    const VecM outer = b2 | b3;
    const VecM none = ~(b1 | outer);
    // As in LiuKernel::gradient: operands are selected, so that only the operations of each
    // lane's own branch run (dx/r where r > 0; the inner factor as a multiplication by 1, which
    // is exact, in the outer branches).
    const VecD r_safe = SELECT(outer, r, one);
    const VecD inner_factor = SELECT(b1, f.factor, one);
    for (int d = 0; d < Dim; ++d) {
      const VecD dx_r = dx[d] / r_safe;
      g[d] = SELECT(none, zero, (c * SELECT(b1, dx[d], dx_r)) * inner_factor);
    }
  }
}

/**
 * The kernels of m pairs: dx[d][e], r2[e] and (variable h) hbar[e] in, w[e] and
 * dwdx[e*Dim + d] out. The input arrays must have room for m rounded up to kLanes; the lanes
 * past m repeat the last pair and their results are dropped. (A repeated pair performs only
 * operations that a real pair performs, so it cannot raise a floating-point exception of its own;
 * made-up values could, e.g. q = 1/h overflowing q*q for a tiny h.)
 */
template <int Dim, KernelType Kind, bool kUniform, int kCapacity>
inline void kernel_batch(int m, double (&dx)[Dim][kCapacity], double (&r2)[kCapacity], double* hbar,
                         const KernelFactors& uniform, double* w, double* dwdx) {
  static_assert(kCapacity % kLanes == 0);
  for (int e = m; e < ((m + kLanes - 1) / kLanes) * kLanes; ++e) {
    for (int d = 0; d < Dim; ++d) dx[d][e] = dx[d][m - 1];
    r2[e] = r2[m - 1];
    if constexpr (!kUniform) hbar[e] = hbar[m - 1];
  }
  const VecFactors<Dim, Kind> fu(uniform);
  for (int e = 0; e < m; e += kLanes) {
    VecD vdx[Dim], vr2, vw, vg[Dim];
    for (int d = 0; d < Dim; ++d) std::memcpy(&vdx[d], &dx[d][e], sizeof(VecD));
    std::memcpy(&vr2, &r2[e], sizeof(VecD));
    if constexpr (kUniform) {
      kernel_lanes<Dim, Kind>(vdx, vr2, fu, vw, vg);
    } else {
      VecD vh;
      std::memcpy(&vh, &hbar[e], sizeof(VecD));
      kernel_lanes<Dim, Kind>(vdx, vr2, VecFactors<Dim, Kind>(vh), vw, vg);
    }
    if (m - e >= kLanes) {
      // A full group: whole-vector stores (dwdx interleaved as dwdx(d, pair)).
      std::memcpy(w + e, &vw, sizeof vw);
      if constexpr (Dim == 1) {
        std::memcpy(dwdx + e, &vg[0], sizeof(VecD));
      } else if constexpr (Dim == 2) {
        const VecD lo = BGRID_SHUFFLE(vg[0], vg[1], 0, 4, 1, 5);
        const VecD hi = BGRID_SHUFFLE(vg[0], vg[1], 2, 6, 3, 7);
        std::memcpy(dwdx + 2 * e, &lo, sizeof lo);
        std::memcpy(dwdx + 2 * e + kLanes, &hi, sizeof hi);
      } else {
        for (int l = 0; l < kLanes; ++l)
          for (int d = 0; d < Dim; ++d) dwdx[(e + l) * Dim + d] = vg[d][l];
      }
    } else {
      for (int l = 0; l < m - e; ++l) {
        w[e + l] = vw[l];
        for (int d = 0; d < Dim; ++d) dwdx[(e + l) * Dim + d] = vg[d][l];
      }
    }
  }
}

}  // namespace bgrid::detail

#undef SELECT
#undef BGRID_SHUFFLE

#endif  // BGRID_SRC_KERNEL_BATCH_HPP
