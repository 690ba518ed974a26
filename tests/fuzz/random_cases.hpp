// The random cases of the differential fuzzer: point sets, smoothing lengths and their scales,
// drawn from a generator whose sequence is fixed by (seed, case) on every platform.
#ifndef BGRID_TESTS_FUZZ_RANDOM_CASES_HPP
#define BGRID_TESTS_FUZZ_RANDOM_CASES_HPP

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace bgrid_fuzz {

/// The case generator. std::mt19937_64 is specified bit for bit by the standard; the
/// distributions of <random> are not, so the draws are made here from its raw output, and a
/// reproducer prints the same case with every standard library.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t case_index) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(case_index),
                      static_cast<std::uint32_t>(case_index >> 32), 0x62677269u};
    engine_.seed(seq);
  }
  std::uint64_t bits() { return engine_(); }
  /// Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (the modulo bias is far below anything a case depends on).
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(span == 0 ? engine_() : engine_() % span);
  }
  bool chance(double p) { return uniform() < p; }
  /// One of the values, uniformly.
  template <typename T>
  T pick(std::initializer_list<T> values) {
    return *(values.begin() + integer(0, static_cast<std::int64_t>(values.size()) - 1));
  }
  /// A standard normal deviate (Box-Muller); only the shape of a cluster depends on it.
  double normal() {
    const double u = 1.0 - uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

/// One point set with its smoothing lengths, ready for bgrid_find: x(dim, n) and h(nh), each
/// followed by `pad` more entries (the Fortran x(dim, maxn) with n < maxn), which hold NaN and
/// Inf that the finder must never read.
struct PointCase {
  int dim = 1;
  int n = 0;
  int nh = 1;
  std::vector<double> x;  ///< dim * n values, then dim * pad more
  std::vector<double> h;  ///< nh values, then pad more
  std::string what;       ///< a short description for the failure report
  /// 1-D, numbered in ascending order, one h (nh = 1, or n equal ones): the sweep oracle
  /// applies (see sweep_oracle in fuzz_c_api.cpp).
  bool sorted_line = false;
};

namespace detail {

inline void append(std::string& s, const std::string& part) {
  if (!s.empty()) s += ", ";
  s += part;
}

inline std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The expected neighbours of one particle within `ratio` spacings, for the density cap.
inline double ball(int dim, double ratio) {
  if (dim == 1) return 2.0 * ratio;
  if (dim == 2) return 3.14159 * ratio * ratio;
  return 4.18879 * ratio * ratio * ratio;
}

/// A lattice of `side` points per axis with the given spacing, first axis fastest; the first n.
inline void lattice(int dim, int n, int side, double spacing, std::vector<double>& x) {
  for (int k = 0; k < n; ++k) {
    int rest = k;
    for (int d = 0; d < dim; ++d) {
      x[static_cast<std::size_t>(k) * dim + d] = (rest % side) * spacing;
      rest /= side;
    }
  }
}

/// Moves each coordinate by a few units in the last place, so that lattice pairs that sit on
/// the cutoff fall on either side of it.
inline void ulp_jitter(Rng& rng, std::vector<double>& x, int ulps) {
  for (double& v : x) {
    const std::int64_t steps = rng.integer(-ulps, ulps);
    for (std::int64_t s = 0; s < std::abs(steps); ++s)
      v = std::nextafter(v, steps > 0 ? HUGE_VAL : -HUGE_VAL);
  }
}

}  // namespace detail

inline std::string format_sorted(bool lattice, double h, double offset, int nh) {
  std::string s = lattice ? "sorted 1-D lattice" : "sorted 1-D uniform";
  detail::append(s, "h " + detail::fmt(h) + (nh == 1 ? " (one h)" : " (n equal h)"));
  if (offset != 0.0) detail::append(s, "offset " + detail::fmt(offset));
  return s;
}

/// The size classes: most cases are small so that many run per second; a few are large.
inline int draw_n(Rng& rng, int dim, bool large) {
  double u = rng.uniform();
  if (large) u = 0.999;
  if (u < 0.04) return static_cast<int>(rng.integer(0, 3));
  if (u < 0.62) return static_cast<int>(rng.integer(4, 64));
  if (u < 0.92) return static_cast<int>(rng.integer(65, 800));
  if (u < 0.9985) return static_cast<int>(rng.integer(801, 6000));
  // Tens of thousands: past the thresholds of the parallel search (20,000) and, in 1-D and 2-D,
  // of the parallel bounding box and grid (50,000). The brute force takes seconds here.
  const int top = dim == 1 ? 65000 : (dim == 2 ? 40000 : 30000);
  return static_cast<int>(rng.integer(20000, top));
}

/**
 * A 1-D set of n particles numbered in ascending order with one h: uniform, or a lattice of
 * spacing 1 with h on the cutoff, optionally with duplicates. Sized for the streaming stores
 * (from 2^17 particles) when `huge`, which the O(N^2) brute force cannot reach in seconds.
 */
inline PointCase draw_sorted_line(Rng& rng, bool huge, int skf) {
  PointCase c;
  c.dim = 1;
  c.sorted_line = true;
  c.n = static_cast<int>(huge ? rng.integer(1 << 17, 200000) : rng.integer(0, 3000));
  const int scale_k = skf == 1 ? 2 : 3;
  const bool lattice = rng.chance(0.5);
  c.x.resize(c.n);
  double h = 0.0;
  if (lattice) {
    for (int i = 0; i < c.n; ++i) c.x[i] = i;
    h = static_cast<double>(rng.integer(1, 12)) / (2.0 * scale_k);
    h = std::ldexp(std::round(std::ldexp(h, 3)), -3);
  } else {
    for (double& v : c.x) v = rng.uniform(0.0, c.n);
    std::sort(c.x.begin(), c.x.end());
    h = rng.uniform(0.2, 12.0) / scale_k;
  }
  if (rng.chance(0.3) && c.n > 1) {
    // Runs of equal coordinates, which keep the order.
    for (int i = 1; i < c.n; ++i)
      if (rng.chance(0.1)) c.x[i] = c.x[i - 1];
  }
  const double offset = rng.pick({0.0, 0.0, 1e8, -1e6});
  for (double& v : c.x) v += offset;
  c.nh = rng.chance(0.5) ? 1 : c.n;
  if (c.n == 0) c.nh = 1;
  c.h.assign(c.nh, h);
  c.what = format_sorted(lattice, h, offset, c.nh);
  return c;
}

/**
 * Draws a point set and its smoothing lengths.
 *
 * The coordinates are made in units of a typical spacing (1), the smoothing lengths as
 * multiples of it, and then both are scaled together (by 2^k, which keeps every cutoff decision,
 * or by 10^k, which rounds anew) and the coordinates shifted (by up to 1e8, or more).
 */
inline PointCase draw_points(Rng& rng, int dim, int n, int skf) {
  PointCase c;
  c.dim = dim;
  const int scale_k = skf == 1 ? 2 : 3;
  std::string& what = c.what;

  // The kind of set; some kinds cap the density (all pairs interact) and hence n.
  enum Kind {
    kUniform,
    kLattice,
    kJittered,
    kUlpJitter,
    kCluster,
    kDuplicates,
    kCoincident,
    kLine,
    kPlane,
    kKinds
  };
  static const char* const kNames[kKinds] = {"uniform",
                                             "lattice",
                                             "jittered lattice",
                                             "lattice with ulp jitter",
                                             "cluster with outliers",
                                             "duplicates",
                                             "all coincident",
                                             "line",
                                             "plane"};
  int kind = static_cast<int>(rng.integer(0, kKinds - 1));
  if (kind == kPlane && dim < 3) kind = kLine;
  if (kind == kLine && dim == 1) kind = kUniform;
  const bool lattice_like = kind == kLattice || kind == kJittered || kind == kUlpJitter;

  // The smoothing length in spacings: ordinary, exactly on a lattice cutoff (a dyadic multiple
  // of the spacing, so that scale_k * hbar is exact), tiny (no pairs but duplicates) or huge
  // (every pair interacts).
  const double max_ratio = dim == 1 ? 12.0 : (dim == 2 ? 4.0 : 2.6);
  enum HKind { kOrdinary, kOnCutoff, kTiny, kHuge, kHKinds };
  int hkind = static_cast<int>(rng.pick({kOrdinary, kOrdinary, kOnCutoff, kTiny, kHuge}));
  if (hkind == kOnCutoff && !lattice_like) hkind = kOrdinary;
  double h0 = 1.0;
  switch (hkind) {
    case kOrdinary:
      h0 = rng.uniform(0.2, max_ratio) / scale_k;
      break;
    case kOnCutoff: {
      // scale_k * h = k/2 spacings for a small k, all exact.
      const int top = static_cast<int>(2.0 * max_ratio);
      h0 = static_cast<double>(rng.integer(1, top)) / (2.0 * scale_k);
      h0 = std::ldexp(std::round(std::ldexp(h0, 3)), -3);  // dyadic
      if (h0 * scale_k > max_ratio) h0 = 0.5;
      break;
    }
    case kTiny:
      h0 = std::pow(10.0, rng.uniform(-12.0, -2.0));
      break;
    default:
      h0 = std::pow(10.0, rng.uniform(1.0, 6.0)) * std::pow(std::max(n, 1), 1.0 / dim);
      break;
  }

  // The scale of the whole set, drawn first: below about 1e-140 the squared differences of
  // neighbours underflow to 0, so that every pair may interact (and n is capped like that of
  // the dense sets).
  const double u = rng.uniform();
  double scale = 1.0;
  if (u < 0.15) {
    scale = std::ldexp(1.0, static_cast<int>(rng.integer(-60, 60)));
  } else if (u < 0.25) {
    scale = std::pow(10.0, static_cast<double>(rng.integer(-6, 6)));
  } else if (u < 0.29) {
    // Tiny: squared differences near or below the smallest normal double.
    scale = std::pow(10.0, rng.uniform(-170.0, -140.0));
  } else if (u < 0.31) {
    scale = std::pow(10.0, rng.uniform(-300.0, -280.0));
  } else if (u < 0.35) {
    // Huge: squared differences overflow, and scale_k * h may too.
    scale = std::pow(10.0, rng.uniform(140.0, 300.0));
  }

  // The shift, drawn here too: where its units in the last place come near the spacing, the
  // particles collapse onto fewer places, and the set is dense.
  const double shift_draw = rng.uniform();
  const int shift_kind = shift_draw < 0.2 ? 1 : (shift_draw < 0.3 ? 2 : 0);
  const double offset = shift_kind == 1 ? rng.pick({1e8, -1e8, 1e12, 3.5e15}) : 1e8;
  const bool collapsing = shift_kind != 0 && std::fabs(offset) * 0x1p-52 > 1e-3 * scale;

  bool dense = hkind == kHuge || kind == kCoincident || scale < 1e-100 || collapsing;
  const double per_particle = dense ? n : detail::ball(dim, scale_k * h0 * 1.6);
  // Keep the pair list below about 1.5 million pairs (the oracle holds it too).
  const double cap = 3.0e6 / std::max(per_particle, 1.0);
  if (dense && n > 1500) n = static_cast<int>(rng.integer(2, 1500));
  if (!dense && n > cap) n = std::max(2, static_cast<int>(cap));
  c.n = n;
  detail::append(what, kNames[kind]);
  c.x.assign(static_cast<std::size_t>(dim) * n, 0.0);
  std::vector<double>& x = c.x;
  const double side = std::pow(std::max(n, 1), 1.0 / dim);  // the box of a unit spacing

  switch (kind) {
    case kUniform:
    case kDuplicates:
      for (double& v : x) v = rng.uniform(0.0, side);
      break;
    case kLattice:
    case kJittered:
    case kUlpJitter: {
      int per_axis = static_cast<int>(std::ceil(side - 1e-9));
      if (per_axis < 1) per_axis = 1;
      // Spacings that are exact (1, 0.5) and one that is not (0.1, whose multiples round).
      const double spacing = rng.pick({1.0, 1.0, 0.5, 0.1});
      detail::lattice(dim, n, per_axis, spacing, x);
      h0 *= spacing;
      detail::append(what, "spacing " + detail::fmt(spacing));
      if (kind == kJittered) {
        const double amp = spacing * std::pow(10.0, rng.uniform(-6.0, -0.5));
        for (double& v : x) v += rng.uniform(-amp, amp);
        detail::append(what, "jitter " + detail::fmt(amp));
      } else if (kind == kUlpJitter) {
        detail::ulp_jitter(rng, x, static_cast<int>(rng.integer(1, 4)));
      }
      break;
    }
    case kCluster: {
      // A Gaussian blob and a few outliers far away, some of them in pairs of their own.
      for (double& v : x) v = rng.normal() * side * 0.4;
      const int outliers = static_cast<int>(std::min<std::int64_t>(n, rng.integer(1, 8)));
      const double far = std::pow(10.0, rng.uniform(2.0, 12.0)) * side;
      for (int o = 0; o < outliers; ++o) {
        const int i = static_cast<int>(rng.integer(0, n - 1));
        for (int d = 0; d < dim; ++d) {
          x[static_cast<std::size_t>(i) * dim + d] = rng.uniform(-far, far);
        }
        if (o > 0 && rng.chance(0.4)) {
          // Next to the previous outlier: a pair far from everything.
          const int j = static_cast<int>(rng.integer(0, n - 1));
          for (int d = 0; d < dim; ++d)
            x[static_cast<std::size_t>(j) * dim + d] =
                x[static_cast<std::size_t>(i) * dim + d] + rng.uniform(-h0, h0);
        }
      }
      detail::append(what, std::to_string(outliers) + " outliers to " + detail::fmt(far));
      break;
    }
    case kCoincident: {
      std::vector<double> p(dim);
      for (double& v : p) v = rng.uniform(-10.0, 10.0);
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < dim; ++d) x[static_cast<std::size_t>(i) * dim + d] = p[d];
      break;
    }
    case kLine:
    case kPlane: {
      // Along random directions (or the axes, which leaves a zero extent on the others).
      const int span = kind == kLine ? 1 : 2;
      std::vector<double> base(dim), dir(static_cast<std::size_t>(span) * dim);
      for (double& v : base) v = rng.uniform(-5.0, 5.0);
      const bool axes = rng.chance(0.5);
      for (int s = 0; s < span; ++s)
        for (int d = 0; d < dim; ++d)
          dir[static_cast<std::size_t>(s) * dim + d] =
              axes ? (d == s ? 1.0 : 0.0) : rng.uniform(-1.0, 1.0);
      const double len = std::pow(std::max(n, 1), 1.0 / span);
      for (int i = 0; i < n; ++i) {
        for (int d = 0; d < dim; ++d) x[static_cast<std::size_t>(i) * dim + d] = base[d];
        for (int s = 0; s < span; ++s) {
          const double t = rng.uniform(0.0, len);
          for (int d = 0; d < dim; ++d)
            x[static_cast<std::size_t>(i) * dim + d] +=
                t * dir[static_cast<std::size_t>(s) * dim + d];
        }
      }
      detail::append(what, axes ? "along the axes" : "oblique");
      break;
    }
    default:
      break;
  }
  if (kind == kDuplicates && n > 1) {
    // Copies of particles at random places, and a run of copies of one of them.
    const int copies = static_cast<int>(rng.integer(1, std::max(1, n / 3)));
    const int run = static_cast<int>(rng.integer(0, std::min(n - 1, 50)));
    const int source = static_cast<int>(rng.integer(0, n - 1));
    for (int c2 = 0; c2 < copies + run; ++c2) {
      const int from = c2 < copies ? static_cast<int>(rng.integer(0, n - 1)) : source;
      const int to = static_cast<int>(rng.integer(0, n - 1));
      for (int d = 0; d < dim; ++d)
        x[static_cast<std::size_t>(to) * dim + d] = x[static_cast<std::size_t>(from) * dim + d];
    }
    detail::append(what, std::to_string(copies) + " copies and a run of " + std::to_string(run));
  }
  // The particle numbering: as built (lattice order) or shuffled.
  if (n > 1 && rng.chance(0.4)) {
    for (int i = n - 1; i > 0; --i) {
      const int j = static_cast<int>(rng.integer(0, i));
      for (int d = 0; d < dim; ++d)
        std::swap(x[static_cast<std::size_t>(i) * dim + d],
                  x[static_cast<std::size_t>(j) * dim + d]);
    }
    detail::append(what, "shuffled");
  }

  // The smoothing lengths: one for all, n equal ones, n mildly or widely varying, or n drawn
  // from a few dyadic values (so that hbar stays exact on a lattice cutoff).
  const int hform = static_cast<int>(rng.integer(0, 4));
  c.nh = hform == 0 ? 1 : n;
  if (n == 0) c.nh = rng.chance(0.5) ? 1 : 0;
  c.h.assign(static_cast<std::size_t>(std::max(c.nh, 0)), h0);
  static const char* const kHForms[5] = {"one h", "n equal h", "h varying x0.8-1.2",
                                         "h varying x0.1-1", "dyadic h"};
  for (double& v : c.h) {
    if (hform == 2) v = h0 * rng.uniform(0.8, 1.2);
    if (hform == 3) v = h0 * std::pow(10.0, rng.uniform(-1.0, 0.0));
    if (hform == 4) v = h0 * rng.pick({0.5, 0.75, 1.0});
  }
  static const char* const kHKindNames[kHKinds] = {"h", "h on the cutoff", "tiny h", "huge h"};
  detail::append(
      what, std::string(kHKindNames[hkind]) + " " + detail::fmt(h0) + " (" + kHForms[hform] + ")");

  // Scale x and h together (drawn above), and shift x.
  if (scale != 1.0) {
    // Far outliers of a huge scale would overflow: they stay at the largest finite value.
    for (double& v : x) v = std::isfinite(v * scale) ? v * scale : std::copysign(DBL_MAX, v);
    for (double& v : c.h) {
      const double scaled = v * scale;
      v = !(scaled > 0.0) ? DBL_TRUE_MIN : (std::isfinite(scaled) ? scaled : DBL_MAX);
    }
    detail::append(what, "scaled by " + detail::fmt(scale));
  }
  if (shift_kind == 1) {
    for (double& v : x) v = std::isfinite(v + offset) ? v + offset : v;
    detail::append(what, "offset " + detail::fmt(offset));
  } else if (shift_kind == 2) {
    std::vector<double> per_axis(dim);
    for (double& v : per_axis) v = rng.uniform(-offset, offset);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < dim; ++d) x[static_cast<std::size_t>(i) * dim + d] += per_axis[d];
    detail::append(what, "offset up to 1e8 per axis");
  }
  // h at the top of the doubles: scale_k * h overflows to Inf.
  if (rng.chance(0.01) && !c.h.empty()) {
    // The same h for all (the finder's uniform path stops below 2^1023) or one per particle.
    const bool same = rng.chance(0.5);
    const double top = DBL_MAX * rng.uniform(0.25, 1.0);
    for (double& v : c.h) v = same ? top : DBL_MAX * rng.uniform(0.25, 1.0);
    detail::append(what, "h near DBL_MAX");
    if (n > 1500) {
      n = c.n = 1500;
      x.resize(static_cast<std::size_t>(dim) * n);
      if (c.nh > 1) c.nh = n, c.h.resize(n);
    }
  }

  // Padding that must never be read.
  const int pad = static_cast<int>(rng.integer(0, 3));
  const double poison[3] = {NAN, HUGE_VAL, -HUGE_VAL};
  for (int p = 0; p < pad; ++p) {
    for (int d = 0; d < dim; ++d) x.push_back(poison[(p + d) % 3]);
    c.h.push_back(poison[p % 3]);
  }
  if (pad > 0) detail::append(what, std::to_string(pad) + " poisoned columns past n");
  return c;
}

}  // namespace bgrid_fuzz

#endif  // BGRID_TESTS_FUZZ_RANDOM_CASES_HPP
