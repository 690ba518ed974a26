// The legacy acceptance test sqrt(r2) < R, decided exactly without a square root per candidate.
#ifndef BGRID_SRC_EXACT_RADIUS_HPP
#define BGRID_SRC_EXACT_RADIUS_HPP

#include <cmath>
#include <limits>

namespace bgrid::detail {

/**
 * The smallest double t with sqrt(t) >= R (t = 0 when R <= 0 or R is NaN).
 *
 * IEEE sqrt is correctly rounded and therefore monotone, so for every r2 >= 0 (including +Inf)
 *   sqrt(r2) < R   <=>   r2 < t.
 * R*R is within a few units in the last place of t, so the search below takes a handful of
 * steps; it also copes with R*R underflowing to a subnormal or 0, and raises no overflow.
 */
inline double sqrt_threshold(double R) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(R > 0.0)) return 0.0;
  // sqrt(DBL_MAX) is the double below 2^512: from 2^512 on, only t = +Inf satisfies
  // sqrt(t) >= R, and R*R would overflow (a trap under -ffpe-trap=overflow).
  if (R >= 0x1p512) return kInf;
  double t = R * R;
  while (t > 0.0 && std::sqrt(std::nextafter(t, 0.0)) >= R) t = std::nextafter(t, 0.0);
  while (!(std::sqrt(t) >= R)) t = std::nextafter(t, kInf);
  return t;
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_EXACT_RADIUS_HPP
