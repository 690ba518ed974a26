// Exact solution of the ideal-gas Riemann problem (Toro, "Riemann Solvers and Numerical Methods
// for Fluid Dynamics", chapter 4), with vacuum on either side or generated in the middle, and the
// shock tube of Liu & Liu with free ends: gas on [a, b] with a membrane at m and vacuum outside,
// which is three Riemann problems (vacuum | left at a, left | right at m, right | vacuum at b) as
// long as their waves have not met.
//
// The sound speed is the adiabatic c = sqrt(gamma p / rho), whatever an SPH code uses inside.
#ifndef ACCURACY_RIEMANN_HPP
#define ACCURACY_RIEMANN_HPP

namespace accuracy {

/// A gas state: density, velocity, pressure. Vacuum is rho = 0 and p = 0 (its velocity is not
/// used).
struct GasState {
  double rho = 0.0;
  double v = 0.0;
  double p = 0.0;
};

/// The specific internal energy e = p / ((gamma - 1) rho) of a state; 0 in vacuum.
double internal_energy(const GasState& s, double gamma);

/// One Riemann problem, solved at construction. Sample it at s = (x - x0) / t.
class RiemannProblem {
 public:
  /// Throws std::invalid_argument for gamma <= 1, negative density or pressure, a gas state with
  /// one of rho, p zero and not the other, or two vacuum states.
  RiemannProblem(const GasState& left, const GasState& right, double gamma);

  /// The state at s = (x - x0) / t.
  GasState sample(double s) const;

  /// Star region: pressure and velocity between the nonlinear waves, and the densities on either
  /// side of the contact. With vacuum on one side or in the middle, p_star = 0, and u_star is the
  /// speed of the (left) vacuum front; the star densities are then 0.
  double p_star() const { return p_star_; }
  double u_star() const { return u_star_; }
  double rho_star_left() const { return rho_star_left_; }
  double rho_star_right() const { return rho_star_right_; }

  /// Whether the left (right) wave is a shock; false for a rarefaction or a fan into vacuum.
  bool left_is_shock() const { return left_shock_; }
  bool right_is_shock() const { return right_shock_; }

  /// Speeds of the left wave: for a shock both equal the shock speed; for a rarefaction the head
  /// and the tail (the vacuum front for a fan into vacuum). Likewise for the right wave.
  double left_head() const { return left_head_; }
  double left_tail() const { return left_tail_; }
  double right_head() const { return right_head_; }
  double right_tail() const { return right_tail_; }

  /// The slowest and the fastest signal: outside them the initial states are undisturbed.
  double slowest() const;
  double fastest() const;

  /// Number of Newton iterations the star pressure took (0 with vacuum).
  int iterations() const { return iterations_; }

 private:
  enum class Kind { kGas, kLeftVacuum, kRightVacuum, kGeneratedVacuum };
  double f_side(double p, const GasState& k, double c, double* derivative) const;
  GasState left_fan(double s) const;
  GasState right_fan(double s) const;

  GasState left_, right_;
  double gamma_;
  double c_left_ = 0.0, c_right_ = 0.0;
  Kind kind_ = Kind::kGas;
  double p_star_ = 0.0, u_star_ = 0.0, rho_star_left_ = 0.0, rho_star_right_ = 0.0;
  bool left_shock_ = false, right_shock_ = false;
  double left_head_ = 0.0, left_tail_ = 0.0, right_head_ = 0.0, right_tail_ = 0.0;
  int iterations_ = 0;
};

/// Gas on [a, b], the left state on [a, m), the right state on (m, b], vacuum outside: the shock
/// tube of Liu & Liu, whose ends are free.
class FreeEndTube {
 public:
  /// Throws std::invalid_argument unless a < m < b and both states are gas.
  FreeEndTube(double a, double m, double b, const GasState& left, const GasState& right,
              double gamma);

  /// The exact state at x and time t > 0 (the initial state at t = 0). Valid for t <=
  /// valid_until().
  GasState at(double x, double t) const;

  /// The time at which waves of neighbouring problems meet (infinity if never): after it the
  /// superposition is not the solution any more.
  double valid_until() const { return valid_until_; }

  const RiemannProblem& left_end() const { return left_end_; }
  const RiemannProblem& membrane() const { return middle_; }
  const RiemannProblem& right_end() const { return right_end_; }
  double a() const { return a_; }
  double m() const { return m_; }
  double b() const { return b_; }
  double gamma() const { return gamma_; }

 private:
  double a_, m_, b_, gamma_;
  GasState left_, right_;
  RiemannProblem left_end_, middle_, right_end_;
  double valid_until_;
};

}  // namespace accuracy

#endif  // ACCURACY_RIEMANN_HPP
