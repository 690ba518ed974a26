// accuracy_cavity_reference: the steady lid-driven cavity at Re = 1 (CavitySolution) on three
// grids N, 2N, 4N, their convergence, and the reference profiles of the finest grid.
//
//   accuracy_cavity_reference [--re RE] [--grids N1,N2,N3] [--profiles F] [--check]
//     --re RE        Reynolds number (default 1)
//     --grids ...    three grids, each twice the one before, multiples of 20 (default 80,160,320)
//     --profiles F   write the finest grid's centreline profiles to F: s, u(1/2, s), v(s, 1/2),
//                    in units of L and U, for s = j/N
//     --check        exit status 1 unless the observed orders of psi_min and of both centreline
//                    profiles lie in [1.7, 2.3], psi_min = -0.100 +- 0.001 with its centre at
//                    y = 0.76 +- 0.01 (Burggraf's Stokes values), and the finest grid differs
//                    from Stokes flow by less than 1e-3 U on the centrelines
//
// The profiles are compared at s = k/20, k = 1..19, nodes of every grid. The observed order
// from three grids is log2(|q_N - q_2N| / |q_2N - q_4N|), for a profile with the largest
// difference over the points; the finest grid's error is estimated as |q_2N - q_4N| / 3
// (Richardson, order 2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cavity_reference.hpp"
#include "command_line.hpp"

namespace {

constexpr int kSamples = 19;  // s = k / 20

std::vector<double> u_line(const accuracy::CavitySolution& c) {
  std::vector<double> out;
  for (int k = 1; k <= kSamples; ++k) out.push_back(c.u(c.n() / 2, k * c.n() / 20));
  return out;
}

std::vector<double> v_line(const accuracy::CavitySolution& c) {
  std::vector<double> out;
  for (int k = 1; k <= kSamples; ++k) out.push_back(c.v(k * c.n() / 20, c.n() / 2));
  return out;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

double order(double coarse, double fine) {
  return std::log2(coarse / fine);
}

}  // namespace

int main(int argc, char** argv) {
  double re = 1.0;
  std::vector<int> grids = {80, 160, 320};
  std::string profiles;
  bool check = false;
  accuracy::CommandLine cl(argc, argv,
                           "accuracy_cavity_reference [--re RE] [--grids N1,N2,N3] [--profiles F]"
                           " [--check]");
  while (cl.next()) {
    if (cl.is("--re")) {
      re = cl.number();
    } else if (cl.is("--grids")) {
      grids.clear();
      std::stringstream list(cl.value());
      std::string item;
      while (std::getline(list, item, ','))
        grids.push_back(static_cast<int>(cl.parse_number(item)));
    } else if (cl.is("--profiles")) {
      profiles = cl.value();
    } else if (cl.is("--check")) {
      check = true;
    } else {
      cl.fail("unknown argument " + cl.arg());
    }
  }
  if (grids.size() != 3 || grids[1] != 2 * grids[0] || grids[2] != 2 * grids[1] || grids[0] < 20 ||
      grids[0] % 20 != 0) {
    cl.fail("--grids takes three grids N, 2N, 4N with N a multiple of 20");
  }
  try {
    std::vector<std::unique_ptr<accuracy::CavitySolution>> s;
    std::printf("cavity reference: Re = %g, lid u = 1 on the unit square\n", re);
    std::printf("%6s %14s %10s %10s %7s\n", "N", "psi_min", "x_centre", "y_centre", "picard");
    for (int n : grids) {
      s.push_back(std::make_unique<accuracy::CavitySolution>(n, re));
      const accuracy::CavitySolution& c = *s.back();
      std::printf("%6d %14.9f %10.6f %10.6f %7d\n", n, c.psi_min(), c.x_centre(), c.y_centre(),
                  c.picard_steps());
    }
    const double p_psi = order(std::abs(s[0]->psi_min() - s[1]->psi_min()),
                               std::abs(s[1]->psi_min() - s[2]->psi_min()));
    const double du01 = max_diff(u_line(*s[0]), u_line(*s[1]));
    const double du12 = max_diff(u_line(*s[1]), u_line(*s[2]));
    const double dv01 = max_diff(v_line(*s[0]), v_line(*s[1]));
    const double dv12 = max_diff(v_line(*s[1]), v_line(*s[2]));
    const double p_u = order(du01, du12), p_v = order(dv01, dv12);
    std::printf("observed order: psi_min %.3f, u(1/2, y) %.3f, v(x, 1/2) %.3f\n", p_psi, p_u, p_v);
    std::printf(
        "finest grid N = %d, error estimate (Richardson): psi_min %.2e, u %.2e U,"
        " v %.2e U\n",
        grids[2], std::abs(s[1]->psi_min() - s[2]->psi_min()) / 3.0, du12 / 3.0, dv12 / 3.0);

    // Re against Stokes on the finest grid.
    double stokes_diff = 0.0;
    if (re > 0.0) {
      const accuracy::CavitySolution stokes(grids[2], 0.0);
      const accuracy::CavitySolution& f = *s[2];
      for (int j = 0; j <= f.n(); ++j) {
        stokes_diff = std::max(stokes_diff, std::abs(f.u(f.n() / 2, j) - stokes.u(f.n() / 2, j)));
        stokes_diff = std::max(stokes_diff, std::abs(f.v(j, f.n() / 2) - stokes.v(j, f.n() / 2)));
      }
      std::printf(
          "Re = %g against Stokes flow (N = %d): psi_min %.9f against %.9f, largest"
          " centreline difference %.2e U\n",
          re, grids[2], f.psi_min(), stokes.psi_min(), stokes_diff);
    }

    if (!profiles.empty()) {
      const accuracy::CavitySolution& f = *s[2];
      std::ofstream out(profiles);
      out << "# lid-driven cavity, Re = " << re << ", N = " << f.n()
          << " (finite differences; error estimate " << std::max(du12, dv12) / 3.0 << " U)\n"
          << "# psi_min " << f.psi_min() << " at x " << f.x_centre() << " y " << f.y_centre()
          << "\n# s u(1/2,s)/U v(s,1/2)/U\n";
      out.precision(10);
      for (int j = 0; j <= f.n(); ++j) {
        out << static_cast<double>(j) / f.n() << ' ' << f.u(f.n() / 2, j) << ' '
            << f.v(j, f.n() / 2) << '\n';
      }
    }

    if (check) {
      int failed = 0;
      auto expect = [&failed](bool ok, const char* what) {
        std::printf("check %s: %s\n", what, ok ? "ok" : "FAILED");
        if (!ok) ++failed;
      };
      const accuracy::CavitySolution& f = *s[2];
      expect(p_psi >= 1.7 && p_psi <= 2.3, "order of psi_min in [1.7, 2.3]");
      expect(p_u >= 1.7 && p_u <= 2.3, "order of u(1/2, y) in [1.7, 2.3]");
      expect(p_v >= 1.7 && p_v <= 2.3, "order of v(x, 1/2) in [1.7, 2.3]");
      expect(std::abs(f.psi_min() + 0.100) <= 0.001, "psi_min = -0.100 +- 0.001");
      expect(std::abs(f.y_centre() - 0.76) <= 0.01, "vortex centre y = 0.76 +- 0.01");
      if (re > 0.0) expect(stokes_diff < 1e-3, "Re against Stokes under 1e-3 U");
      return failed ? 1 : 0;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "accuracy_cavity_reference: " << e.what() << "\n";
    return 2;
  }
}
