/**
 * @file kernel.hpp
 * @brief The Liu & Liu smoothing kernels, bit-identical to the legacy Fortran `kernel` routine.
 *
 * Three kernels, selected by the legacy switch `skf`, in 1, 2 and 3 dimensions:
 *
 * | skf | kernel                                   | support (scale_k) |
 * |-----|------------------------------------------|-------------------|
 * | 1   | cubic spline (Monaghan & Lattanzio 1985)  | 2h                |
 * | 2   | Gaussian (Gingold & Monaghan 1981)        | 3h                |
 * | 3   | quintic spline (Morris 1997), as coded    | 3h                |
 *
 * With q = r/h, the routine returns W(r, h) and its gradient with respect to x_i, where
 * dx = x_i - x_j and r = |dx|. For bit identity with the Fortran code compiled by gfortran with
 * optimisation and `-ffp-contract=off`, every value here is computed with the same operations in
 * the same order:
 *
 * - the constants are the default-REAL (single precision) literals of the Fortran source, promoted
 *   to double: pi = 3.1415927410125732, 2./3. = 0.6666666865348816;
 * - constant subexpressions are the ones gfortran folds at compile time (7*pi, 478*pi, 120*pi,
 *   2*pi, and pi**(dim/2.) correctly rounded);
 * - integer powers follow gfortran's expansion: x**2 = x*x, x**3 = x*(x*x), x**4 = (x*x)*(x*x),
 *   x**5 = (x*x)*(x*(x*x));
 * - divisions stay divisions wherever the Fortran divides; only divisions by 2 become
 *   multiplications by 0.5, which is exact.
 *
 * The quintic gradient for q <= 1 is the polynomial the original codes use (-120 + 120q - 50q^2),
 * not the derivative of the quintic W; see the legacy specification. No branch reachable with
 * r = 0 divides by r, so kernel(0, ...) is finite and, like the Fortran, raises no
 * floating-point exception. For q outside the support (and for a NaN q)
 * W and the gradient are 0.
 */
#ifndef BGRID_KERNEL_HPP
#define BGRID_KERNEL_HPP

#include <cmath>

namespace bgrid {

/// The kernel switch of the legacy codes (`skf` in param.inc).
enum class KernelType : int {
  kCubicSpline = 1,   ///< skf = 1, support 2h
  kGaussian = 2,      ///< skf = 2, support 3h
  kQuinticSpline = 3  ///< skf = 3, support 3h
};

/// The support radius in units of h (the legacy integer `scale_k`): 2 for skf = 1, 3 otherwise.
constexpr int support_scale(KernelType k) {
  return k == KernelType::kCubicSpline ? 2 : 3;
}

namespace kernel_constants {
/// pi as the legacy param.inc stores it: the single-precision literal 3.14159265358979323846.
constexpr double kPi = 0x1.921fb6p+1;  // 3.1415927410125732
/// 2./3. folded in single precision.
constexpr double kTwoThirds = 0x1.555556p-1;  // 0.6666666865348816
/// pi**0.5 and pi**1.5 as gfortran folds them: correctly rounded powers of kPi.
constexpr double kPiPow05 = 0x1.c5bf89853a94dp+0;  // 1.7724538755670267
constexpr double kPiPow15 = 0x1.645f7d5d84724p+2;  // 5.5683282292609739
}  // namespace kernel_constants

/**
 * @brief The per-h constants of one kernel: everything that depends on h but not on r.
 *
 * For a uniform h the pair finder computes them once per call; for a per-pair mean h once per
 * pair. Each member is rounded exactly as the Fortran computes the same subexpression.
 */
struct KernelFactors {
  double h;       ///< the smoothing length h
  double h2;      ///< h*h (the Fortran's hsml**2)
  double factor;  ///< the normalisation alpha_d(h)
  double f6;      ///< factor/6 (cubic outer branch: factor * 1.e0/6.e0 = (factor*1)/6)
  double f6x3;    ///< (factor/6)*3 (cubic outer gradient)
};

/**
 * @brief The Liu kernel for one dimension and kernel type, as inline functions.
 *
 * `Dim` is 1, 2 or 3. The member functions are the building blocks of the pair finder's hot loop
 * and of the runtime-dispatched `kernel()`.
 */
template <int Dim, KernelType Kind>
struct LiuKernel {
  static_assert(Dim >= 1 && Dim <= 3, "dimension must be 1, 2 or 3");
  static constexpr int kDim = Dim;
  static constexpr KernelType kKind = Kind;
  /// scale_k: pairs are accepted for r < kScale * h.
  static constexpr int kScale = support_scale(Kind);

  /// The constants of this kernel for smoothing length h.
  static KernelFactors factors(double h) {
    using namespace kernel_constants;
    KernelFactors f;
    f.h = h;
    f.h2 = h * h;
    if constexpr (Kind == KernelType::kCubicSpline) {
      if constexpr (Dim == 1) f.factor = 1.0 / h;
      if constexpr (Dim == 2) f.factor = 15.0 / ((h * (7.0 * kPi)) * h);
      if constexpr (Dim == 3) f.factor = 3.0 / (((h * (2.0 * kPi)) * h) * h);
    } else if constexpr (Kind == KernelType::kGaussian) {
      if constexpr (Dim == 1) f.factor = 1.0 / (h * kPiPow05);
      if constexpr (Dim == 2) f.factor = 1.0 / ((h * h) * kPi);
      if constexpr (Dim == 3) f.factor = 1.0 / (((h * h) * h) * kPiPow15);
    } else {
      if constexpr (Dim == 1) f.factor = 1.0 / (h * 120.0);
      if constexpr (Dim == 2) f.factor = 7.0 / ((h * (478.0 * kPi)) * h);
      if constexpr (Dim == 3) f.factor = 1.0 / (((h * (120.0 * kPi)) * h) * h);
    }
    f.f6 = f.factor / 6.0;
    f.f6x3 = f.f6 * 3.0;
    return f;
  }

  /**
   * @brief Which form the gradient takes for a given q (see gradient()).
   *
   * kZero outside the support (and for a NaN q), where the Fortran leaves its 0.e0; kInner where
   * the gradient is c * dx (q <= 1 for the splines; the whole support of the Gaussian); kOuter
   * where it is c * (dx / r).
   */
  enum Form : int { kZero = 0, kInner = 1, kOuter = 2 };

  /**
   * @brief W and the scalar from which the gradient follows, for distance r.
   *
   * Written without branches (except the Gaussian's exp), so that a loop over pairs vectorises;
   * each lane still rounds exactly like the scalar Fortran. Where the branches of the Fortran
   * divide different numerators by different denominators, the numerator and denominator are
   * selected first and divided once: the quotient of the selected operands is the same correctly
   * rounded number.
   *
   * @param r     distance |x_i - x_j|
   * @param f     the constants for the h in use
   * @param w     [out] W(r, h)
   * @param c     [out] the gradient coefficient (see gradient())
   * @param form  [out] the form of the gradient
   */
  static inline void value(double r, const KernelFactors& f, double& w, double& c, int& form) {
    const double q = r / f.h;
    if constexpr (Kind == KernelType::kCubicSpline) {
      const bool b1 = (q >= 0.0) & (q <= 1.0);
      const bool b2 = (q > 1.0) & (q <= 2.0);
      const double qq = q * q;
      const double w1 = ((kernel_constants::kTwoThirds - qq) + (q * qq) * 0.5) * f.factor;
      const double t = 2.0 - q;
      const double tt = t * t;
      const double w2 = f.f6 * (t * tt);
      // Inner: ((q*1.5 - 2)*factor)/h**2. Outer: -(((f6*3)*t**2)/h * (dx/r)); the negation is
      // exact, so it moves onto the numerator.
      const double num = b1 ? (q * 1.5 - 2.0) * f.factor : -(f.f6x3 * tt);
      c = num / (b1 ? f.h2 : f.h);
      w = b1 ? w1 : (b2 ? w2 : 0.0);
      form = b1 ? kInner : (b2 ? kOuter : kZero);
    } else if constexpr (Kind == KernelType::kGaussian) {
      const bool b = (q >= 0.0) & (q <= 3.0);
      const double e = std::exp(-(q * q));
      w = b ? e * f.factor : 0.0;
      c = w;  // dwdx(d) = w * (-(((dx(d)*2)/h)/h)): no common factor beyond w
      form = b ? kInner : kZero;
    } else {
      const bool b1 = (q >= 0.0) & (q <= 1.0);
      const bool b2 = (q > 1.0) & (q <= 2.0);
      const bool b3 = (q > 2.0) & (q <= 3.0);
      const double a = 3.0 - q, b = 2.0 - q, e = 1.0 - q;
      const double a2 = a * a, bb = b * b, e2 = e * e;
      const double a5 = a2 * (a * a2), b5 = bb * (b * bb), e5 = e2 * (e * e2);
      const double a4 = a2 * a2, b4 = bb * bb;
      const double w1 = ((a5 - b5 * 6.0) + e5 * 15.0) * f.factor;
      const double w2 = (a5 - b5 * 6.0) * f.factor;
      const double w3 = a5 * f.factor;
      // Inner: factor * ((poly / h**2) * dx), the factor applied in gradient(). Outer:
      // ((poly' * factor) / h) * (dx / r).
      const double poly = (q * 120.0 - 120.0) - (q * q) * 50.0;
      const double num =
          b1 ? poly : (b2 ? (b4 * 30.0 - a4 * 5.0) * f.factor : (-(a4 * 5.0)) * f.factor);
      c = num / (b1 ? f.h2 : f.h);
      w = b1 ? w1 : (b2 ? w2 : (b3 ? w3 : 0.0));
      form = b1 ? kInner : ((b2 | b3) ? kOuter : kZero);
    }
  }

  /**
   * @brief One gradient component from the results of value().
   *
   * - cubic:    inner c*dx, outer c*(dx/r);
   * - Gaussian: c * (-(((dx*2)/h)/h)) with c = W;
   * - quintic:  inner (c*dx)*factor, outer c*(dx/r);
   * - +0 outside the support.
   */
  static inline double gradient(double c, int form, double dx, double r, const KernelFactors& f) {
    // Every operand is computed unconditionally and only then selected: a division under a
    // condition would keep the compiler from vectorising the loop (it may not speculate it).
    // What is selected are the operands, not the results, so that no operation runs that the
    // Fortran would not run on the same pair: dx is divided by r only in the outer form (r > 0
    // there; r = 0 would raise "invalid" or "division by zero" under -ffpe-trap), and the
    // quintic inner form's extra factor becomes a multiplication by 1 elsewhere (exact).
    double g;
    if constexpr (Kind == KernelType::kCubicSpline) {
      const double dx_r = dx / (form == kOuter ? r : 1.0);
      g = c * (form == kInner ? dx : dx_r);
    } else if constexpr (Kind == KernelType::kGaussian) {
      g = c * (-(((dx * 2.0) / f.h) / f.h));
    } else {
      const double dx_r = dx / (form == kOuter ? r : 1.0);
      g = (c * (form == kInner ? dx : dx_r)) * (form == kInner ? f.factor : 1.0);
    }
    return form == kZero ? 0.0 : g;
  }

  /// W(r, h) and dW/dx_i for one pair, exactly as the legacy `kernel(r, dx, hsml, w, dwdx)`.
  static inline void evaluate(double r, const double* dx, const KernelFactors& f, double& w,
                              double* dwdx) {
    double c;
    int form;
    value(r, f, w, c, form);
    for (int d = 0; d < Dim; ++d) dwdx[d] = gradient(c, form, dx[d], r, f);
  }
};

/**
 * @brief The legacy `kernel(r, dx, hsml, w, dwdx)` with the dimension and kernel chosen at run
 *        time.
 *
 * @param dim   1, 2 or 3
 * @param skf   1 (cubic), 2 (Gaussian) or 3 (quintic)
 * @param r     the distance |dx|
 * @param dx    dim components of x_i - x_j
 * @param h     the smoothing length (h-bar for a pair with two h)
 * @param w     [out] W(r, h)
 * @param dwdx  [out] dim components of dW/dx_i
 * @return false (and nothing written) when dim or skf is out of range, true otherwise.
 */
bool kernel(int dim, int skf, double r, const double* dx, double h, double* w, double* dwdx);

}  // namespace bgrid

#endif  // BGRID_KERNEL_HPP
