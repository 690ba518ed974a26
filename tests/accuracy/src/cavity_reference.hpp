// Steady lid-driven cavity in the unit square, lid y = 1 moving at u = 1, as the streamfunction
// problem
//
//   lap^2 psi = -Re (psi_y w_x - psi_x w_y),  w = -lap psi,   psi = 0 and d psi/dn = 0 on the
//   walls except d psi/dy = 1 on the lid,
//
// which is the steady Navier-Stokes equations with u = psi_y, v = -psi_x (Re = U L / nu; Re = 0 is
// Stokes flow). Finite differences on an N x N grid of spacing 1/N: the 13-point biharmonic with
// the wall slopes through ghost nodes (central, second order), the convective term by central
// differences with the wall vorticity of the same ghost nodes. Each Picard step solves the
// biharmonic with the convective term of the previous iterate, with one sparse LDL^T
// factorisation (Eigen) for all steps.
#ifndef ACCURACY_CAVITY_REFERENCE_HPP
#define ACCURACY_CAVITY_REFERENCE_HPP

#include <vector>

namespace accuracy {

class CavitySolution {
 public:
  /// Solves on an N x N grid (N even, N >= 4) at Reynolds number re. Throws std::invalid_argument
  /// for a bad N or re, std::runtime_error if the factorisation or the Picard iteration fails.
  CavitySolution(int n, double re);

  int n() const { return n_; }
  double re() const { return re_; }
  int picard_steps() const { return picard_steps_; }
  /// The largest change of psi in the last Picard step.
  double picard_change() const { return picard_change_; }

  /// psi at node (i, j), x = i / N, y = j / N, 0 <= i, j <= N (0 on the walls).
  double psi(int i, int j) const;
  /// Velocities at node (i, j) by central differences (the wall values on the walls).
  double u(int i, int j) const;
  double v(int i, int j) const;

  /// The minimum of psi (the primary vortex) and its place, refined from the smallest node
  /// value by the quadratic through its 3 x 3 neighbourhood.
  double psi_min() const { return psi_min_; }
  double x_centre() const { return x_centre_; }
  double y_centre() const { return y_centre_; }

 private:
  double at(int i, int j) const { return psi_[static_cast<std::size_t>(j) * (n_ + 1) + i]; }
  double ghost(int i, int j) const;
  void find_vortex();

  int n_;
  double re_;
  std::vector<double> psi_;  // (N + 1)^2 nodes, x fastest
  int picard_steps_ = 0;
  double picard_change_ = 0.0;
  double psi_min_ = 0.0, x_centre_ = 0.0, y_centre_ = 0.0;
};

}  // namespace accuracy

#endif  // ACCURACY_CAVITY_REFERENCE_HPP
