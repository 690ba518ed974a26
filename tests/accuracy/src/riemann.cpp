// Exact Riemann solver, after Toro (2009), sections 4.2 to 4.6: Newton iteration on the star
// pressure with the shock and rarefaction branches of f_K(p), then sampling of the self-similar
// solution; the vacuum cases in closed form.
#include "riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace accuracy {

namespace {

bool is_vacuum(const GasState& s) {
  return s.rho == 0.0 && s.p == 0.0;
}

void check_state(const GasState& s, const char* side) {
  if (!(s.rho >= 0.0) || !(s.p >= 0.0) || !std::isfinite(s.rho) || !std::isfinite(s.p) ||
      !std::isfinite(s.v)) {
    throw std::invalid_argument(std::string("RiemannProblem: bad ") + side + " state");
  }
  if ((s.rho == 0.0) != (s.p == 0.0)) {
    throw std::invalid_argument(std::string("RiemannProblem: ") + side +
                                " state has only one of rho, p zero");
  }
}

}  // namespace

double internal_energy(const GasState& s, double gamma) {
  return s.rho > 0.0 ? s.p / ((gamma - 1.0) * s.rho) : 0.0;
}

RiemannProblem::RiemannProblem(const GasState& left, const GasState& right, double gamma)
    : left_(left), right_(right), gamma_(gamma) {
  if (!(gamma > 1.0)) throw std::invalid_argument("RiemannProblem: gamma must exceed 1");
  check_state(left, "left");
  check_state(right, "right");
  const bool lv = is_vacuum(left), rv = is_vacuum(right);
  if (lv && rv) throw std::invalid_argument("RiemannProblem: vacuum on both sides");
  const double g1 = gamma - 1.0;
  if (!lv) c_left_ = std::sqrt(gamma * left.p / left.rho);
  if (!rv) c_right_ = std::sqrt(gamma * right.p / right.rho);

  if (lv) {
    // Gas on the right expands to the left: a fan from the head u_R + c_R back to the vacuum front
    // u_R - 2 c_R / (gamma - 1).
    kind_ = Kind::kLeftVacuum;
    right_head_ = right.v + c_right_;
    right_tail_ = right.v - 2.0 * c_right_ / g1;
    left_head_ = left_tail_ = right_tail_;
    u_star_ = right_tail_;
    return;
  }
  if (rv) {
    kind_ = Kind::kRightVacuum;
    left_head_ = left.v - c_left_;
    left_tail_ = left.v + 2.0 * c_left_ / g1;
    right_head_ = right_tail_ = left_tail_;
    u_star_ = left_tail_;
    return;
  }
  // The pressure positivity condition (Toro, eq. 4.82): otherwise the two rarefactions leave a
  // vacuum between them.
  const double du = right.v - left.v;
  if (2.0 * (c_left_ + c_right_) / g1 <= du) {
    kind_ = Kind::kGeneratedVacuum;
    left_head_ = left.v - c_left_;
    left_tail_ = left.v + 2.0 * c_left_ / g1;
    right_head_ = right.v + c_right_;
    right_tail_ = right.v - 2.0 * c_right_ / g1;
    u_star_ = left_tail_;
    return;
  }

  // Newton on f(p) = f_L(p) + f_R(p) + du = 0 (Toro, section 4.3.1). The start value is the
  // two-rarefaction approximation (exact when both waves are rarefactions), which is positive.
  const double z = g1 / (2.0 * gamma);
  const double two_rarefaction =
      std::pow((c_left_ + c_right_ - 0.5 * g1 * du) /
                   (c_left_ / std::pow(left.p, z) + c_right_ / std::pow(right.p, z)),
               1.0 / z);
  double p = std::max(two_rarefaction, 1e-300);
  for (iterations_ = 1; iterations_ <= 100; ++iterations_) {
    double dl = 0.0, dr = 0.0;
    const double f = f_side(p, left, c_left_, &dl) + f_side(p, right, c_right_, &dr) + du;
    double next = p - f / (dl + dr);
    if (next <= 0.0) next = 0.1 * p;  // keep the iterate positive
    const double change = std::abs(next - p) / (0.5 * (next + p));
    p = next;
    if (change < 1e-15) break;
  }
  if (iterations_ > 100) throw std::runtime_error("RiemannProblem: Newton did not converge");
  p_star_ = p;
  double dummy = 0.0;
  u_star_ = 0.5 * (left.v + right.v) +
            0.5 * (f_side(p, right, c_right_, &dummy) - f_side(p, left, c_left_, &dummy));

  const double gr = g1 / (gamma + 1.0);
  left_shock_ = p > left.p;
  if (left_shock_) {
    const double ratio = p / left.p;
    rho_star_left_ = left.rho * (ratio + gr) / (gr * ratio + 1.0);
    left_head_ = left_tail_ =
        left.v - c_left_ * std::sqrt((gamma + 1.0) / (2.0 * gamma) * ratio + z);
  } else {
    rho_star_left_ = left.rho * std::pow(p / left.p, 1.0 / gamma);
    left_head_ = left.v - c_left_;
    left_tail_ = u_star_ - c_left_ * std::pow(p / left.p, z);
  }
  right_shock_ = p > right.p;
  if (right_shock_) {
    const double ratio = p / right.p;
    rho_star_right_ = right.rho * (ratio + gr) / (gr * ratio + 1.0);
    right_head_ = right_tail_ =
        right.v + c_right_ * std::sqrt((gamma + 1.0) / (2.0 * gamma) * ratio + z);
  } else {
    rho_star_right_ = right.rho * std::pow(p / right.p, 1.0 / gamma);
    right_head_ = right.v + c_right_;
    right_tail_ = u_star_ + c_right_ * std::pow(p / right.p, z);
  }
}

// f_K(p) of Toro, eqs. 4.6 and 4.7, and its derivative.
double RiemannProblem::f_side(double p, const GasState& k, double c, double* derivative) const {
  const double g = gamma_;
  if (p > k.p) {
    const double a = 2.0 / ((g + 1.0) * k.rho);
    const double b = (g - 1.0) / (g + 1.0) * k.p;
    const double q = std::sqrt(a / (p + b));
    *derivative = q * (1.0 - 0.5 * (p - k.p) / (p + b));
    return (p - k.p) * q;
  }
  const double z = (g - 1.0) / (2.0 * g);
  const double r = std::pow(p / k.p, z);
  // d/dp [2c/(g-1) ((p/pk)^z - 1)] = (2c/(g-1)) z (p/pk)^(z-1) / pk = (c/(g pk)) (p/pk)^(z-1),
  // and c/(g pk) = 1/(rho c).
  *derivative = 1.0 / (k.rho * c) * std::pow(p / k.p, -(g + 1.0) / (2.0 * g));
  return 2.0 * c / (g - 1.0) * (r - 1.0);
}

// Inside a left-facing fan (Toro, eq. 4.56; the same formula for a fan into vacuum).
GasState RiemannProblem::left_fan(double s) const {
  const double g = gamma_;
  const double base = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c_left_) * (left_.v - s);
  GasState w;
  w.rho = left_.rho * std::pow(base, 2.0 / (g - 1.0));
  w.v = 2.0 / (g + 1.0) * (c_left_ + 0.5 * (g - 1.0) * left_.v + s);
  w.p = left_.p * std::pow(base, 2.0 * g / (g - 1.0));
  return w;
}

// Inside a right-facing fan (Toro, eq. 4.63).
GasState RiemannProblem::right_fan(double s) const {
  const double g = gamma_;
  const double base = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * c_right_) * (right_.v - s);
  GasState w;
  w.rho = right_.rho * std::pow(base, 2.0 / (g - 1.0));
  w.v = 2.0 / (g + 1.0) * (-c_right_ + 0.5 * (g - 1.0) * right_.v + s);
  w.p = right_.p * std::pow(base, 2.0 * g / (g - 1.0));
  return w;
}

GasState RiemannProblem::sample(double s) const {
  const GasState vacuum{};
  switch (kind_) {
    case Kind::kLeftVacuum:
      if (s <= right_tail_) return vacuum;
      if (s >= right_head_) return right_;
      return right_fan(s);
    case Kind::kRightVacuum:
      if (s <= left_head_) return left_;
      if (s >= left_tail_) return vacuum;
      return left_fan(s);
    case Kind::kGeneratedVacuum:
      if (s <= left_head_) return left_;
      if (s < left_tail_) return left_fan(s);
      if (s <= right_tail_) return vacuum;
      if (s < right_head_) return right_fan(s);
      return right_;
    case Kind::kGas:
      break;
  }
  if (s <= u_star_) {
    if (left_shock_) {
      if (s <= left_head_) return left_;
      return GasState{rho_star_left_, u_star_, p_star_};
    }
    if (s <= left_head_) return left_;
    if (s >= left_tail_) return GasState{rho_star_left_, u_star_, p_star_};
    return left_fan(s);
  }
  if (right_shock_) {
    if (s >= right_head_) return right_;
    return GasState{rho_star_right_, u_star_, p_star_};
  }
  if (s >= right_head_) return right_;
  if (s <= right_tail_) return GasState{rho_star_right_, u_star_, p_star_};
  return right_fan(s);
}

double RiemannProblem::slowest() const {
  return std::min(left_head_, left_tail_);
}
double RiemannProblem::fastest() const {
  return std::max(right_head_, right_tail_);
}

FreeEndTube::FreeEndTube(double a, double m, double b, const GasState& left, const GasState& right,
                         double gamma)
    : a_(a),
      m_(m),
      b_(b),
      gamma_(gamma),
      left_(left),
      right_(right),
      left_end_(GasState{}, left, gamma),
      middle_(left, right, gamma),
      right_end_(right, GasState{}, gamma) {
  if (!(a < m && m < b)) throw std::invalid_argument("FreeEndTube: needs a < m < b");
  // The fastest signal of one problem meets the slowest of the next one (if they approach).
  valid_until_ = std::numeric_limits<double>::infinity();
  const double closing_left = left_end_.fastest() - middle_.slowest();
  if (closing_left > 0.0) valid_until_ = std::min(valid_until_, (m - a) / closing_left);
  const double closing_right = middle_.fastest() - right_end_.slowest();
  if (closing_right > 0.0) valid_until_ = std::min(valid_until_, (b - m) / closing_right);
}

GasState FreeEndTube::at(double x, double t) const {
  if (!(t > 0.0)) {
    if (x < a_ || x > b_) return GasState{};
    return x < m_ ? left_ : right_;
  }
  // Left of the head of the left end's fan that problem decides, right of the right end's head
  // the right end's; in between the membrane's (which gives the undisturbed states outside its
  // own waves).
  if (x < a_ + left_end_.fastest() * t) return left_end_.sample((x - a_) / t);
  if (x > b_ + right_end_.slowest() * t) return right_end_.sample((x - b_) / t);
  return middle_.sample((x - m_) / t);
}

}  // namespace accuracy
