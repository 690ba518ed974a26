// accuracy_tube_error: the L1 errors of a shock-tube run against the exact Riemann solution with
// Liu's free ends.
//
//   accuracy_tube_error [options] DIR
//     DIR            the run's output folder (f_xv.dat, f_state.dat)
//     --case NAME    sod (default), strong or 123: the initial states (tube_error.hpp)
//     --time T       the time of the files (required)
//     --dt DT        the run's time step: each quantity is compared at its own time level
//                    (default 0: everything at T)
//     --window A B   the window of the "all" line (default: sod [-0.35, 0.38], the others the
//                    region between the end fans, 0.02 inside)
//     --max Q=B,...  fail (exit status 1) when the "all" L1 of Q (rho, p, v, e) exceeds B
//     --profile F    write the particles with their exact values to F
//     --exact F      write the exact solution at T on a fine grid to F
//
// Prints one line per window: its name, bounds and particle count, and the L1 norms.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "command_line.hpp"
#include "tube_error.hpp"

namespace {

void print(const accuracy::WindowError& w) {
  std::printf(
      "window %-17s %9.5f %9.5f particles %6d L1 rho %.6e p %.6e v %.6e e %.6e"
      " rho_volume %.6e\n",
      w.name.c_str(), w.lo, w.hi, w.particles, w.rho, w.p, w.v, w.e, w.rho_volume);
}

}  // namespace

int main(int argc, char** argv) {
  std::string name = "sod", dir, profile, exact, bounds;
  double t = -1.0, dt = 0.0, lo = 0.0, hi = 0.0;
  bool window = false;
  accuracy::CommandLine cl(argc, argv,
                           "accuracy_tube_error [--case sod|strong|123] --time T [--dt DT]"
                           " [--window A B] [--max rho=B,...] [--profile F] [--exact F] DIR");
  while (cl.next()) {
    if (cl.is("--case")) {
      name = cl.value();
    } else if (cl.is("--time")) {
      t = cl.number();
    } else if (cl.is("--dt")) {
      dt = cl.number();
    } else if (cl.is("--window")) {
      lo = cl.number();
      hi = cl.number();
      window = true;
    } else if (cl.is("--max")) {
      bounds = cl.value();
    } else if (cl.is("--profile")) {
      profile = cl.value();
    } else if (cl.is("--exact")) {
      exact = cl.value();
    } else {
      cl.positional(dir);
    }
  }
  if (dir.empty()) cl.fail("no folder");
  if (!(t > 0.0)) cl.fail("--time must be given and positive");
  try {
    const accuracy::FreeEndTube tube = accuracy::tube_case(name);
    if (t > tube.valid_until()) {
      std::cerr << "accuracy_tube_error: at t = " << t << " the waves of the free ends meet those"
                << " of the membrane (from t = " << tube.valid_until() << ")\n";
      return 2;
    }
    const accuracy::Particles run =
        accuracy::read_particles(dir + "/f_xv.dat", dir + "/f_state.dat");
    const std::vector<accuracy::Compared> c = accuracy::compare_particles(tube, run, t, dt);
    std::vector<accuracy::WindowError> waves = accuracy::wave_windows(tube, t);
    if (!window) {
      if (name == "sod") {
        lo = -0.35;
        hi = 0.38;
      } else {
        lo = tube.a() + tube.left_end().fastest() * t + 0.02;
        hi = tube.b() + tube.right_end().slowest() * t - 0.02;
      }
    }
    std::printf("tube_error: case %s, t %.6g, dt %.6g, particles %zu\n", name.c_str(), t, dt,
                run.size());
    const accuracy::WindowError all = accuracy::window_error(c, run, "all", lo, hi);
    print(all);
    for (const accuracy::WindowError& w : waves) {
      print(accuracy::window_error(c, run, w.name, w.lo, w.hi));
    }
    if (!profile.empty()) {
      std::ofstream out(profile);
      out << "# x rho rho_exact p p_exact v v_exact e e_exact\n";
      out.precision(10);
      for (const accuracy::Compared& q : c) {
        out << q.x << ' ' << q.rho << ' ' << q.rho_ex << ' ' << q.p << ' ' << q.p_ex << ' ' << q.v
            << ' ' << q.v_ex << ' ' << q.e << ' ' << q.e_ex << '\n';
      }
    }
    if (!exact.empty()) {
      std::ofstream out(exact);
      out << "# x rho p v e (exact, t = " << t << ")\n";
      out.precision(10);
      const double x0 = tube.a() + tube.left_end().slowest() * t - 0.02;
      const double x1 = tube.b() + tube.right_end().fastest() * t + 0.02;
      const int points = 6000;
      for (int k = 0; k <= points; ++k) {
        const double x = x0 + (x1 - x0) * k / points;
        const accuracy::GasState s = tube.at(x, t);
        out << x << ' ' << s.rho << ' ' << s.p << ' ' << s.v << ' '
            << accuracy::internal_energy(s, tube.gamma()) << '\n';
      }
    }
    // Bounds on the "all" window: rho=0.01,p=0.02 ...
    int failed = 0;
    std::stringstream list(bounds);
    std::string item;
    while (std::getline(list, item, ',')) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) cl.fail("--max takes q=bound,...");
      const std::string q = item.substr(0, eq);
      const double bound = cl.parse_number(item.substr(eq + 1));
      const std::map<std::string, double> values = {
          {"rho", all.rho}, {"p", all.p}, {"v", all.v}, {"e", all.e}};
      const auto found = values.find(q);
      if (found == values.end()) cl.fail("--max: no quantity " + q);
      const bool ok = found->second <= bound;
      std::printf("bound L1 %s %.6e <= %.6e: %s\n", q.c_str(), found->second, bound,
                  ok ? "ok" : "FAILED");
      if (!ok) ++failed;
    }
    if (all.particles < 10) {
      std::printf("fewer than 10 particles in the window\n");
      return 1;
    }
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "accuracy_tube_error: " << e.what() << "\n";
    return 2;
  }
}
