// The halo of bgrid_mpi for P ranks, computed inside one process: the library's own bisection
// (bgrid_mpi_internal::bisect) assigns every particle to a rank as bgrid_mpi_partition does, and
// the library's own box and ghost selection (bounding_box, select_ghosts) pick the ghosts of
// every rank as bgrid_mpi_halo does. No MPI call is made, so P may be far above the number of
// processes a small machine can run. Also the point sets of the study: the Liu & Liu shear
// cavity with its virtual particles, a 3-D lattice, and small irregular sets for the check
// against real ranks.
#ifndef BGRID_MPI_SCALE_HALO_MODEL_HPP
#define BGRID_MPI_SCALE_HALO_MODEL_HPP

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "bgrid_mpi_internal.hpp"

namespace halo_model {

/// Particles in global-id order (particle k is global id k + 1): x(dim, n), h of size 1 (one h
/// for all) or n.
struct Set {
  std::string name;
  int dim = 0;
  int n = 0;
  int skf = 1;
  std::vector<double> x;
  std::vector<double> h;
};

/// The shear cavity of legacy_sph at m particles per side, as its shear_cavity and virt_part
/// build it without refine: side xl = 1e-3 * m / 40 (1e-3 a single-precision constant, as in the
/// Fortran), spacing dx = xl / m, the m * m water particles at the cell centres numbered along y
/// first, then the 8m virtual particles (lid, bottom, left, right, each spaced dx / 2); h = dx for
/// all, cubic spline (skf = 1).
inline Set cavity(int m) {
  Set s;
  s.name = "cavity" + std::to_string(m);
  s.dim = 2;
  s.skf = 1;
  const double xl = static_cast<double>(1.e-3f) * (static_cast<double>(m) / 40.0);
  const double dx = xl / m;
  auto put = [&](double a, double b) {
    s.x.push_back(a);
    s.x.push_back(b);
  };
  for (int i = 1; i <= m; ++i)
    for (int j = 1; j <= m; ++j) put((i - 1) * dx + dx / 2., (j - 1) * dx + dx / 2.);
  for (int i = 1; i <= 2 * m + 1; ++i) put((i - 1) * dx / 2, xl);
  for (int i = 1; i <= 2 * m + 1; ++i) put((i - 1) * dx / 2, 0.);
  for (int i = 1; i <= 2 * m - 1; ++i) put(0., i * dx / 2);
  for (int i = 1; i <= 2 * m - 1; ++i) put(xl, i * dx / 2);
  s.n = static_cast<int>(s.x.size() / 2);
  s.h = {dx};
  return s;
}

/// An m x m x m lattice of cell centres, spacing 1 (x fastest), h = 1.2, cubic spline.
inline Set lattice3d(int m) {
  Set s;
  s.name = "lattice3d_" + std::to_string(m);
  s.dim = 3;
  s.skf = 1;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        s.x.push_back(i + 0.5);
        s.x.push_back(j + 0.5);
        s.x.push_back(k + 0.5);
      }
  s.n = m * m * m;
  s.h = {1.2};
  return s;
}

/// Uniform in [0, 1) from 53 random bits (std::mt19937_64's sequence is fixed by the standard).
inline double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// n particles uniform in a 2-D box of aspect 3:1 with one h per particle in [0.5, 1.5] times
/// the mean spacing, numbered at random; Gaussian kernel (skf = 2, reach 3h) so that the check
/// covers the other reach and the per-particle h of the halo.
inline Set scattered2d(int n, std::uint64_t seed) {
  Set s;
  s.name = "scattered2d_" + std::to_string(n);
  s.dim = 2;
  s.skf = 2;
  s.n = n;
  std::mt19937_64 rng(seed);
  const double side = std::sqrt(n / 3.0);
  for (int k = 0; k < n; ++k) {
    s.x.push_back(3 * side * uniform(rng));
    s.x.push_back(side * uniform(rng));
  }
  for (int k = 0; k < n; ++k) s.h.push_back(0.5 + uniform(rng));
  return s;
}

/// What P ranks hold after bgrid_mpi_partition, bgrid_mpi_migrate and bgrid_mpi_halo.
struct Ranks {
  int P = 0;
  std::vector<int> local;             ///< particles per rank
  std::vector<long long> ghosts;      ///< ghosts per rank
  std::vector<int> peers;             ///< ranks that send ghosts to each rank
  std::vector<std::vector<int>> gid;  ///< with keep_ids: the locals' global ids, then the ghosts'
                                      ///< (each part increasing, as the library orders them)
  double bisect_seconds = 0;          ///< the bisection's time, which every rank spends
  double select_seconds = 0;          ///< rank 0's ghost selection against all P boxes, as the
                                      ///< library runs it (O(n P) = O(N) per rank)
};

/// The ranks' figures for P ranks. With keep_ids the global ids of every rank's locals and
/// ghosts are kept too (memory O(N + ghosts)).
inline Ranks model(const Set& s, int P, bool keep_ids) {
  const int dim = s.dim;
  std::vector<int> order(s.n), owner(s.n);
  std::iota(order.begin(), order.end(), 0);
  const auto t0 = std::chrono::steady_clock::now();
  bgrid_mpi_internal::bisect(dim, s.x, order, 0, s.n, 0, P, owner);
  const double bisect_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // After migration a rank holds its particles in increasing global-id order.
  std::vector<std::vector<int>> mine(P);
  for (int g = 0; g < s.n; ++g) mine[owner[g]].push_back(g);
  const bool uniform_h = s.h.size() == 1;
  const double hmax = *std::max_element(s.h.begin(), s.h.end());
  std::vector<std::vector<double>> xr(P), hr(P);
  std::vector<double> boxes(static_cast<std::size_t>(P) * 7);
  for (int r = 0; r < P; ++r) {
    for (int g : mine[r]) {
      for (int d = 0; d < dim; ++d) xr[r].push_back(s.x[static_cast<std::size_t>(g) * dim + d]);
      if (!uniform_h) hr[r].push_back(s.h[g]);
    }
    if (uniform_h) hr[r] = s.h;
    bgrid_mpi_internal::bounding_box(dim, static_cast<int>(mine[r].size()), xr[r].data(),
                                     &boxes[static_cast<std::size_t>(r) * 7]);
  }

  Ranks out;
  out.P = P;
  out.bisect_seconds = bisect_seconds;
  out.ghosts.assign(P, 0);
  out.peers.assign(P, 0);
  for (int r = 0; r < P; ++r) out.local.push_back(static_cast<int>(mine[r].size()));
  std::vector<std::vector<int>> ghost_ids(keep_ids ? P : 0);
  // A rank's box farther from the sender's box than the largest reach cannot hold a particle
  // within reach of any of the sender's particles (a particle's distance to a box is at least
  // the distance between the boxes), so it is shown to select_ghosts as empty: the same ghosts,
  // in O(N) per rank pair that touches instead of O(N P).
  const double reach_bound = (s.skf == 1 ? 2.0 : 3.0) * hmax * (1 + 1e-6);
  std::vector<double> seen(boxes.size());
  std::vector<int> counts, index;
  {
    const auto t1 = std::chrono::steady_clock::now();
    bgrid_mpi_internal::select_ghosts(dim, out.local[0], xr[0].data(), hr[0].data(), uniform_h,
                                      hmax, s.skf, 0, P, boxes.data(), counts, index);
    out.select_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  for (int src = 0; src < P; ++src) {
    const double* a = &boxes[static_cast<std::size_t>(src) * 7];
    seen = boxes;
    for (int r = 0; r < P; ++r) {
      double* b = &seen[static_cast<std::size_t>(r) * 7];
      if (a[0] == 0 || b[0] == 0) continue;
      double d2 = 0;
      for (int d = 0; d < dim; ++d) {
        double gap = std::max({0.0, b[1 + d] - a[4 + d], a[1 + d] - b[4 + d]});
        d2 += gap * gap;
      }
      if (std::sqrt(d2) >= reach_bound) b[0] = 0;
    }
    index.clear();
    bgrid_mpi_internal::select_ghosts(dim, out.local[src], xr[src].data(), hr[src].data(),
                                      uniform_h, hmax, s.skf, src, P, seen.data(), counts, index);
    std::size_t k = 0;
    for (int r = 0; r < P; ++r) {
      out.ghosts[r] += counts[r];
      if (counts[r] > 0) ++out.peers[r];
      for (int c = 0; c < counts[r]; ++c, ++k) {
        if (keep_ids) ghost_ids[r].push_back(mine[src][index[k]] + 1);
      }
    }
  }
  if (keep_ids) {
    out.gid.resize(P);
    for (int r = 0; r < P; ++r) {
      for (int g : mine[r]) out.gid[r].push_back(g + 1);
      std::sort(ghost_ids[r].begin(), ghost_ids[r].end());
      out.gid[r].insert(out.gid[r].end(), ghost_ids[r].begin(), ghost_ids[r].end());
    }
  }
  return out;
}

}  // namespace halo_model

#endif  // BGRID_MPI_SCALE_HALO_MODEL_HPP
