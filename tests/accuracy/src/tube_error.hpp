// Shock-tube errors of an SPH run against the exact solution (FreeEndTube): particle-averaged L1
// norms of density, pressure, velocity and internal energy over a window, and per wave.
#ifndef ACCURACY_TUBE_ERROR_HPP
#define ACCURACY_TUBE_ERROR_HPP

#include <string>
#include <vector>

#include "particle_files.hpp"
#include "riemann.hpp"

namespace accuracy {

/// The initial states and the tube of a case: "sod" (the book's), "strong" (right p = 1e-4),
/// "123" (Toro's double rarefaction). Throws std::invalid_argument for another name.
FreeEndTube tube_case(const std::string& name);

/// The L1 errors over one window.
struct WindowError {
  std::string name;
  double lo = 0.0, hi = 0.0;
  int particles = 0;
  double rho = 0.0, p = 0.0, v = 0.0, e = 0.0;  // particle-averaged L1 (1/N_W) sum |q_i - q(x_i)|
  double rho_volume = 0.0;  // volume-weighted L1 of rho, sum |rho_i - rho(x_i)| m_i / rho_i
};

/// The exact values a particle is compared with. The drivers save x at t, v and u half a step
/// earlier, and rho and p from the density of the step's start, one step earlier (see
/// legacy_sph/README.md): with dt > 0 each quantity is compared at its own time, at the place the
/// particle had then (x - dt v, x - dt v / 2; the drift is x_new = x_old + dt v exactly); with
/// dt = 0 all at (x, t).
struct Compared {
  double x = 0.0;
  double rho = 0.0, p = 0.0, v = 0.0, e = 0.0;              // SPH
  double rho_ex = 0.0, p_ex = 0.0, v_ex = 0.0, e_ex = 0.0;  // exact
};
std::vector<Compared> compare_particles(const FreeEndTube& tube, const Particles& run, double t,
                                        double dt);

/// L1 over the particles with lo <= x <= hi.
WindowError window_error(const std::vector<Compared>& c, const Particles& run,
                         const std::string& name, double lo, double hi);

/// The per-wave windows at time t: the region between the end fans split at the midpoints
/// between neighbouring waves, into the left wave, the contact and the right wave (named after
/// their kind, e.g. "rarefaction", "contact", "shock").
std::vector<WindowError> wave_windows(const FreeEndTube& tube, double t);

}  // namespace accuracy

#endif  // ACCURACY_TUBE_ERROR_HPP
