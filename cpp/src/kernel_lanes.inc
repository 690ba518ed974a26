// The Liu kernels for groups of L pairs (see kernel_batch.hpp, which includes this file once for
// the baseline and AVX2 searches and once, compiled for AVX-512, for the AVX-512 search).
// No include guard on purpose.

/// The KernelFactors of L h at once (variable-h pairs), as LiuKernel::factors computes them.
template <int Dim, KernelType Kind, int L>
struct VecFactors {
  using V = typename Lanes<L>::D;
  V h, h2, factor, f6, f6x3;
  explicit VecFactors(const V& hv) : h(hv), h2(hv * hv) {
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
    const V zero{};
    h = zero + f.h;
    h2 = zero + f.h2;
    factor = zero + f.factor;
    f6 = zero + f.f6;
    f6x3 = zero + f.f6x3;
  }
};

// m ? a : b lane by lane (a macro, so that no function returns a vector).
#define SELECT(m, a, b) ((m) ? (a) : (b))

/**
 * W and dW/dx_i of L pairs: dx[d] and r2 per lane, f the factors of their h. Mirrors
 * LiuKernel::value and LiuKernel::gradient operation for operation.
 */
template <int Dim, KernelType Kind, int L>
inline void kernel_lanes(const typename Lanes<L>::D* dx, const typename Lanes<L>::D& r2,
                         const VecFactors<Dim, Kind, L>& f, typename Lanes<L>::D& w,
                         typename Lanes<L>::D* g) {
  using V = typename Lanes<L>::D;
  using M = typename Lanes<L>::M;
  const V zero{}, one = zero + 1.0;
  V r;
  for (int l = 0; l < L; ++l) r[l] = std::sqrt(r2[l]);
  const V q = r / f.h;
  if constexpr (Kind == KernelType::kCubicSpline) {
    const M b1 = (q >= 0.0) & (q <= 1.0);
    const M b2 = (q > 1.0) & (q <= 2.0);
    const V qq = q * q;
    const V w1 = ((kernel_constants::kTwoThirds - qq) + (q * qq) * 0.5) * f.factor;
    const V t = 2.0 - q;
    const V tt = t * t;
    const V w2 = f.f6 * (t * tt);
    const V num = SELECT(b1, (q * 1.5 - 2.0) * f.factor, -(f.f6x3 * tt));
    const V c = num / SELECT(b1, f.h2, f.h);
    w = SELECT(b1, w1, SELECT(b2, w2, zero));
    const M none = ~(b1 | b2);
    // dx/r only where the Fortran divides (r > 0 there): another lane's r may be 0.
    const V r_safe = SELECT(b2, r, one);
    for (int d = 0; d < Dim; ++d) {
      const V dx_r = dx[d] / r_safe;
      g[d] = SELECT(none, zero, c * SELECT(b1, dx[d], dx_r));
    }
  } else if constexpr (Kind == KernelType::kGaussian) {
    const M b = (q >= 0.0) & (q <= 3.0);
    V e;
    for (int l = 0; l < L; ++l) e[l] = std::exp(-(q[l] * q[l]));
    w = SELECT(b, e * f.factor, zero);
    for (int d = 0; d < Dim; ++d) g[d] = SELECT(b, w * (-(((dx[d] * 2.0) / f.h) / f.h)), zero);
  } else {
    const M b1 = (q >= 0.0) & (q <= 1.0);
    const M b2 = (q > 1.0) & (q <= 2.0);
    const M b3 = (q > 2.0) & (q <= 3.0);
    const V a = 3.0 - q, b = 2.0 - q, e = 1.0 - q;
    const V a2 = a * a, bb = b * b, e2 = e * e;
    const V a5 = a2 * (a * a2), b5 = bb * (b * bb), e5 = e2 * (e * e2);
    const V a4 = a2 * a2, b4 = bb * bb;
    const V w1 = ((a5 - b5 * 6.0) + e5 * 15.0) * f.factor;
    const V w2 = (a5 - b5 * 6.0) * f.factor;
    const V w3 = a5 * f.factor;
    const V poly = (q * 120.0 - 120.0) - (q * q) * 50.0;
    const V num =
        SELECT(b1, poly, SELECT(b2, (b4 * 30.0 - a4 * 5.0) * f.factor, (-(a4 * 5.0)) * f.factor));
    const V c = num / SELECT(b1, f.h2, f.h);
    w = SELECT(b1, w1, SELECT(b2, w2, SELECT(b3, w3, zero)));
    const M outer = b2 | b3;
    const M none = ~(b1 | outer);
    // As in LiuKernel::gradient: operands are selected, so that only the operations of each
    // lane's own branch run (dx/r where r > 0; the inner factor as a multiplication by 1, which
    // is exact, in the outer branches).
    const V r_safe = SELECT(outer, r, one);
    const V inner_factor = SELECT(b1, f.factor, one);
    for (int d = 0; d < Dim; ++d) {
      const V dx_r = dx[d] / r_safe;
      g[d] = SELECT(none, zero, (c * SELECT(b1, dx[d], dx_r)) * inner_factor);
    }
  }
}

// Lanes of a and b (numbered 0..L-1 and L..2L-1) picked into one vector.
#if defined(__clang__)
#define BGRID_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define BGRID_SHUFFLE(a, b, ...) __builtin_shuffle(a, b, M{__VA_ARGS__})
#endif

/// Stores the gradients g[d] of L pairs as dwdx(d, pair): out[l*Dim + d] = g[d][l].
template <int Dim, int L>
inline void store_gradients(const typename Lanes<L>::D* g, double* out) {
  using V = typename Lanes<L>::D;
  using M = typename Lanes<L>::M;
  if constexpr (Dim == 1) {
    std::memcpy(out, &g[0], sizeof(V));
  } else if constexpr (Dim == 2 && L == 4) {
    const V lo = BGRID_SHUFFLE(g[0], g[1], 0, 4, 1, 5);
    const V hi = BGRID_SHUFFLE(g[0], g[1], 2, 6, 3, 7);
    std::memcpy(out, &lo, sizeof lo);
    std::memcpy(out + L, &hi, sizeof hi);
  } else if constexpr (Dim == 2 && L == 8) {
    const V lo = BGRID_SHUFFLE(g[0], g[1], 0, 8, 1, 9, 2, 10, 3, 11);
    const V hi = BGRID_SHUFFLE(g[0], g[1], 4, 12, 5, 13, 6, 14, 7, 15);
    std::memcpy(out, &lo, sizeof lo);
    std::memcpy(out + L, &hi, sizeof hi);
  } else if constexpr (Dim == 3 && L == 8) {
    // [a0 b0 c0 a1 b1 c1 a2 b2] [c2 a3 b3 c3 a4 b4 c4 a5] [b5 c5 a6 b6 c6 a7 b7 c7]
    const V t0 = BGRID_SHUFFLE(g[0], g[1], 0, 8, 0, 1, 9, 0, 2, 10);
    const V t1 = BGRID_SHUFFLE(g[0], g[1], 0, 3, 11, 0, 4, 12, 0, 5);
    const V t2 = BGRID_SHUFFLE(g[0], g[1], 13, 0, 6, 14, 0, 7, 15, 0);
    const V o0 = BGRID_SHUFFLE(t0, g[2], 0, 1, 8, 3, 4, 9, 6, 7);
    const V o1 = BGRID_SHUFFLE(t1, g[2], 10, 1, 2, 11, 4, 5, 12, 7);
    const V o2 = BGRID_SHUFFLE(t2, g[2], 0, 13, 2, 3, 14, 5, 6, 15);
    std::memcpy(out, &o0, sizeof o0);
    std::memcpy(out + L, &o1, sizeof o1);
    std::memcpy(out + 2 * L, &o2, sizeof o2);
  } else if constexpr (Dim == 3 && L == 4) {
    // [a0 b0 c0 a1] [b1 c1 a2 b2] [c2 a3 b3 c3] from a = g[0], b = g[1], c = g[2].
    const V t0 = BGRID_SHUFFLE(g[0], g[1], 0, 4, 0, 1);
    const V t1 = BGRID_SHUFFLE(g[0], g[1], 5, 0, 2, 6);
    const V t2 = BGRID_SHUFFLE(g[0], g[1], 0, 3, 7, 0);
    const V o0 = BGRID_SHUFFLE(t0, g[2], 0, 1, 4, 3);
    const V o1 = BGRID_SHUFFLE(t1, g[2], 0, 5, 2, 3);
    const V o2 = BGRID_SHUFFLE(t2, g[2], 6, 1, 2, 7);
    std::memcpy(out, &o0, sizeof o0);
    std::memcpy(out + L, &o1, sizeof o1);
    std::memcpy(out + 2 * L, &o2, sizeof o2);
  } else {
    for (int l = 0; l < L; ++l)
      for (int d = 0; d < Dim; ++d) out[l * Dim + d] = g[d][l];
  }
}

/**
 * The kernels of the L pairs at position e of SoA arrays: dx[d][e..], r2[e..] and (variable h)
 * hbar[e..] in, w[e..] and dwdx[(e..)*Dim + d] out, with whole-vector loads and stores (the
 * arrays have room for them; lanes past the real pairs must hold copies of a real pair, so that
 * they raise no floating-point exception of their own).
 */
template <int Dim, KernelType Kind, bool kUniform, int L>
inline void kernel_group(const double* const* dx, const double* r2, const double* hbar,
                         const VecFactors<Dim, Kind, L>& uniform, double* w, double* dwdx) {
  using V = typename Lanes<L>::D;
  V vdx[Dim], vr2, vw, vg[Dim];
  for (int d = 0; d < Dim; ++d) std::memcpy(&vdx[d], dx[d], sizeof(V));
  std::memcpy(&vr2, r2, sizeof(V));
  if constexpr (kUniform) {
    (void)hbar;
    kernel_lanes<Dim, Kind, L>(vdx, vr2, uniform, vw, vg);
  } else {
    V vh;
    std::memcpy(&vh, hbar, sizeof(V));
    kernel_lanes<Dim, Kind, L>(vdx, vr2, VecFactors<Dim, Kind, L>(vh), vw, vg);
  }
  std::memcpy(w, &vw, sizeof vw);
  store_gradients<Dim, L>(vg, dwdx);
}
