// Readers for the particle files the legacy_sph drivers write (formats in legacy_sph/README.md):
// f_xv.dat (a count, then index, x(1..dim), v(1..dim)), f_state.dat (index, mass, density,
// pressure, internal energy), f_other.dat (index, type, h), and the virtual particles' xv_vp.dat
// and state_vp.dat in the same layouts.
#ifndef ACCURACY_PARTICLE_FILES_HPP
#define ACCURACY_PARTICLE_FILES_HPP

#include <string>
#include <vector>

namespace accuracy {

/// Particles as a driver saved them. x and v hold dim values per particle (x[i * dim + d]).
struct Particles {
  int dim = 0;
  std::vector<double> x, v, mass, rho, p, u, h;
  std::vector<int> type;
  std::size_t size() const { return mass.size(); }
};

/// Reads a positions file (with its count line) and the matching state file; when other_file is
/// not empty, the types and h too. dim is found from the positions file (1, 2 or 3). Throws
/// std::runtime_error, naming the file and the line, when a file is missing, short or malformed.
Particles read_particles(const std::string& xv_file, const std::string& state_file,
                         const std::string& other_file = "");

/// Reads the initial files of a run, DIR/ini_xv.dat, ini_state.dat and ini_other.dat, which have
/// no count line (their particle count is their number of lines). Throws like read_particles.
Particles read_initial_particles(const std::string& dir);

/// The file name that goes with a positions file: "f_xv" (the last occurrence) replaced by
/// what, e.g. state_file_for("run/f_xv_00000500.dat", "f_state") == "run/f_state_00000500.dat".
/// For "xv_vp.dat" the prefix "xv" is replaced ("state_vp.dat"). Throws when neither is found.
std::string companion_file(const std::string& xv_file, const std::string& what);

}  // namespace accuracy

#endif  // ACCURACY_PARTICLE_FILES_HPP
