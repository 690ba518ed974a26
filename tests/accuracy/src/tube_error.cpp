#include "tube_error.hpp"

#include <cmath>
#include <stdexcept>

namespace accuracy {

FreeEndTube tube_case(const std::string& name) {
  const double gamma = 1.4;
  if (name == "sod") {
    return FreeEndTube(-0.6, 0.0, 0.6, GasState{1.0, 0.0, 1.0}, GasState{0.25, 0.0, 0.1795}, gamma);
  }
  if (name == "strong") {
    return FreeEndTube(-0.6, 0.0, 0.6, GasState{1.0, 0.0, 1.0}, GasState{0.25, 0.0, 1e-4}, gamma);
  }
  if (name == "123") {
    return FreeEndTube(-0.6, 0.0, 0.6, GasState{1.0, -2.0, 0.4}, GasState{1.0, 2.0, 0.4}, gamma);
  }
  throw std::invalid_argument("no tube case '" + name + "' (sod, strong, 123)");
}

std::vector<Compared> compare_particles(const FreeEndTube& tube, const Particles& run, double t,
                                        double dt) {
  if (run.dim != 1) throw std::invalid_argument("compare_particles: a 1-D run is needed");
  const double g = tube.gamma();
  std::vector<Compared> out(run.size());
  for (std::size_t i = 0; i < run.size(); ++i) {
    Compared& c = out[i];
    c.x = run.x[i];
    c.rho = run.rho[i];
    c.p = run.p[i];
    c.v = run.v[i];
    c.e = run.u[i];
    const GasState a = tube.at(run.x[i] - dt * run.v[i], t - dt);
    const GasState b = tube.at(run.x[i] - 0.5 * dt * run.v[i], t - 0.5 * dt);
    c.rho_ex = a.rho;
    c.p_ex = a.p;
    c.v_ex = b.v;
    c.e_ex = internal_energy(b, g);
  }
  return out;
}

WindowError window_error(const std::vector<Compared>& c, const Particles& run,
                         const std::string& name, double lo, double hi) {
  WindowError w;
  w.name = name;
  w.lo = lo;
  w.hi = hi;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!(c[i].x >= lo && c[i].x <= hi)) continue;
    ++w.particles;
    w.rho += std::abs(c[i].rho - c[i].rho_ex);
    w.p += std::abs(c[i].p - c[i].p_ex);
    w.v += std::abs(c[i].v - c[i].v_ex);
    w.e += std::abs(c[i].e - c[i].e_ex);
    w.rho_volume += std::abs(c[i].rho - c[i].rho_ex) * run.mass[i] / run.rho[i];
  }
  if (w.particles > 0) {
    w.rho /= w.particles;
    w.p /= w.particles;
    w.v /= w.particles;
    w.e /= w.particles;
  }
  return w;
}

std::vector<WindowError> wave_windows(const FreeEndTube& tube, double t) {
  const RiemannProblem& mid = tube.membrane();
  const double m = tube.m();
  const double end_left = tube.a() + tube.left_end().fastest() * t;
  const double end_right = tube.b() + tube.right_end().slowest() * t;
  const double left_lo = m + std::min(mid.left_head(), mid.left_tail()) * t;
  const double left_hi = m + std::max(mid.left_head(), mid.left_tail()) * t;
  const double right_lo = m + std::min(mid.right_head(), mid.right_tail()) * t;
  const double right_hi = m + std::max(mid.right_head(), mid.right_tail()) * t;
  const double contact = m + mid.u_star() * t;
  const double b0 = 0.5 * (end_left + left_lo), b1 = 0.5 * (left_hi + contact);
  const double b2 = 0.5 * (contact + right_lo), b3 = 0.5 * (right_hi + end_right);
  std::vector<WindowError> out(3);
  out[0].name = mid.left_is_shock() ? "left_shock" : "rarefaction";
  out[1].name = "contact";
  out[2].name = mid.right_is_shock() ? "shock" : "right_rarefaction";
  if (!mid.left_is_shock() && !mid.right_is_shock()) out[0].name = "left_rarefaction";
  out[0].lo = b0;
  out[0].hi = b1;
  out[1].lo = b1;
  out[1].hi = b2;
  out[2].lo = b2;
  out[2].hi = b3;
  return out;
}

}  // namespace accuracy
