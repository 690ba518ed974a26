// accuracy_check_run: the stability and conservation checks of the hard cases, on the files of a
// legacy_sph run.
//
//   accuracy_check_run [options] DIR
//     DIR                 the run's folder: ini_*.dat (the start) and f_*.dat (the end)
//     --snapshots F...    also check these f_xv files (numbered saves), up to the next option
//     --all-saves         also check every numbered save DIR/f_xv_*.dat (namelist series)
//     --momentum TOL      |sum m v (end) - sum m v (start)| <= TOL * sum m |v| (end), per axis
//     --energy-drift B    |E(end) - E(start)| <= B * E(start), E = sum m (e + |v|^2 / 2)
//     --max-speed S       every particle's speed <= S, at the end and in the snapshots
//     --box A B           every particle's x inside [A, B] (the end and the snapshots);
//                         --box-y C D the same for y
//     --first N           --max-speed, --box and --like apply to particles 1..N only
//     --like DIR2 TOL     particles 1..N agree with those of the run in DIR2 (its f_*.dat):
//                         |q_i - q2_i| <= TOL * max_j |q2_j| for x, v, rho, p, e (TOL 0: equal)
//
// Always: the end has as many particles as the start; every x, v, rho, p, e is finite (also in
// the snapshots); rho > 0 and e >= 0; the masses at the end are those of the start, value for
// value, so the total mass is exact. Prints the totals and the drifts, and one line per failed
// check; exit status 1 if a check fails, 2 for a usage or file error.
//
// The files hold 8 significant digits (FORMAT e14.8), so sums of m v over the files carry a
// relative error of up to about 5e-9 of sum m |v|: a momentum TOL of 1e-8 is "to the files'
// round-off", far below what a force that is not antisymmetric produces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "particle_files.hpp"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("FAILED: %s\n", what.c_str());
  }
}

// Finite values, rho > 0, e >= 0; returns the number of bad particles (the first few printed).
void check_state(const accuracy::Particles& s, const std::string& name) {
  int bad = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool finite = std::isfinite(s.rho[i]) && std::isfinite(s.p[i]) && std::isfinite(s.u[i]) &&
                  std::isfinite(s.mass[i]);
    for (int d = 0; d < s.dim; ++d) {
      finite = finite && std::isfinite(s.x[i * s.dim + d]) && std::isfinite(s.v[i * s.dim + d]);
    }
    const bool ok = finite && s.rho[i] > 0.0 && s.u[i] >= 0.0;
    if (!ok && ++bad <= 5) {
      std::printf("FAILED: %s: particle %zu: rho %g p %g e %g%s\n", name.c_str(), i + 1, s.rho[i],
                  s.p[i], s.u[i], finite ? "" : " (not finite)");
    }
  }
  if (bad > 0) {
    ++failures;
    std::printf("FAILED: %s: %d particles not finite, rho <= 0 or e < 0\n", name.c_str(), bad);
  }
}

struct Totals {
  double mass = 0.0, energy = 0.0;
  double momentum[3] = {0.0, 0.0, 0.0}, abs_momentum[3] = {0.0, 0.0, 0.0};
};

Totals totals(const accuracy::Particles& s) {
  Totals t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double v2 = 0.0;
    for (int d = 0; d < s.dim; ++d) {
      const double v = s.v[i * s.dim + d];
      v2 += v * v;
      t.momentum[d] += s.mass[i] * v;
      t.abs_momentum[d] += s.mass[i] * std::abs(v);
    }
    t.mass += s.mass[i];
    t.energy += s.mass[i] * (s.u[i] + 0.5 * v2);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  std::vector<std::string> snapshots;
  double momentum_tol = -1.0, drift_bound = -1.0, max_speed = -1.0;
  std::vector<double> box;
  bool has_box[2] = {false, false};
  std::string like;
  double like_tol = 0.0;
  long first = -1;
  bool all_saves = false;
  accuracy::CommandLine cl(
      argc, argv,
      "accuracy_check_run [--snapshots F...] [--momentum TOL] [--energy-drift B]"
      " [--all-saves] [--max-speed S] [--box A B] [--box-y C D] [--first N]"
      " [--like DIR2 TOL] DIR");
  while (cl.next()) {
    if (cl.is("--all-saves")) {
      all_saves = true;
    } else if (cl.is("--snapshots")) {
      while (cl.value_follows()) snapshots.push_back(cl.value());
    } else if (cl.is("--momentum")) {
      momentum_tol = cl.number();
    } else if (cl.is("--energy-drift")) {
      drift_bound = cl.number();
    } else if (cl.is("--max-speed")) {
      max_speed = cl.number();
    } else if (cl.is("--box")) {
      box.resize(std::max<std::size_t>(box.size(), 2), 0.0);
      box[0] = cl.number();
      box[1] = cl.number();
      has_box[0] = true;
    } else if (cl.is("--box-y")) {
      box.resize(4, 0.0);
      box[2] = cl.number();
      box[3] = cl.number();
      has_box[1] = true;
    } else if (cl.is("--like")) {
      like = cl.value();
      like_tol = cl.number();
    } else if (cl.is("--first")) {
      first = static_cast<long>(cl.number());
    } else {
      cl.positional(dir);
    }
  }
  if (dir.empty()) cl.fail("no folder");
  try {
    if (all_saves) {
      std::vector<std::string> found;
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("f_xv_", 0) == 0 && name.size() > 9 &&
            name.compare(name.size() - 4, 4, ".dat") == 0) {
          found.push_back(entry.path().string());
        }
      }
      std::sort(found.begin(), found.end());
      snapshots.insert(snapshots.end(), found.begin(), found.end());
    }
    const accuracy::Particles start = accuracy::read_initial_particles(dir);
    const accuracy::Particles end =
        accuracy::read_particles(dir + "/f_xv.dat", dir + "/f_state.dat", dir + "/f_other.dat");
    std::printf("check_run: %s: %zu particles, dim %d, %zu snapshots\n", dir.c_str(), end.size(),
                end.dim, snapshots.size());
    if (end.size() != start.size() || end.dim != start.dim) {
      std::printf("FAILED: %zu particles at the end, %zu at the start\n", end.size(), start.size());
      return 1;
    }
    check_state(end, "end");
    std::vector<accuracy::Particles> saves;
    for (const std::string& f : snapshots) {
      saves.push_back(accuracy::read_particles(f, accuracy::companion_file(f, "f_state")));
      check_state(saves.back(), f);
    }
    std::vector<const accuracy::Particles*> states = {&end};
    for (const accuracy::Particles& s : saves) states.push_back(&s);

    bool same_masses = true;
    for (std::size_t i = 0; i < end.size(); ++i)
      same_masses = same_masses && end.mass[i] == start.mass[i];
    const Totals t0 = totals(start), t1 = totals(end);
    std::printf("mass: start %.8e end %.8e, every particle's mass unchanged: %s\n", t0.mass,
                t1.mass, same_masses ? "yes" : "no");
    check(same_masses && t0.mass == t1.mass, "mass not exact");

    for (int d = 0; d < end.dim; ++d) {
      const double change = t1.momentum[d] - t0.momentum[d];
      const double scale = std::max(t1.abs_momentum[d], t0.abs_momentum[d]);
      std::printf("momentum %d: start %.6e end %.6e, change %.3e = %.3e of sum m|v|\n", d + 1,
                  t0.momentum[d], t1.momentum[d], change, scale > 0.0 ? change / scale : 0.0);
      if (momentum_tol >= 0.0) {
        check(std::abs(change) <= momentum_tol * scale,
              "momentum " + std::to_string(d + 1) + " not conserved to the tolerance");
      }
    }

    const double drift = (t1.energy - t0.energy) / std::abs(t0.energy);
    std::printf("energy: start %.8e end %.8e, relative drift %.3e\n", t0.energy, t1.energy, drift);
    if (drift_bound >= 0.0) {
      std::printf("energy drift bound %.3e\n", drift_bound);
      check(std::abs(drift) <= drift_bound, "energy drift over the bound");
    }

    const std::size_t limit =
        first > 0 ? std::min(end.size(), static_cast<std::size_t>(first)) : end.size();
    double fastest = 0.0;
    int outside = 0;
    for (const accuracy::Particles* s : states) {
      for (std::size_t i = 0; i < std::min(limit, s->size()); ++i) {
        double v2 = 0.0;
        for (int d = 0; d < s->dim; ++d) v2 += s->v[i * s->dim + d] * s->v[i * s->dim + d];
        fastest = std::max(fastest, std::sqrt(v2));
        for (int b = 0; b < 2 && b < s->dim; ++b) {
          if (!has_box[b]) continue;
          const double x = s->x[i * s->dim + b];
          if (!(x >= box[2 * b] && x <= box[2 * b + 1])) ++outside;
        }
      }
    }
    std::printf("largest speed %.6e", fastest);
    if (max_speed >= 0.0) std::printf(" (bound %.6e)", max_speed);
    std::printf(", particles outside the box %d (the end and %zu saves)\n", outside,
                states.size() - 1);
    if (max_speed >= 0.0) check(fastest <= max_speed, "a particle is faster than the bound");
    if (!box.empty()) check(outside == 0, "particles left the box");

    if (!like.empty()) {
      const accuracy::Particles other = accuracy::read_particles(
          like + "/f_xv.dat", like + "/f_state.dat", like + "/f_other.dat");
      const std::size_t n = std::min(limit, other.size());
      check(other.dim == end.dim && n > 0, "no particles to compare with " + like);
      const char* names[] = {"x", "v", "rho", "p", "e"};
      for (int q = 0; q < 5 && other.dim == end.dim; ++q) {
        const std::vector<double>& a = q == 0   ? end.x
                                       : q == 1 ? end.v
                                       : q == 2 ? end.rho
                                       : q == 3 ? end.p
                                                : end.u;
        const std::vector<double>& b = q == 0   ? other.x
                                       : q == 1 ? other.v
                                       : q == 2 ? other.rho
                                       : q == 3 ? other.p
                                                : other.u;
        const std::size_t m = q < 2 ? n * end.dim : n;
        double scale = 0.0, worst = 0.0;
        for (std::size_t i = 0; i < m; ++i) {
          scale = std::max(scale, std::abs(b[i]));
          worst = std::max(worst, std::abs(a[i] - b[i]));
        }
        std::printf(
            "like %s: particles 1..%zu, largest difference in %s %.3e (%.3e of its "
            "largest value)\n",
            like.c_str(), n, names[q], worst, scale > 0.0 ? worst / scale : 0.0);
        check(worst <= like_tol * scale, std::string("differs from ") + like + " in " + names[q]);
      }
    }
  } catch (const std::exception& e) {
    std::printf("FAILED: %s\n", e.what());
    return 2;
  }
  std::printf("check_run: %s\n", failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
