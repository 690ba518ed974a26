// A C++ program of a project that adds bgrid as a subdirectory: the pairs of a jittered 2-D
// lattice with per-particle h, against a brute-force search over all pairs.
#include <cmath>
#include <cstdio>
#include <vector>

#include "bgrid/pair_finder.hpp"

int main() {
  const int side = 40, n = side * side;
  std::vector<double> x(2 * n), h(n);
  for (int k = 0; k < n; ++k) {
    // A fixed, irregular jitter, so that the distances are not all alike.
    x[2 * k] = (k % side) + 0.3 * std::sin(1.7 * k);
    x[2 * k + 1] = (k / side) + 0.3 * std::cos(2.3 * k);
    h[k] = 0.6 + 0.2 * std::sin(0.9 * k);
  }
  // The legacy test, rounded the same way: sqrt(r2) < 2 * (h_i + h_j) / 2 for the cubic spline.
  std::vector<int> want_i, want_j;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
      const double r2 = dx * dx + dy * dy;
      if (std::sqrt(r2) < 2.0 * ((h[i] + h[j]) / 2.0)) {
        want_i.push_back(i + 1);
        want_j.push_back(j + 1);
      }
    }

  const int capacity = static_cast<int>(want_i.size()) + 16;
  std::vector<int> pair_i(capacity), pair_j(capacity), countiac(n);
  std::vector<double> w(capacity), dwdx(2 * capacity);
  bgrid::Particles particles;
  particles.dim = 2;
  particles.n = n;
  particles.x = x.data();
  particles.nh = n;
  particles.h = h.data();
  bgrid::PairList out;
  out.capacity = capacity;
  out.pair_i = pair_i.data();
  out.pair_j = pair_j.data();
  out.w = w.data();
  out.dwdx = dwdx.data();
  out.countiac = countiac.data();
  bgrid::PairFinder finder;
  if (finder.find(particles, 1, out) != bgrid::Status::kOk) {
    std::printf("find failed: %s\n", finder.last_error());
    return 1;
  }
  if (out.niac != static_cast<int>(want_i.size())) {
    std::printf("%d pairs, brute force %zu\n", out.niac, want_i.size());
    return 1;
  }
  for (int k = 0; k < out.niac; ++k) {
    if (pair_i[k] != want_i[k] || pair_j[k] != want_j[k] || !(w[k] > 0.0)) {
      std::printf("pair %d: (%d, %d) w = %g, brute force (%d, %d)\n", k + 1, pair_i[k], pair_j[k],
                  w[k], want_i[k], want_j[k]);
      return 1;
    }
  }
  std::printf("C++ consumer: %d pairs of %d particles, as the brute force\n", out.niac, n);
  return 0;
}
