// The point sets of the benchmarks: the paper's shock tubes and cavities, lattices, and a
// clustered blob with and without far outliers.
#ifndef BGRID_BENCH_POINT_SETS_HPP
#define BGRID_BENCH_POINT_SETS_HPP

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace bgrid_bench {

/// Particles in the finder's layout (x(dim, n), column-major) with one h for all.
struct PointSet {
  std::string name;
  int dim = 0;
  int n = 0;
  std::vector<double> x;
  double h = 0.0;
};

/// The paper's shock tube (Table 1): 80 % of n at spacing 0.001875 left of 0, 20 % at 0.0075
/// right of it, total length 0.003 n, h = 0.015, numbered from left to right.
inline PointSet shock_tube(int n) {
  PointSet s;
  s.name = "shock_tube_" + std::to_string(n);
  s.dim = 1;
  s.n = n;
  const int left = n * 4 / 5;
  const double dense = 0.001875, sparse = 0.0075;
  for (int i = 0; i < left; ++i) s.x.push_back(-dense * left + dense * i);
  for (int i = left; i < n; ++i) s.x.push_back(sparse * (i - left + 1));
  s.h = 0.015;
  return s;
}

/// The paper's shear cavity (Table 2): m x m particles at the cell centres of spacing dx,
/// numbered along y first, as the legacy shear_cavity does; h = dx.
inline PointSet cavity(int m, double dx = 2.5e-5) {
  PointSet s;
  s.name = "cavity_" + std::to_string(m) + "x" + std::to_string(m);
  s.dim = 2;
  s.n = m * m;
  s.x.reserve(2 * static_cast<std::size_t>(s.n));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      s.x.push_back(i * dx + dx / 2);
      s.x.push_back(j * dx + dx / 2);
    }
  s.h = dx;
  return s;
}

/// A 1-D lattice x_i = i * dx, i = 1..n.
inline PointSet lattice_1d(int n, double dx, double h) {
  PointSet s;
  s.name = "lattice1d_" + std::to_string(n);
  s.dim = 1;
  s.n = n;
  for (int i = 1; i <= n; ++i) s.x.push_back(i * dx);
  s.h = h;
  return s;
}

/// A 3-D lattice of m^3 cell centres, x fastest.
inline PointSet lattice_3d(int m, double dx, double h) {
  PointSet s;
  s.name = "lattice3d_" + std::to_string(m) + "^3";
  s.dim = 3;
  s.n = m * m * m;
  s.x.reserve(3 * static_cast<std::size_t>(s.n));
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        s.x.push_back(i * dx + dx / 2);
        s.x.push_back(j * dx + dx / 2);
        s.x.push_back(k * dx + dx / 2);
      }
  s.h = h;
  return s;
}

/// n particles drawn from a 2-D Gaussian (sigma 1), h about the spacing at the centre. They are
/// numbered row by row over a grid of width h, as an SPH code that renumbers its particles
/// spatially would hold them. With `outliers`, that many particles are added 1e6 h away.
inline PointSet gaussian_blob(int n, int outliers) {
  PointSet s;
  s.name = outliers > 0 ? "blob_with_outliers" : "blob";
  s.dim = 2;
  const double pi = 3.14159265358979323846;
  s.h = std::sqrt(2.0 * pi / n);  // one particle per h^2 at the centre
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> px(n), py(n);
  for (int k = 0; k < n; ++k) {
    px[k] = g(rng);
    py[k] = g(rng);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto row = [&](int k) { return std::floor(py[k] / s.h); };
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return row(a) != row(b) ? row(a) < row(b) : px[a] < px[b]; });
  for (int k : order) {
    s.x.push_back(px[k]);
    s.x.push_back(py[k]);
  }
  for (int k = 0; k < outliers; ++k) {
    const double angle = 2.0 * pi * k / outliers;
    s.x.push_back(1e6 * s.h * std::cos(angle));
    s.x.push_back(1e6 * s.h * std::sin(angle));
  }
  s.n = n + outliers;
  return s;
}

}  // namespace bgrid_bench

#endif  // BGRID_BENCH_POINT_SETS_HPP
