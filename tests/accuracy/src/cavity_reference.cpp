#include "cavity_reference.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace accuracy {

CavitySolution::CavitySolution(int n, double re) : n_(n), re_(re) {
  if (n < 4 || n % 2 != 0) throw std::invalid_argument("CavitySolution: N must be even and >= 4");
  if (!(re >= 0.0) || !std::isfinite(re)) throw std::invalid_argument("CavitySolution: bad Re");
  const int m = n - 1;  // interior nodes per direction
  const double h = 1.0 / n;
  psi_.assign(static_cast<std::size_t>(n + 1) * (n + 1), 0.0);
  auto index = [m](int i, int j) { return (j - 1) * m + (i - 1); };

  // The 13-point stencil h^4 lap^2: 20 at the centre, -8 at the four neighbours, 2 at the four
  // diagonals, 1 two nodes away. A neighbour two nodes away beyond a wall is the ghost node,
  // psi_ghost = psi_mirror + 2 h (d psi/dn), so it adds to the centre's coefficient, and the
  // lid's slope 1 goes to the right-hand side; wall nodes are 0.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(13) * m * m);
  std::vector<double> lid(static_cast<std::size_t>(m) * m, 0.0);
  const int di[12] = {1, -1, 0, 0, 1, 1, -1, -1, 2, -2, 0, 0};
  const int dj[12] = {0, 0, 1, -1, 1, -1, 1, -1, 0, 0, 2, -2};
  const double c[12] = {-8, -8, -8, -8, 2, 2, 2, 2, 1, 1, 1, 1};
  for (int j = 1; j <= m; ++j) {
    for (int i = 1; i <= m; ++i) {
      const int row = index(i, j);
      double diagonal = 20.0;
      for (int k = 0; k < 12; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii >= 1 && ii <= m && jj >= 1 && jj <= m) {
          entries.emplace_back(row, index(ii, jj), c[k]);
        } else if (ii == -1 || ii == n + 1 || jj == -1 || jj == n + 1) {
          diagonal += c[k];  // the ghost mirrors this node
          if (jj == n + 1) lid[row] -= c[k] * 2.0 * h;
        }
      }
      entries.emplace_back(row, row, diagonal);
    }
  }
  Eigen::SparseMatrix<double> a(m * m, m * m);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("CavitySolution: the factorisation failed");
  }

  // Picard: the convective term of the current iterate on the right-hand side. At Re = 1 each
  // step shrinks the change by a factor of about 1e-2, so a few steps reach 1e-14 (round-off
  // of psi, which is about 0.1, is near 1e-17 per operation).
  Eigen::VectorXd rhs(m * m), sol;
  std::vector<double> w(psi_.size(), 0.0);
  const double h2 = h * h, h4 = h2 * h2;
  for (picard_steps_ = 1; picard_steps_ <= 60; ++picard_steps_) {
    // Vorticity w = -lap psi at every node, the walls through the ghost nodes (the corners are
    // never used).
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const double lap =
            ghost(i + 1, j) + ghost(i - 1, j) + ghost(i, j + 1) + ghost(i, j - 1) - 4.0 * at(i, j);
        w[static_cast<std::size_t>(j) * (n + 1) + i] = -lap / h2;
      }
    }
    auto wat = [&](int i, int j) { return w[static_cast<std::size_t>(j) * (n + 1) + i]; };
    for (int j = 1; j <= m; ++j) {
      for (int i = 1; i <= m; ++i) {
        double f = 0.0;
        if (re > 0.0) {
          const double psi_x = (at(i + 1, j) - at(i - 1, j)) / (2.0 * h);
          const double psi_y = (at(i, j + 1) - at(i, j - 1)) / (2.0 * h);
          const double w_x = (wat(i + 1, j) - wat(i - 1, j)) / (2.0 * h);
          const double w_y = (wat(i, j + 1) - wat(i, j - 1)) / (2.0 * h);
          f = -re * (psi_y * w_x - psi_x * w_y);
        }
        rhs[index(i, j)] = h4 * f + lid[index(i, j)];
      }
    }
    sol = solver.solve(rhs);
    if (solver.info() != Eigen::Success) throw std::runtime_error("CavitySolution: solve failed");
    picard_change_ = 0.0;
    for (int j = 1; j <= m; ++j) {
      for (int i = 1; i <= m; ++i) {
        double& node = psi_[static_cast<std::size_t>(j) * (n + 1) + i];
        picard_change_ = std::max(picard_change_, std::abs(sol[index(i, j)] - node));
        node = sol[index(i, j)];
      }
    }
    if (re == 0.0 || picard_change_ < 1e-14) break;
  }
  if (picard_steps_ > 60) throw std::runtime_error("CavitySolution: Picard did not converge");
  find_vortex();
}

// psi at node (i, j) for -1 <= i, j <= N + 1: the ghost nodes mirror the first interior node,
// plus 2 h on the lid (d psi/dy = 1).
double CavitySolution::ghost(int i, int j) const {
  const int n = n_;
  if (i == -1) return ghost(1, j);
  if (i == n + 1) return ghost(n - 1, j);
  if (j == -1) return at(i, 1);
  if (j == n + 1) return at(i, n - 1) + 2.0 / n;
  return at(i, j);
}

double CavitySolution::psi(int i, int j) const {
  return at(i, j);
}

double CavitySolution::u(int i, int j) const {
  if (j == n_) return (i == 0 || i == n_) ? 0.0 : 1.0;
  if (j == 0 || i == 0 || i == n_) return 0.0;
  return (at(i, j + 1) - at(i, j - 1)) * 0.5 * n_;
}

double CavitySolution::v(int i, int j) const {
  if (i == 0 || i == n_ || j == 0 || j == n_) return 0.0;
  return -(at(i + 1, j) - at(i - 1, j)) * 0.5 * n_;
}

void CavitySolution::find_vortex() {
  int bi = 1, bj = 1;
  for (int j = 1; j < n_; ++j) {
    for (int i = 1; i < n_; ++i) {
      if (at(i, j) < at(bi, bj)) {
        bi = i;
        bj = j;
      }
    }
  }
  // Quadratic through the 3 x 3 nodes around the smallest: gradient g and Hessian H by central
  // differences, the step d = -H^-1 g, the minimum psi + g.d / 2.
  const double gx = 0.5 * (at(bi + 1, bj) - at(bi - 1, bj));
  const double gy = 0.5 * (at(bi, bj + 1) - at(bi, bj - 1));
  const double hxx = at(bi + 1, bj) - 2.0 * at(bi, bj) + at(bi - 1, bj);
  const double hyy = at(bi, bj + 1) - 2.0 * at(bi, bj) + at(bi, bj - 1);
  const double hxy =
      0.25 * (at(bi + 1, bj + 1) - at(bi + 1, bj - 1) - at(bi - 1, bj + 1) + at(bi - 1, bj - 1));
  const double det = hxx * hyy - hxy * hxy;
  double dx = 0.0, dy = 0.0;
  if (det > 0.0) {
    dx = -(hyy * gx - hxy * gy) / det;
    dy = -(hxx * gy - hxy * gx) / det;
  }
  psi_min_ = at(bi, bj) + 0.5 * (gx * dx + gy * dy);
  x_centre_ = (bi + dx) / n_;
  y_centre_ = (bj + dy) / n_;
}

}  // namespace accuracy
