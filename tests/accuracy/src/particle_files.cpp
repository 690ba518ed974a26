#include "particle_files.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace accuracy {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ":" << line;
  s << ": " << what;
  throw std::runtime_error(s.str());
}

// One number as Fortran writes it. An E or D edit descriptor without an exponent width drops the
// letter when the exponent has three digits: 1e-101 under E15.8 is "0.10000000-100" with "0.1" as
// mantissa; strtod stops at the sign, so such an exponent is read here. D exponents
// ("0.1D+01") are read alike.
double fortran_number(const std::string& token, const std::string& file, int line) {
  std::string text = token;
  for (char& c : text) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && (*end == '+' || *end == '-') &&
      text.find_first_of("eE") == std::string::npos) {
    char* exp_end = nullptr;
    const long exponent = std::strtol(end, &exp_end, 10);
    if (exp_end > end + 1 && *exp_end == '\0') {
      value = std::strtod((text.substr(0, static_cast<std::size_t>(end - text.c_str())) + "E" +
                           std::to_string(exponent))
                              .c_str(),
                          nullptr);
      end = exp_end;
    }
  }
  if (end == text.c_str() || *end != '\0') fail(file, line, "not a number: '" + token + "'");
  return value;
}

// Splits a record into numbers. The index field can be an overflowed "******" (FORMAT I6 beyond
// 999,999 particles); it is the first token and is never used, so only its presence counts.
std::vector<double> numbers(const std::string& text, const std::string& file, int line) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string token;
  bool first = true;
  while (in >> token) {
    if (first) {
      first = false;
      out.push_back(0.0);
      continue;
    }
    out.push_back(fortran_number(token, file, line));
  }
  return out;
}

std::ifstream open(const std::string& file) {
  std::ifstream in(file);
  if (!in) fail(file, 0, "cannot open");
  return in;
}

// Reads the records of the three files; with_count: xv_file starts with the count line, else the
// count is xv_file's number of lines.
Particles read_files(const std::string& xv_file, const std::string& state_file,
                     const std::string& other_file, bool with_count) {
  Particles out;
  std::ifstream xv = open(xv_file);
  std::string text;
  long count = -1;
  if (with_count) {
    if (!std::getline(xv, text) || !(std::istringstream(text) >> count) || count < 0) {
      fail(xv_file, 1, "no particle count on the first line");
    }
  } else {
    count = 0;
    while (std::getline(xv, text)) {
      if (!text.empty()) ++count;
    }
    xv = open(xv_file);
  }
  out.mass.reserve(count);
  for (long i = 0; i < count; ++i) {
    const int line = static_cast<int>(i) + (with_count ? 2 : 1);
    if (!std::getline(xv, text))
      fail(xv_file, line, "file ends before particle " + std::to_string(i + 1));
    const std::vector<double> rec = numbers(text, xv_file, line);
    const int dim = static_cast<int>(rec.size() - 1) / 2;
    if (rec.size() < 3 || rec.size() % 2 == 0 || dim > 3) fail(xv_file, line, "not index, x, v");
    if (out.dim == 0) out.dim = dim;
    if (dim != out.dim) fail(xv_file, line, "a different dimension from the first record");
    for (int d = 0; d < dim; ++d) {
      out.x.push_back(rec[1 + d]);
      out.v.push_back(rec[1 + dim + d]);
    }
    out.mass.push_back(0.0);
  }
  std::ifstream st = open(state_file);
  for (long i = 0; i < count; ++i) {
    const int line = static_cast<int>(i) + 1;
    if (!std::getline(st, text))
      fail(state_file, line, "file ends before particle " + std::to_string(i + 1));
    const std::vector<double> rec = numbers(text, state_file, line);
    if (rec.size() != 5) fail(state_file, line, "not index, mass, density, pressure, energy");
    out.mass[i] = rec[1];
    out.rho.push_back(rec[2]);
    out.p.push_back(rec[3]);
    out.u.push_back(rec[4]);
  }
  if (!other_file.empty()) {
    std::ifstream ot = open(other_file);
    for (long i = 0; i < count; ++i) {
      const int line = static_cast<int>(i) + 1;
      if (!std::getline(ot, text)) fail(other_file, line, "file ends early");
      const std::vector<double> rec = numbers(text, other_file, line);
      if (rec.size() != 3) fail(other_file, line, "not index, type, h");
      out.type.push_back(static_cast<int>(rec[1]));
      out.h.push_back(rec[2]);
    }
  }
  return out;
}

}  // namespace

Particles read_particles(const std::string& xv_file, const std::string& state_file,
                         const std::string& other_file) {
  return read_files(xv_file, state_file, other_file, true);
}

Particles read_initial_particles(const std::string& dir) {
  return read_files(dir + "/ini_xv.dat", dir + "/ini_state.dat", dir + "/ini_other.dat", false);
}

std::string companion_file(const std::string& xv_file, const std::string& what) {
  const std::size_t slash = xv_file.find_last_of('/');
  const std::size_t base = slash == std::string::npos ? 0 : slash + 1;
  std::string name = xv_file.substr(base);
  const std::size_t at = name.rfind("f_xv");
  if (at != std::string::npos) {
    name.replace(at, 4, what);
  } else if (name.compare(0, 2, "xv") == 0) {
    // xv_vp.dat -> state_vp.dat: "what" is the f_ name, so drop its "f_".
    name.replace(0, 2, what.compare(0, 2, "f_") == 0 ? what.substr(2) : what);
  } else {
    throw std::runtime_error(xv_file + ": not an f_xv or xv file name");
  }
  return xv_file.substr(0, base) + name;
}

}  // namespace accuracy
