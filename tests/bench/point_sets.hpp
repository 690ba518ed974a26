// The point sets of the pair-search benchmark: lattices in 1, 2 and 3 dimensions,
// jittered lattices, a lattice with variable h, and a clustered 2-D set with and without far
// outliers. Every set is built from its name and a size, deterministically: the random numbers
// come from std::mt19937_64 (whose sequence the C++ standard fixes) through our own uniform and
// Gaussian transforms, so every method and every run sees the same particles.
#ifndef BGRID_BENCH_POINT_SETS_HPP
#define BGRID_BENCH_POINT_SETS_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace bgrid_bench {

/// Particles in the legacy layout: x(dim, n), column-major; h holds one value for all particles
/// (uniform) or one per particle.
struct PointSet {
  std::string name;    ///< e.g. "lattice2d_1000x1000"
  std::string family;  ///< sets of one family differ only in size (time against n)
  int dim = 0;
  int n = 0;
  std::vector<double> x;
  std::vector<double> h;  ///< size 1 (uniform) or n

  bool uniform_h() const { return h.size() == 1; }
  double h_max() const { return *std::max_element(h.begin(), h.end()); }
};

/// One set of the benchmark: its name, its size in the full run and in the quick (smoke) run,
/// and how to build it for a size.
struct SetSpec {
  std::string family;
  int dim;
  int full_size;
  int quick_size;
  std::string (*name)(const std::string& family, int size);
  PointSet (*build)(int size);
};

namespace detail {

constexpr double kPi = 3.14159265358979323846;

/// Uniform in [0, 1) with 53 random bits.
inline double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Standard normal, Box-Muller (one value per call; the second is discarded).
inline double gaussian(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng);  // (0, 1]
  const double u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

/// "1e6" for 1000000, "2e4" for 20000, else the plain number.
inline std::string short_count(int n) {
  int e = 0, m = n;
  while (m >= 10 && m % 10 == 0) {
    m /= 10;
    ++e;
  }
  return e >= 3 ? std::to_string(m) + "e" + std::to_string(e) : std::to_string(n);
}

inline std::string count_name(const std::string& family, int size) {
  return family + "_" + short_count(size);
}
inline std::string side2_name(const std::string& family, int m) {
  return family + "_" + std::to_string(m) + "x" + std::to_string(m);
}
inline std::string side3_name(const std::string& family, int m) {
  return family + "_" + std::to_string(m) + "x" + std::to_string(m) + "x" + std::to_string(m);
}

/// An m x m lattice of cell centres, spacing dx, numbered along y first (as the legacy
/// shear_cavity numbers its particles), optionally moved by up to +-jitter*dx per coordinate.
inline PointSet lattice_2d(const std::string& family, int m, double jitter, std::uint64_t seed) {
  const double dx = 2.5e-5;
  PointSet s;
  s.name = side2_name(family, m);
  s.family = family;
  s.dim = 2;
  s.n = m * m;
  s.x.reserve(2 * static_cast<std::size_t>(s.n));
  std::mt19937_64 rng(seed);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      double px = i * dx + dx / 2, py = j * dx + dx / 2;
      if (jitter > 0) {
        px += (2.0 * uniform(rng) - 1.0) * jitter * dx;
        py += (2.0 * uniform(rng) - 1.0) * jitter * dx;
      }
      s.x.push_back(px);
      s.x.push_back(py);
    }
  s.h = {dx};
  return s;
}

/// n particles of a 2-D clustered set: 80 % from a Gaussian blob (sigma 1), 20 % uniform over
/// [-4, 4]^2, numbered row by row over a grid of width h (as a code that renumbers its particles
/// spatially holds them); h is the spacing at the blob's centre times h_scale. With outliers, 8
/// particles follow on a circle 1e6 h away. Shuffled: the row-by-row numbering is then permuted
/// at random (a fixed seed), as a code holds particles it never renumbers.
inline PointSet cluster_2d(const std::string& family, int n, bool outliers, bool shuffled = false,
                           double h_scale = 1.0) {
  PointSet s;
  s.family = family;
  s.name = count_name(family, n);
  s.dim = 2;
  const int blob = n / 5 * 4;
  // One particle per (h / h_scale)^2 at the centre.
  const double h = h_scale * std::sqrt(2.0 * kPi / blob);
  std::mt19937_64 rng(20240601);
  std::vector<double> px(n), py(n);
  for (int k = 0; k < n; ++k) {
    if (k < blob) {
      px[k] = gaussian(rng);
      py[k] = gaussian(rng);
    } else {
      px[k] = 8.0 * uniform(rng) - 4.0;
      py[k] = 8.0 * uniform(rng) - 4.0;
    }
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto row = [&](int k) { return std::floor(py[k] / h); };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return row(a) != row(b) ? row(a) < row(b) : (px[a] != px[b] ? px[a] < px[b] : a < b);
  });
  if (shuffled) {
    // Fisher-Yates with our own uniform transform, so that the permutation is the same with
    // every standard library (std::shuffle's is not specified).
    std::mt19937_64 mix(20240602);
    for (int k = n - 1; k > 0; --k) {
      const int m = std::min(k, static_cast<int>(uniform(mix) * (k + 1)));
      std::swap(order[k], order[m]);
    }
  }
  for (int k : order) {
    s.x.push_back(px[k]);
    s.x.push_back(py[k]);
  }
  if (outliers) {
    for (int k = 0; k < 8; ++k) {
      const double angle = 2.0 * kPi * k / 8;
      s.x.push_back(1e6 * h * std::cos(angle));
      s.x.push_back(1e6 * h * std::sin(angle));
    }
  }
  s.n = static_cast<int>(s.x.size() / 2);
  s.h = {h};
  return s;
}

inline PointSet lattice1d(int n) {
  PointSet s;
  s.family = "lattice1d";
  s.name = count_name(s.family, n);
  s.dim = 1;
  s.n = n;
  s.x.reserve(n);
  for (int i = 1; i <= n; ++i) s.x.push_back(i * 0.0075);
  s.h = {0.015};
  return s;
}

inline PointSet lattice2d(int m) {
  return lattice_2d("lattice2d", m, 0.0, 0);
}
inline PointSet jitter2d(int m) {
  return lattice_2d("jitter2d", m, 0.3, 7);
}

/// The jittered lattice with h uniform in [0.5, 1.5] dx, one per particle.
inline PointSet varh2d(int m) {
  PointSet s = lattice_2d("varh2d", m, 0.3, 7);
  const double dx = s.h[0];
  std::mt19937_64 rng(11);
  s.h.resize(s.n);
  for (double& v : s.h) v = dx * (0.5 + uniform(rng));
  return s;
}

inline PointSet cluster2d(int n) {
  return cluster_2d("cluster2d", n, false);
}
inline PointSet cluster2d_outliers(int n) {
  return cluster_2d("cluster2d_outliers", n, true);
}

/// h of cluster2d widened so that the set has about 5 pairs per particle (niac / n), as many as
/// the 2-D lattice: cluster2d's h gives 2.8.
constexpr double kClusterFiveScale = 1.34;

/// The cluster with about 5 pairs per particle, numbered row by row.
inline PointSet cluster2d_rows(int n) {
  return cluster_2d("cluster2d_rows", n, false, false, kClusterFiveScale);
}
/// The same particles and h, their numbering shuffled.
inline PointSet cluster2d_shuffled(int n) {
  return cluster_2d("cluster2d_shuffled", n, false, true, kClusterFiveScale);
}

/// An m^3 lattice of cell centres, spacing 2.5e-5, x fastest, h = 1.2 dx.
inline PointSet lattice3d(int m) {
  const double dx = 2.5e-5;
  PointSet s;
  s.family = "lattice3d";
  s.name = side3_name(s.family, m);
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
  s.h = {1.2 * dx};
  return s;
}

}  // namespace detail

/// Every set of the benchmark, in the order of the tables. Sizes are particle counts (1-D and
/// clustered sets) or particles per side (lattices). The sets of the performance targets plus lattice2d 100 x 100
/// and 500 x 500 and lattice3d 40^3, which give the time-against-n figure more points, and the
/// cluster with 5 pairs per particle in row order and shuffled (the cell-list baseline's sets).
inline const std::vector<SetSpec>& set_specs() {
  using namespace detail;
  static const std::vector<SetSpec> specs = {
      {"lattice1d", 1, 10000, 1000, count_name, lattice1d},
      {"lattice1d", 1, 100000, 3000, count_name, lattice1d},
      {"lattice1d", 1, 1000000, 10000, count_name, lattice1d},
      {"lattice2d", 2, 100, 20, side2_name, lattice2d},
      {"lattice2d", 2, 200, 30, side2_name, lattice2d},
      {"lattice2d", 2, 500, 50, side2_name, lattice2d},
      {"lattice2d", 2, 1000, 100, side2_name, lattice2d},
      {"jitter2d", 2, 200, 30, side2_name, jitter2d},
      {"jitter2d", 2, 1000, 100, side2_name, jitter2d},
      {"varh2d", 2, 200, 30, side2_name, varh2d},
      {"varh2d", 2, 1000, 100, side2_name, varh2d},
      {"cluster2d", 2, 100000, 2000, count_name, cluster2d},
      {"cluster2d", 2, 1000000, 10000, count_name, cluster2d},
      {"cluster2d_outliers", 2, 100000, 2000, count_name, cluster2d_outliers},
      {"cluster2d_outliers", 2, 1000000, 10000, count_name, cluster2d_outliers},
      {"cluster2d_rows", 2, 1000000, 10000, count_name, cluster2d_rows},
      {"cluster2d_shuffled", 2, 1000000, 10000, count_name, cluster2d_shuffled},
      {"lattice3d", 3, 40, 8, side3_name, lattice3d},
      {"lattice3d", 3, 100, 16, side3_name, lattice3d},
  };
  return specs;
}

}  // namespace bgrid_bench

#endif  // BGRID_BENCH_POINT_SETS_HPP
