// accuracy_cavity_error: centreline velocity errors of SPH cavity runs against the reference
// profiles (accuracy_cavity_reference --profiles), averaged over saved snapshots.
//
//   accuracy_cavity_error --reference F [--side L] [--lid U] [--virtual XV] [--profile F]
//                         [--field F] [--max-l1 B] XV...
//     --reference F  the reference profiles: s, u(1/2, s)/U, v(s, 1/2)/U
//     --side L       the side of the box (default 1e-3 m), --lid U its lid speed (1e-3 m/s)
//     --virtual XV   also interpolate from the virtual (wall) particles of XV (xv_vp.dat)
//     --profile F    write the averaged SPH and the reference profiles at the sample points
//     --field F      write the last snapshot's particles: x/L, y/L, u/U, v/U, |v|/U
//     --max-l1 B     exit status 1 when the centreline L1 (both lines) exceeds B (in U)
//     XV...          f_xv files of the snapshots (f_xv_00001000.dat, ...); their f_state and
//                    f_other companions are read too
//
// At the sample points s = k/20, k = 1..19, of the vertical centreline (x = L/2, the velocity u)
// and of the horizontal one (y = L/2, v), the velocity of each snapshot is the Shepard-normalised
// SPH interpolation sum_j V_j v_j W(r, h) / sum_j V_j W(r, h), V_j = m_j / rho_j, with the cubic
// spline and the particles' h; the particles move, so the points are fixed in space. These are
// averaged over the snapshots, and the averages compared with the reference: L1 = mean |error|
// over the points, Linf = max, in units of U.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "particle_files.hpp"

namespace {

constexpr int kSamples = 19;

struct Profile {
  std::vector<double> s, u, v;
  // Linear interpolation in s (the reference grid has the sample points as nodes).
  double at(const std::vector<double>& q, double x) const {
    const auto it = std::lower_bound(s.begin(), s.end(), x);
    if (it == s.begin()) return q.front();
    if (it == s.end()) return q.back();
    const std::size_t k = static_cast<std::size_t>(it - s.begin());
    const double f = (x - s[k - 1]) / (s[k] - s[k - 1]);
    return (1.0 - f) * q[k - 1] + f * q[k];
  }
};

Profile read_profile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  Profile p;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream rec(line);
    double s, u, v;
    if (!(rec >> s >> u >> v)) throw std::runtime_error(file + ": bad line '" + line + "'");
    p.s.push_back(s);
    p.u.push_back(u);
    p.v.push_back(v);
  }
  if (p.s.size() < 2) throw std::runtime_error(file + ": no profile");
  return p;
}

// The cubic spline's shape (its normalisation cancels in Shepard's ratio).
double cubic(double q) {
  if (q < 1.0) return 2.0 / 3.0 - q * q + 0.5 * q * q * q;
  if (q < 2.0) return (2.0 - q) * (2.0 - q) * (2.0 - q) / 6.0;
  return 0.0;
}

// Shepard interpolation at (x, y) of component d of the velocity.
bool interpolate(const std::vector<const accuracy::Particles*>& sets, double x, double y,
                 double* vx, double* vy) {
  double sw = 0.0, su = 0.0, sv = 0.0;
  for (const accuracy::Particles* s : sets) {
    for (std::size_t j = 0; j < s->size(); ++j) {
      const double h = s->h[j];
      const double dx = x - s->x[2 * j], dy = y - s->x[2 * j + 1];
      const double q = std::sqrt(dx * dx + dy * dy) / h;
      if (q >= 2.0) continue;
      const double w = s->mass[j] / s->rho[j] * cubic(q) / (h * h);
      sw += w;
      su += w * s->v[2 * j];
      sv += w * s->v[2 * j + 1];
    }
  }
  if (!(sw > 0.0)) return false;
  *vx = su / sw;
  *vy = sv / sw;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string reference, virtual_file, profile_out, field_out;
  double side = 1e-3, lid = 1e-3, max_l1 = -1.0;
  std::vector<std::string> files;
  accuracy::CommandLine cl(argc, argv,
                           "accuracy_cavity_error --reference F [--side L] [--lid U] [--virtual XV]"
                           " [--profile F] [--field F] [--max-l1 B] XV...");
  while (cl.next()) {
    if (cl.is("--reference")) {
      reference = cl.value();
    } else if (cl.is("--side")) {
      side = cl.number();
    } else if (cl.is("--lid")) {
      lid = cl.number();
    } else if (cl.is("--virtual")) {
      virtual_file = cl.value();
    } else if (cl.is("--profile")) {
      profile_out = cl.value();
    } else if (cl.is("--field")) {
      field_out = cl.value();
    } else if (cl.is("--max-l1")) {
      max_l1 = cl.number();
    } else if (cl.is_option()) {
      cl.fail("unknown option " + cl.arg());
    } else {
      files.push_back(cl.arg());
    }
  }
  if (reference.empty() || files.empty()) cl.fail("a reference and at least one snapshot");
  try {
    const Profile ref = read_profile(reference);
    accuracy::Particles walls;
    if (!virtual_file.empty()) {
      walls =
          accuracy::read_particles(virtual_file, accuracy::companion_file(virtual_file, "f_state"),
                                   accuracy::companion_file(virtual_file, "f_other"));
    }
    // Sums over the snapshots of the interpolated velocities, and of their squares.
    std::vector<double> su(kSamples, 0.0), sv(kSamples, 0.0), su2(kSamples, 0.0),
        sv2(kSamples, 0.0);
    double max_speed = 0.0;
    std::size_t particles = 0;
    accuracy::Particles last;
    for (const std::string& f : files) {
      accuracy::Particles run = accuracy::read_particles(f, accuracy::companion_file(f, "f_state"),
                                                         accuracy::companion_file(f, "f_other"));
      if (run.dim != 2) throw std::runtime_error(f + ": not a 2-D run");
      particles = run.size();
      for (std::size_t j = 0; j < run.size(); ++j) {
        max_speed = std::max(max_speed, std::hypot(run.v[2 * j], run.v[2 * j + 1]));
      }
      std::vector<const accuracy::Particles*> sets = {&run};
      if (!virtual_file.empty()) sets.push_back(&walls);
      for (int k = 0; k < kSamples; ++k) {
        const double s = (k + 1) / 20.0;
        double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
        if (!interpolate(sets, 0.5 * side, s * side, &a, &b) ||
            !interpolate(sets, s * side, 0.5 * side, &c, &d)) {
          throw std::runtime_error(f + ": no particle near a sample point");
        }
        su[k] += a / lid;
        su2[k] += (a / lid) * (a / lid);
        sv[k] += d / lid;
        sv2[k] += (d / lid) * (d / lid);
      }
      last = std::move(run);
    }
    const double n = static_cast<double>(files.size());
    double l1u = 0.0, l1v = 0.0, liu = 0.0, liv = 0.0, fluct = 0.0;
    std::vector<double> mu(kSamples), mv(kSamples), ru(kSamples), rv(kSamples);
    for (int k = 0; k < kSamples; ++k) {
      const double s = (k + 1) / 20.0;
      mu[k] = su[k] / n;
      mv[k] = sv[k] / n;
      ru[k] = ref.at(ref.u, s);
      rv[k] = ref.at(ref.v, s);
      l1u += std::abs(mu[k] - ru[k]) / kSamples;
      l1v += std::abs(mv[k] - rv[k]) / kSamples;
      liu = std::max(liu, std::abs(mu[k] - ru[k]));
      liv = std::max(liv, std::abs(mv[k] - rv[k]));
      fluct = std::max(fluct, std::sqrt(std::max(0.0, su2[k] / n - mu[k] * mu[k])));
      fluct = std::max(fluct, std::sqrt(std::max(0.0, sv2[k] / n - mv[k] * mv[k])));
    }
    const double l1 = 0.5 * (l1u + l1v), li = std::max(liu, liv);
    std::printf("cavity_error: %zu snapshots, %zu particles%s\n", files.size(), particles,
                virtual_file.empty() ? "" : " and the walls");
    std::printf("centreline u(L/2, y) L1 %.6e Linf %.6e (U)\n", l1u, liu);
    std::printf("centreline v(x, L/2) L1 %.6e Linf %.6e (U)\n", l1v, liv);
    std::printf("centrelines L1 %.6e Linf %.6e (U)\n", l1, li);
    std::printf("largest standard deviation over the snapshots %.3e (U)\n", fluct);
    std::printf("largest particle speed %.6e (U)\n", max_speed / lid);
    if (!profile_out.empty()) {
      std::ofstream out(profile_out);
      out << "# s u_sph u_ref v_sph v_ref (averaged over " << files.size() << " snapshots)\n";
      for (int k = 0; k < kSamples; ++k) {
        out << (k + 1) / 20.0 << ' ' << mu[k] << ' ' << ru[k] << ' ' << mv[k] << ' ' << rv[k]
            << '\n';
      }
    }
    if (!field_out.empty()) {
      std::ofstream out(field_out);
      out << "# x/L y/L u/U v/U |v|/U (last snapshot)\n";
      for (std::size_t j = 0; j < last.size(); ++j) {
        const double u = last.v[2 * j] / lid, v = last.v[2 * j + 1] / lid;
        out << last.x[2 * j] / side << ' ' << last.x[2 * j + 1] / side << ' ' << u << ' ' << v
            << ' ' << std::hypot(u, v) << '\n';
      }
    }
    if (max_l1 >= 0.0) {
      const bool ok = l1 <= max_l1;
      std::printf("bound centrelines L1 %.6e <= %.6e: %s\n", l1, max_l1, ok ? "ok" : "FAILED");
      return ok ? 0 : 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "accuracy_cavity_error: " << e.what() << "\n";
    return 2;
  }
}
