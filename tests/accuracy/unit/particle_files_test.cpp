// The readers of the drivers' files: counts, dimensions, the gfortran number forms, companion
// names, and files that are short or malformed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "particle_files.hpp"

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ParticleFiles, ReadsOneDimension) {
  const std::string xv = write("f_xv.dat",
                               "           2\n"
                               "      1  -.60000002E+00  0.00000000E+00\n"
                               "      2  0.75000003E-02  -.12500000E+01\n");
  const std::string st = write("f_state.dat",
                               "      1  0.18750000E-02  0.10000000E+01  0.10000000E+01  "
                               "0.25000000E+01\n"
                               "      2  0.18750000E-02  0.25000000E+00  0.17950000E+00  "
                               "0.17950000E+01\n");
  const accuracy::Particles p = accuracy::read_particles(xv, st);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.dim, 1);
  EXPECT_DOUBLE_EQ(p.x[0], -0.60000002);
  EXPECT_DOUBLE_EQ(p.v[1], -1.25);
  EXPECT_DOUBLE_EQ(p.rho[1], 0.25);
  EXPECT_DOUBLE_EQ(p.u[0], 2.5);
}

// ini_*.dat have no count line: the count is the number of records, and NaN or Inf as gfortran
// writes them are read as such (the hard-case checks must see them).
TEST(ParticleFiles, ReadsInitialFilesWithoutCount) {
  const std::string dir = testing::TempDir() + "ini_case";
  std::remove(dir.c_str());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  std::ofstream(dir + "/ini_xv.dat") << "     1  -.60000002E+00  0.00000000E+00\n"
                                        "     2  0.75000003E-02             NaN\n";
  std::ofstream(dir + "/ini_state.dat") << "     1  0.1E-02  0.1E+01  0.1E+01  0.25E+01\n"
                                           "     2  0.1E-02  Infinity  0.1E+01  0.25E+01\n";
  std::ofstream(dir + "/ini_other.dat") << "     1   1  0.15E-01\n     2   1  0.15E-01\n";
  const accuracy::Particles p = accuracy::read_initial_particles(dir);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.dim, 1);
  EXPECT_TRUE(std::isnan(p.v[1]));
  EXPECT_TRUE(std::isinf(p.rho[1]));
  EXPECT_DOUBLE_EQ(p.h[1], 0.015);
  EXPECT_EQ(p.type[0], 1);
}

// Exponents of three digits, which FORMAT E15.8 writes without the letter E (tiny velocities far
// from the lid in the cavity), and D exponents; a sign in the mantissa's place stays an error.
TEST(ParticleFiles, ReadsThreeDigitExponents) {
  const std::string xv =
      write("e_f_xv.dat", " 1\n      1  0.36729125-101  -.25000000+120  0.1D+01  0.5d-02\n");
  const std::string st = write("e_f_state.dat", " 1 0.6E-06 0.1E+04 0.1E+00 0.357E+03\n");
  const accuracy::Particles p = accuracy::read_particles(xv, st);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p.x[0], 0.36729125e-101);
  EXPECT_DOUBLE_EQ(p.x[1], -0.25e120);
  EXPECT_DOUBLE_EQ(p.v[0], 1.0);
  EXPECT_DOUBLE_EQ(p.v[1], 0.005);
  const std::string bad = write("g_f_xv.dat", " 1\n      1  0.1E+01-5  0.1+  0.1  0.1\n");
  EXPECT_THROW(accuracy::read_particles(bad, st), std::runtime_error);
}

TEST(ParticleFiles, ReadsTwoDimensionsAndOther) {
  const std::string xv = write("b_f_xv.dat", " 1\n ****** 0.1E-03 0.2E-03 0.3E-06 -.4E-06\n");
  const std::string st = write("b_f_state.dat", " 1 0.6E-06 0.1E+04 0.1E+00 0.357E+03\n");
  const std::string ot = write("b_f_other.dat", " 1    2  0.25E-04\n");
  const accuracy::Particles p = accuracy::read_particles(xv, st, ot);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.dim, 2);
  EXPECT_DOUBLE_EQ(p.x[1], 2e-4);
  EXPECT_DOUBLE_EQ(p.v[1], -4e-7);
  EXPECT_EQ(p.type[0], 2);
  EXPECT_DOUBLE_EQ(p.h[0], 2.5e-5);
}

TEST(ParticleFiles, RejectsShortAndMalformedFiles) {
  const std::string st = write("c_f_state.dat", " 1 1 1 1 1\n");
  EXPECT_THROW(accuracy::read_particles(write("c1.dat", " 2\n 1 0.0 0.0\n"), st),
               std::runtime_error);
  EXPECT_THROW(accuracy::read_particles(write("c2.dat", " 1\n 1 0.0 zero\n"), st),
               std::runtime_error);
  EXPECT_THROW(accuracy::read_particles(write("c3.dat", "\n"), st), std::runtime_error);
  EXPECT_THROW(accuracy::read_particles(testing::TempDir() + "no_such_file", st),
               std::runtime_error);
}

TEST(ParticleFiles, CompanionNames) {
  EXPECT_EQ(accuracy::companion_file("run/f_xv_00000500.dat", "f_state"),
            "run/f_state_00000500.dat");
  EXPECT_EQ(accuracy::companion_file("f_xv.dat", "f_other"), "f_other.dat");
  EXPECT_EQ(accuracy::companion_file("a/f_xv/xv_vp.dat", "f_state"), "a/f_xv/state_vp.dat");
  EXPECT_THROW(accuracy::companion_file("data.dat", "f_state"), std::runtime_error);
}

}  // namespace
