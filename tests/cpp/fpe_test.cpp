// The finder under floating-point traps, as a Fortran program built with
// -ffpe-trap=invalid,zero,overflow runs it: no input on which the legacy direct_find raises
// none of these exceptions may make the library raise one (a trap is a SIGFPE, which kills the
// process; this suite has its own executable so that the crash stays contained).
//
// Which exceptions the legacy code raises is decided by a literal transcription of direct_find
// and kernel.f below (the branches of the Fortran, so r is divided by only where it is > 0), run
// with traps off. A case whose legacy kernel raises an exception (e.g. 15/(7 pi h h) with h*h = 0)
// runs in pairs-only mode, where only the pair test is legacy arithmetic. Every case is checked
// against the brute-force oracle on every instruction set the CPU supports, on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "bgrid/pair_finder.hpp"
#include "simd_isa.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;

constexpr int kTraps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// Traps on for the whole executable, before any thread of the OpenMP pool exists: threads
// inherit the floating-point environment of the thread that creates them.
class TrapEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { ASSERT_NE(feenableexcept(kTraps), -1); }
};
const ::testing::Environment* const g_traps =
    ::testing::AddGlobalTestEnvironment(new TrapEnvironment);

// Runs f with traps off and returns the exceptions it raised; restores the traps.
template <class F>
int exceptions_of(F&& f) {
  fenv_t saved;
  feholdexcept(&saved);  // clears the flags and turns every trap off
  f();
  const int raised = fetestexcept(kTraps);
  fesetenv(&saved);
  return raised;
}

// legacy_sph's kernel.f, statement by statement (its results are not compared here; the C++
// kernel is compared with the Fortran one bit for bit elsewhere). Only the operations matter.
void legacy_kernel(int dim, int skf, double r, const double* dx, double hsml, double& w,
                   double* dwdx) {
  const double pi = static_cast<float>(3.14159265358979323846);
  const double q = r / hsml;
  double factor = 0.0;
  w = 0.0;
  for (int i = 0; i < dim; ++i) dwdx[i] = 0.0;
  if (skf == 1) {
    if (dim == 1) factor = 1.0 / hsml;
    if (dim == 2) factor = 15.0 / (7.0 * pi * hsml * hsml);
    if (dim == 3) factor = 3.0 / (2.0 * pi * hsml * hsml * hsml);
    if (q >= 0 && q <= 1.0) {
      w = factor * (static_cast<double>(2.0f / 3.0f) - q * q + q * q * q / 2.0);
      for (int i = 0; i < dim; ++i) dwdx[i] = factor * (-2.0 + 1.5 * q) / (hsml * hsml) * dx[i];
    } else if (q > 1.0 && q <= 2) {
      w = factor * 1.0 / 6.0 * (2.0 - q) * (2.0 - q) * (2.0 - q);
      for (int i = 0; i < dim; ++i)
        dwdx[i] = -factor * 1.0 / 6.0 * 3.0 * (2.0 - q) * (2.0 - q) / hsml * (dx[i] / r);
    }
  } else if (skf == 2) {
    double hd = 1.0;
    for (int d = 0; d < dim; ++d) hd = hd * hsml;
    factor = 1.0 / (hd * std::pow(pi, dim / 2.0));
    if (q >= 0 && q <= 3) {
      w = factor * std::exp(-q * q);
      for (int i = 0; i < dim; ++i) dwdx[i] = w * (-2.0 * dx[i] / hsml / hsml);
    }
  } else {
    if (dim == 1) factor = 1.0 / (120.0 * hsml);
    if (dim == 2) factor = 7.0 / (478.0 * pi * hsml * hsml);
    if (dim == 3) factor = 1.0 / (120.0 * pi * hsml * hsml * hsml);
    auto p5 = [](double v) { return (v * v) * (v * (v * v)); };
    auto p4 = [](double v) { return (v * v) * (v * v); };
    if (q >= 0 && q <= 1) {
      w = factor * (p5(3 - q) - 6 * p5(2 - q) + 15 * p5(1 - q));
      for (int i = 0; i < dim; ++i)
        dwdx[i] = factor * ((-120 + 120 * q - 50 * q * q) / (hsml * hsml) * dx[i]);
    } else if (q > 1 && q <= 2) {
      w = factor * (p5(3 - q) - 6 * p5(2 - q));
      for (int i = 0; i < dim; ++i)
        dwdx[i] = factor * (-5 * p4(3 - q) + 30 * p4(2 - q)) / hsml * (dx[i] / r);
    } else if (q > 2 && q <= 3) {
      w = factor * p5(3 - q);
      for (int i = 0; i < dim; ++i) dwdx[i] = factor * (-5 * p4(3 - q)) / hsml * (dx[i] / r);
    }
  }
}

// The exceptions direct_find raises on s: of its pair test alone, and with the kernel too.
struct LegacyExceptions {
  int pairs = 0;
  int kernel = 0;
};

LegacyExceptions legacy_exceptions(const PointSet& s, int skf) {
  volatile double sink = 0.0;
  auto run = [&](bool with_kernel) {
    const int scale_k = skf == 1 ? 2 : 3;
    double total = 0.0;
    for (int i = 0; i < s.n - 1; ++i) {
      for (int j = i + 1; j < s.n; ++j) {
        double dx[3], driac = 0.0;
        for (int d = 0; d < s.dim; ++d) {
          dx[d] = s.x[i * s.dim + d] - s.x[j * s.dim + d];
          driac = driac + dx[d] * dx[d];
        }
        const double mhsml = s.h.size() == 1 ? s.h[0] : (s.h[i] + s.h[j]) / 2.0;
        if (std::sqrt(driac) < scale_k * mhsml) {
          total += 1.0;
          if (with_kernel) {
            double w, dwdx[3];
            legacy_kernel(s.dim, skf, std::sqrt(driac), dx, mhsml, w, dwdx);
            total += w;
            for (int d = 0; d < s.dim; ++d) total += dwdx[d];
          }
        }
      }
    }
    sink = total;
  };
  LegacyExceptions e;
  e.pairs = exceptions_of([&] { run(false); });
  e.kernel = exceptions_of([&] { run(true); });
  (void)sink;
  return e;
}

PointSet points(int dim, std::vector<double> x, std::vector<double> h) {
  PointSet s;
  s.dim = dim;
  s.n = static_cast<int>(x.size()) / dim;
  s.x = std::move(x);
  s.h = std::move(h);
  return s;
}

// Makes every k-th particle coincide with the one before it, and the first `group` coincide.
void add_coincident(PointSet& s, int k, int group) {
  for (int j = k; j < s.n; j += k)
    for (int d = 0; d < s.dim; ++d) s.x[j * s.dim + d] = s.x[(j - 1) * s.dim + d];
  for (int j = 1; j < group && j < s.n; ++j)
    for (int d = 0; d < s.dim; ++d) s.x[j * s.dim + d] = s.x[d];
}

enum class Mode { kKernel, kPairsOnly };

// Runs the finder on s with traps on, for every kernel, instruction set, thread count and a few
// divisions, against the oracle. `want_kernel`: the legacy kernel must be exception-free on s
// (so that the case really exercises the kernels), else pairs-only is enough. Returns the number
// of kernels checked with their values (the rest in pairs-only mode).
int check(const PointSet& s, const std::string& what, bool want_kernel = true) {
  int with_values = 0;
  const int best = static_cast<int>(bgrid::detail::detected_isa());
  for (int skf = 1; skf <= 3; ++skf) {
    const LegacyExceptions legacy = legacy_exceptions(s, skf);
    EXPECT_EQ(legacy.pairs, 0) << what << ": the legacy pair test itself raises";
    if (legacy.pairs != 0) return with_values;
    const Mode mode = legacy.kernel == 0 ? Mode::kKernel : Mode::kPairsOnly;
    if (want_kernel) {
      EXPECT_EQ(mode, Mode::kKernel) << what << ", skf " << skf << ": the legacy kernel raises";
    }
    const bool with_kernel = mode == Mode::kKernel;
    with_values += with_kernel;
    PairListData want;
    exceptions_of([&] { want = bgrid_test::brute_force(s, skf, with_kernel); });
    for (int isa = 0; isa <= best; ++isa) {
      bgrid::detail::force_isa(isa);
      for (int threads : {1, 2}) {
        for (int divisions : {0, 1, 5, 1000}) {
          if (divisions == 1 && s.n > 5000) continue;  // all n^2/2 candidates: slow, not new
          bgrid::PairFinder finder;
          finder.set_threads(threads);
          finder.set_pairs_only(!with_kernel);
          const int div[3] = {divisions, divisions, divisions};
          finder.set_divisions(s.dim, div);
          const std::string where = what + ", skf " + std::to_string(skf) + ", isa " +
                                    std::to_string(isa) + ", threads " + std::to_string(threads) +
                                    ", divisions " + std::to_string(divisions) +
                                    (with_kernel ? "" : ", pairs only");
          const PairListData got = bgrid_test::run_finder(finder, s, skf, want.niac, with_kernel);
          expect_same_pairs(want, got, where);
          // Any order with automatic divisions is the run search (run_grid.hpp), under the
          // same traps.
          if (divisions != 0) continue;
          finder.set_order(bgrid::PairFinder::Order::kAny);
          expect_same_pairs(
              want,
              bgrid_test::sorted_into_canonical_order(
                  bgrid_test::run_finder(finder, s, skf, want.niac, with_kernel), s.dim),
              where + ", any order");
        }
      }
    }
    bgrid::detail::force_isa(-1);
  }
  return with_values;
}

TEST(FloatingPointTraps, TheTrapsAreOn) {
  EXPECT_EQ(fegetexcept() & kTraps, kTraps);
}

TEST(FloatingPointTraps, AllParticlesCoincident) {
  for (int dim = 1; dim <= 3; ++dim)
    for (int n : {2, 3, 40, 301})
      check(points(dim, std::vector<double>(n * dim, 0.25), {0.1}),
            "all coincident, dim " + std::to_string(dim) + ", n " + std::to_string(n));
}

TEST(FloatingPointTraps, SomeParticlesCoincident) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 500, 1.0, dim == 1 ? 0.003 : 0.04, 40 + dim);
    add_coincident(s, 3, 9);
    check(s, "some coincident, dim " + std::to_string(dim));
  }
}

TEST(FloatingPointTraps, VariableH) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 500, 1.0, dim == 1 ? 0.003 : 0.04, 50 + dim);
    add_coincident(s, 4, 7);
    bgrid_test::vary_h(s, 0.5, 1.5, 60 + dim);
    check(s, "variable h, dim " + std::to_string(dim));
  }
}

TEST(FloatingPointTraps, CoordinatesOffsetBy1e8) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 400, 1.0, dim == 1 ? 0.004 : 0.05, 70 + dim);
    add_coincident(s, 5, 4);
    for (double& v : s.x) v += 1e8;
    check(s, "offset 1e8, dim " + std::to_string(dim));
  }
}

// Coordinates near 1e160 with a spread of 1e152 (distinct doubles near 1e170 and beyond differ
// by so much that the legacy r2 overflows): the legacy squares only differences, while a
// candidate lane that subtracted 0 from x_i would square 1e160. And coincident particles at
// 1e300, where only r2 = 0 is safe.
TEST(FloatingPointTraps, LargeCoordinatesWithSmallSpread) {
  for (int dim = 1; dim <= 3; ++dim) {
    PointSet s = bgrid_test::random_box(dim, 300, 1.0, dim == 1 ? 0.004 : 0.05, 80 + dim);
    add_coincident(s, 6, 3);
    for (double& v : s.x) v = 1e160 + v * 1e152;
    s.h[0] *= 1e152;
    check(s, "near 1e160, dim " + std::to_string(dim), false);
    check(points(dim, std::vector<double>(50 * dim, -1e300), {1.0}),
          "coincident at -1e300, dim " + std::to_string(dim), false);
  }
}

// Coordinates and h scaled together by tiny and huge factors. Where the legacy kernel itself
// raises (its normalisation divides by h*h or h*h*h), the pairs are checked without it.
TEST(FloatingPointTraps, TinyAndHugeCoordinatesAndH) {
  int with_values = 0;
  for (double scale : {1e-300, 1e-150, 1e-100, 1e-30, 1e30, 1e100, 1e150}) {
    for (int dim = 1; dim <= 3; ++dim) {
      PointSet s =
          bgrid_test::random_box(dim, 300, scale, scale * (dim == 1 ? 0.004 : 0.05), 90 + dim);
      add_coincident(s, 7, 5);
      with_values +=
          check(s, "scale " + std::to_string(scale) + ", dim " + std::to_string(dim), false);
    }
  }
  // Of the 63 (scale, dim, skf), those whose legacy kernel is exception-free (most of them) ran
  // with kernel values.
  EXPECT_GE(with_values, 40);
}

// Tiny or huge h on coordinates of order 1: no pairs at all, or every pair.
TEST(FloatingPointTraps, TinyAndHugeHOnUnitCoordinates) {
  for (double h : {1e-300, 1e-150, 1e150}) {
    for (int dim = 1; dim <= 3; ++dim) {
      PointSet s = bgrid_test::random_box(dim, 200, 1.0, h, 100 + dim);
      add_coincident(s, 9, 3);
      check(s, "h " + std::to_string(h) + ", dim " + std::to_string(dim), false);
      bgrid_test::vary_h(s, 0.5, 1.5, 110 + dim);
      check(s, "variable h " + std::to_string(h) + ", dim " + std::to_string(dim), false);
    }
  }
}

TEST(FloatingPointTraps, ZeroExtentInOneAxis) {
  for (int dim = 2; dim <= 3; ++dim) {
    for (int axis = 0; axis < dim; ++axis) {
      PointSet s = bgrid_test::random_box(dim, 400, 1.0, 0.04, 120 + dim);
      for (int j = 0; j < s.n; ++j) s.x[j * dim + axis] = 0.5;
      add_coincident(s, 5, 6);
      check(s, "zero extent in axis " + std::to_string(axis + 1) + ", dim " + std::to_string(dim));
    }
  }
}

TEST(FloatingPointTraps, ZeroOneAndTwoParticles) {
  for (int dim = 1; dim <= 3; ++dim) {
    check(points(dim, {}, {0.1}), "n 0, dim " + std::to_string(dim));
    check(points(dim, std::vector<double>(dim, 0.3), {0.1}), "n 1, dim " + std::to_string(dim));
    check(points(dim, std::vector<double>(2 * dim, 0.3), {0.1}),
          "n 2 coincident, dim " + std::to_string(dim));
    std::vector<double> apart(2 * dim, 0.3);
    apart[dim] = 0.35;
    check(points(dim, apart, {0.1}), "n 2 apart, dim " + std::to_string(dim));
    check(points(dim, std::vector<double>(2 * dim, 0.3), {0.1, 0.2}),
          "n 2 coincident, per-particle h, dim " + std::to_string(dim));
  }
}

// Large enough for the parallel search and grid (2 threads), with coincident pairs throughout.
TEST(FloatingPointTraps, ParallelPathsWithCoincidentParticles) {
  PointSet s = bgrid_test::lattice(2, 150, 0.01, 0.01);
  add_coincident(s, 2, 16);
  check(s, "parallel 2-D lattice");
}

}  // namespace
