// Concurrency and reuse of the finder.
//
// Concurrency: four finders (two behind the C API, two behind the C++ API) run at the same time
// on four std::threads, each with one or two OpenMP threads of its own, through many rounds of
// different point sets (1-D, 2-D, 3-D; random and lattice; one h and per-particle h; every
// kernel; some with a non-finite coordinate). Every result is compared, bit for bit and in order,
// with a reference computed beforehand on the main thread: the brute-force oracle, or for sets
// too large for it a fresh single-threaded finder that is itself checked against the oracle on a
// random subset of particles' rows.
//
// Reuse: one finder through a sequence that grows and shrinks n (1e5 -> 10 -> 1e5), changes the
// dimension and switches between one h and per-particle h, with guard values past every output
// array; and failed calls (NaN, bad h, bad arguments, too small arrays) followed by good ones,
// so that no state of a failed call leaks into the next.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <future>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bgrid/bgrid.h"
#include "bgrid/kernel.hpp"
#include "bgrid/pair_finder.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid::Status;
using bgrid_test::brute_force;
using bgrid_test::expect_same_pairs;
using bgrid_test::PairListData;
using bgrid_test::PointSet;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the guard entries past every output array hold, and what "nothing written" means.
constexpr int kGuardEntries = 8;
constexpr int kIntSentinel = -123456789;
constexpr double kDoubleSentinel = -7.25;

int scale_of(int skf) {
  return skf == 1 ? 2 : 3;
}

// Bitwise equality of two arrays (a NaN equals itself).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// ---------------------------------------------------------------------------------------------
// Output arrays with guards

// The caller's arrays for one call: capacity (and n for countiac) entries, followed by
// kGuardEntries guard entries, all set to the sentinels before the call.
struct GuardedOutput {
  int dim = 0, n = 0, capacity = 0;
  std::vector<int> pair_i, pair_j, countiac;
  std::vector<double> w, dwdx;
  int niac = kIntSentinel;

  GuardedOutput(int dim_, int n_, int capacity_) : dim(dim_), n(n_), capacity(capacity_) {
    pair_i.assign(static_cast<std::size_t>(capacity) + kGuardEntries, kIntSentinel);
    pair_j.assign(pair_i.size(), kIntSentinel);
    w.assign(pair_i.size(), kDoubleSentinel);
    dwdx.assign(static_cast<std::size_t>(dim) * capacity + kGuardEntries, kDoubleSentinel);
    countiac.assign(static_cast<std::size_t>(n) + kGuardEntries, kIntSentinel);
  }

  bgrid::PairList list() {
    bgrid::PairList pl;
    pl.capacity = capacity;
    pl.pair_i = pair_i.data();
    pl.pair_j = pair_j.data();
    pl.w = w.data();
    pl.dwdx = dwdx.data();
    pl.countiac = countiac.data();
    pl.niac = kIntSentinel;
    return pl;
  }

  // "" when every guard entry still holds its sentinel, else which one does not.
  std::string damaged_guard() const {
    const auto ints = [](const std::vector<int>& v, std::size_t from, const char* name) {
      for (std::size_t k = from; k < v.size(); ++k)
        if (v[k] != kIntSentinel)
          return std::string(name) + " written " + std::to_string(k - from + 1) +
                 " entries past its end";
      return std::string();
    };
    const auto doubles = [](const std::vector<double>& v, std::size_t from, const char* name) {
      for (std::size_t k = from; k < v.size(); ++k)
        if (!bgrid_test::same_bits(v[k], kDoubleSentinel))
          return std::string(name) + " written " + std::to_string(k - from + 1) +
                 " entries past its end";
      return std::string();
    };
    const std::size_t cap = static_cast<std::size_t>(capacity);
    std::string e = ints(pair_i, cap, "pair_i");
    if (e.empty()) e = ints(pair_j, cap, "pair_j");
    if (e.empty()) e = doubles(w, cap, "w");
    if (e.empty()) e = doubles(dwdx, cap * dim, "dwdx");
    if (e.empty()) e = ints(countiac, static_cast<std::size_t>(n), "countiac");
    return e;
  }

  // True when the call wrote nothing at all (what a rejected call promises).
  bool untouched() const {
    const auto ints = [](const std::vector<int>& v) {
      return std::all_of(v.begin(), v.end(), [](int a) { return a == kIntSentinel; });
    };
    const auto doubles = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(),
                         [](double a) { return bgrid_test::same_bits(a, kDoubleSentinel); });
    };
    return ints(pair_i) && ints(pair_j) && ints(countiac) && doubles(w) && doubles(dwdx);
  }

  // The first niac pairs, as the oracle returns them (w and dwdx left empty when !kernel).
  PairListData data(bool kernel) const {
    PairListData d;
    d.niac = niac;
    d.pair_i.assign(pair_i.begin(), pair_i.begin() + niac);
    d.pair_j.assign(pair_j.begin(), pair_j.begin() + niac);
    d.countiac.assign(countiac.begin(), countiac.begin() + n);
    if (kernel) {
      d.w.assign(w.begin(), w.begin() + niac);
      d.dwdx.assign(dwdx.begin(), dwdx.begin() + static_cast<std::ptrdiff_t>(dim) * niac);
    }
    return d;
  }
};

// ---------------------------------------------------------------------------------------------
// Exact checks that need no full brute force

// An exact fingerprint of a pair list: every bit of niac, the pairs in order, countiac, and (when
// kernel) w and dwdx enter it, so two lists with the same digest are equal up to a 2^-64 chance.
// It lets a worker thread compare its output with a reference without keeping every reference
// list in memory at once.
class Digest {
 public:
  void add(std::uint64_t v) {
    h_ ^= v;
    h_ *= 0x100000001b3ull;
    h_ ^= h_ >> 29;
  }
  void add_double(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    add(bits);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::uint64_t digest_of(int dim, int n, int niac, const int* pair_i, const int* pair_j,
                        const int* countiac, const double* w, const double* dwdx, bool kernel) {
  Digest d;
  d.add(static_cast<std::uint64_t>(niac));
  for (int k = 0; k < niac; ++k)
    d.add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(pair_i[k])) << 32 |
          static_cast<std::uint32_t>(pair_j[k]));
  for (int i = 0; i < n; ++i) d.add(static_cast<std::uint64_t>(countiac[i]));
  if (kernel) {
    for (int k = 0; k < niac; ++k) d.add_double(w[k]);
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(dim) * niac; ++k) d.add_double(dwdx[k]);
  }
  return d.value();
}

std::uint64_t digest_of(const PairListData& d, int dim, int n, bool kernel) {
  return digest_of(dim, n, d.niac, d.pair_i.data(), d.pair_j.data(), d.countiac.data(), d.w.data(),
                   d.dwdx.data(), kernel);
}

// The shape every pair list must have: 1 <= pair_i < pair_j <= n, sorted by pair_i then pair_j,
// and countiac equal to the number of pairs each particle is in. "" if so, else the first
// violation. O(niac + n).
std::string check_structure(int n, int niac, const int* pair_i, const int* pair_j,
                            const int* countiac) {
  std::vector<int> count(n, 0);
  for (int k = 0; k < niac; ++k) {
    const int i = pair_i[k], j = pair_j[k];
    if (i < 1 || j <= i || j > n)
      return "pair " + std::to_string(k + 1) + " = (" + std::to_string(i) + ", " +
             std::to_string(j) + ") is not 1 <= i < j <= n";
    if (k > 0 && (pair_i[k - 1] > i || (pair_i[k - 1] == i && pair_j[k - 1] >= j)))
      return "pair " + std::to_string(k + 1) + " is out of order";
    ++count[i - 1];
    ++count[j - 1];
  }
  for (int i = 0; i < n; ++i)
    if (count[i] != countiac[i])
      return "countiac(" + std::to_string(i + 1) + ") = " + std::to_string(countiac[i]) +
             ", but the particle is in " + std::to_string(count[i]) + " pairs";
  return "";
}

// The oracle restricted to particle i (0-based): the rows (i, j), j > i, of the brute force in
// brute_force.hpp, with the same operations in the same order, and countiac(i) over all j.
// Together with check_structure (which ties countiac to the pairs) this is an exact check of
// the rows it visits, at O(n) per row. "" if the list agrees, else the first difference.
std::string check_row(const PointSet& s, int skf, int niac, const int* pair_i, const int* pair_j,
                      const double* w, const double* dwdx, const int* countiac, bool kernel,
                      int i) {
  const int dim = s.dim;
  const bool one_h = s.h.size() == 1;
  const double* x = s.x.data();
  const double* h = s.h.data();
  const int scale_k = scale_of(skf);
  const auto accepted = [&](int a, int b, double* dx, double& r2, double& hbar) {
    r2 = 0.0;
    for (int d = 0; d < dim; ++d) {
      dx[d] = x[static_cast<std::size_t>(a) * dim + d] - x[static_cast<std::size_t>(b) * dim + d];
      r2 = r2 + dx[d] * dx[d];
    }
    hbar = one_h ? h[0] : (h[a] + h[b]) / 2;
    return std::sqrt(r2) < scale_k * hbar;
  };
  const int* first = std::lower_bound(pair_i, pair_i + niac, i + 1);
  const int* last = std::upper_bound(first, pair_i + niac, i + 1);
  std::int64_t k = first - pair_i;
  const std::int64_t row_end = last - pair_i;
  int count = 0;
  const std::string row = "row of particle " + std::to_string(i + 1);
  for (int j = 0; j < s.n; ++j) {
    if (j == i) continue;
    double dx[3] = {0.0, 0.0, 0.0}, r2, hbar;
    if (!accepted(std::min(i, j), std::max(i, j), dx, r2, hbar)) continue;
    ++count;
    if (j < i) continue;
    if (k >= row_end || pair_j[k] != j + 1)
      return row + ": the oracle's next pair is (" + std::to_string(i + 1) + ", " +
             std::to_string(j + 1) + ")";
    if (kernel) {
      double wk, dw[3];
      bgrid::kernel(dim, skf, std::sqrt(r2), dx, hbar, &wk, dw);
      if (!bgrid_test::same_bits(wk, w[k]))
        return row + ": w of (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")";
      for (int d = 0; d < dim; ++d)
        if (!bgrid_test::same_bits(dw[d], dwdx[k * dim + d]))
          return row + ": dwdx of (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")";
    }
    ++k;
  }
  if (k != row_end) return row + ": " + std::to_string(row_end - k) + " pairs too many";
  if (countiac[i] != count)
    return row + ": countiac " + std::to_string(countiac[i]) + ", oracle " + std::to_string(count);
  return "";
}

// check_structure, then check_row on the first and last particle and `rows` random others.
std::string check_sampled_rows(const PointSet& s, int skf, const GuardedOutput& out, bool kernel,
                               int rows, unsigned seed) {
  std::string e =
      check_structure(s.n, out.niac, out.pair_i.data(), out.pair_j.data(), out.countiac.data());
  if (!e.empty() || s.n == 0) return e;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, s.n - 1);
  for (int r = 0; r < rows + 2 && e.empty(); ++r) {
    const int i = r == 0 ? 0 : (r == 1 ? s.n - 1 : pick(rng));
    e = check_row(s, skf, out.niac, out.pair_i.data(), out.pair_j.data(), out.w.data(),
                  out.dwdx.data(), out.countiac.data(), kernel, i);
  }
  return e;
}

// ---------------------------------------------------------------------------------------------
// One finder behind either API

// A finder used through the C API (bgrid_find and friends) or the C++ API (PairFinder), so that
// both run concurrently; the C API is a thin layer, but it holds error state of its own.
class AnyFinder {
 public:
  explicit AnyFinder(bool c_api) : c_api_(c_api) {
    if (c_api_) {
      EXPECT_EQ(bgrid_create(&c_), BGRID_OK);
    }
  }
  ~AnyFinder() { bgrid_destroy(c_); }
  AnyFinder(const AnyFinder&) = delete;
  AnyFinder& operator=(const AnyFinder&) = delete;

  bool c_api() const { return c_api_; }

  int set_threads(int threads) {
    return c_api_ ? bgrid_set_threads(c_, threads) : static_cast<int>(cpp_.set_threads(threads));
  }
  void set_pairs_only(bool on) {
    if (c_api_)
      bgrid_set_pairs_only(c_, on ? 1 : 0);
    else
      cpp_.set_pairs_only(on);
  }
  // x and h are passed as given (so that a test can pass bad ones); nh = h.size().
  int find(const PointSet& s, int skf, GuardedOutput& out) {
    if (c_api_)
      return bgrid_find(c_, s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data(), skf,
                        out.capacity, &out.niac, out.pair_i.data(), out.pair_j.data(), out.w.data(),
                        out.dwdx.data(), out.countiac.data());
    bgrid::Particles p;
    p.dim = s.dim;
    p.n = s.n;
    p.x = s.x.data();
    p.nh = static_cast<int>(s.h.size());
    p.h = s.h.data();
    bgrid::PairList pl = out.list();
    const Status st = cpp_.find(p, skf, pl);
    // As the C API: niac is only reported when the call got that far.
    if (st == Status::kOk || st == Status::kCapacityExceeded) out.niac = pl.niac;
    return static_cast<int>(st);
  }
  std::string last_error() const { return c_api_ ? bgrid_last_error(c_) : cpp_.last_error(); }
  std::array<int, 3> divisions_used() const {
    if (!c_api_) return cpp_.divisions_used();
    std::array<int, 3> d{-1, -1, -1};
    bgrid_divisions_used(c_, d.data());
    return d;
  }
  bgrid_finder* c_handle() { return c_; }

 private:
  bool c_api_;
  bgrid::PairFinder cpp_;
  bgrid_finder* c_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Point sets

struct SetSpec {
  int dim = 1;
  int n = 0;  // for a lattice: the number of points asked for (the lattice rounds it)
  bool lattice = false;
  bool per_particle_h = false;
  int skf = 1;
  double neighbours = 10;  // random sets: the mean number of particles within the support
  double lattice_h = 1.0;  // lattices: h in units of the spacing
  unsigned seed = 1;
  int bad_particle = 0;  // 1-based particle whose coordinate bad_axis is set to bad_value; 0: none
  int bad_axis = 1;
  double bad_value = 0.0;
};

// The support radius that puts `neighbours` particles, on average, within reach of a particle
// of n spread uniformly over the unit box.
double radius_for(int dim, int n, double neighbours) {
  const double volume = neighbours / std::max(n, 1);  // of the ball of radius R
  const double pi = 3.14159265358979323846;
  if (dim == 1) return volume / 2;
  if (dim == 2) return std::sqrt(volume / pi);
  return std::cbrt(volume * 3 / (4 * pi));
}

PointSet make_points(const SetSpec& spec) {
  PointSet s;
  if (spec.lattice) {
    const int per_axis = std::max(
        1, static_cast<int>(std::lround(std::pow(static_cast<double>(spec.n), 1.0 / spec.dim))));
    s = bgrid_test::lattice(spec.dim, per_axis, 1.0, spec.lattice_h);
  } else {
    const double h = radius_for(spec.dim, spec.n, spec.neighbours) / scale_of(spec.skf);
    s = bgrid_test::random_box(spec.dim, spec.n, 1.0, h, spec.seed);
  }
  if (spec.per_particle_h) {
    if (s.n == 0)
      s.h.clear();
    else
      bgrid_test::vary_h(s, 0.7, 1.3, spec.seed * 7919u + 1u);
  }
  if (spec.bad_particle > 0)
    s.x[static_cast<std::size_t>(spec.bad_particle - 1) * s.dim + (spec.bad_axis - 1)] =
        spec.bad_value;
  return s;
}

std::string describe(const SetSpec& spec, int n) {
  return std::string(spec.lattice ? "lattice" : "random") + " dim " + std::to_string(spec.dim) +
         ", n " + std::to_string(n) + ", skf " + std::to_string(spec.skf) +
         (spec.per_particle_h ? ", per-particle h" : ", one h") + ", seed " +
         std::to_string(spec.seed);
}

// The sets above this size get a finder as their reference instead of the full brute force.
constexpr int kBruteForceMax = 3000;

// The reference pair list of s: the brute force, or for a large set a fresh single-threaded
// finder, checked here against the oracle on 24 random rows (plus the first and the last). The
// fresh finder has no history and no second thread, so agreeing with it shows that concurrency
// and reuse change nothing; the sampled rows show that it is right (every kernel, dimension and
// h form is checked against the full oracle by the other suites).
PairListData reference(const PointSet& s, int skf, bool kernel, unsigned seed) {
  if (s.n <= kBruteForceMax) return brute_force(s, skf, kernel);
  bgrid::PairFinder fresh;
  fresh.set_threads(1);
  fresh.set_pairs_only(!kernel);
  bgrid::Particles p{s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data()};
  GuardedOutput sizing(s.dim, s.n, 0);
  bgrid::PairList pl = sizing.list();
  EXPECT_EQ(fresh.find(p, skf, pl), Status::kCapacityExceeded);
  GuardedOutput out(s.dim, s.n, pl.niac);
  pl = out.list();
  EXPECT_EQ(fresh.find(p, skf, pl), Status::kOk) << fresh.last_error();
  out.niac = pl.niac;
  EXPECT_EQ(check_sampled_rows(s, skf, out, kernel, 24, seed), "") << s.n << " particles";
  return out.data(kernel);
}

// ---------------------------------------------------------------------------------------------
// Concurrency

struct Job {
  SetSpec spec;
  int threads = 1;
  bool pairs_only = false;
  int slack = 0;  // capacity = the reference's niac + slack
  // Filled beforehand on the main thread.
  int n = 0;
  int want_status = BGRID_OK;
  int want_niac = 0;
  std::uint64_t want_digest = 0;
  std::string want_message;
  // Filled by the worker.
  std::string failure;
  std::unique_ptr<PairListData> got;  // kept when the digest differs, for the diagnosis
};

// The jobs of one finder: `rounds` different sets, through every dimension, kernel and h form.
// Most are small (the oracle is the brute force); every fourth is large enough for the parallel
// search (from 20,000 particles), every eighth also for the parallel bounding box and grid (from
// 50,000). Some are lattices, whose pairs at exactly the cutoff test the rounding (small ones and
// large ones); every seventh, and one large one, has a NaN or an infinite coordinate; every fifth
// is in pairs-only mode; the capacity is exact or a little larger.
std::vector<Job> make_jobs(int finder, int rounds, int thread_mode, std::mt19937& rng) {
  std::vector<Job> jobs(rounds);
  for (int r = 0; r < rounds; ++r) {
    Job& job = jobs[r];
    SetSpec& spec = job.spec;
    const int k = r + 3 * finder;
    spec.dim = 1 + k % 3;
    spec.skf = 1 + (k / 3) % 3;
    spec.per_particle_h = (k / 2) % 2 == 1;
    spec.seed = static_cast<unsigned>(rng());
    spec.neighbours = std::uniform_real_distribution<double>(4.0, 16.0)(rng);
    if (r % 8 == 7) {
      spec.n = std::uniform_int_distribution<int>(50000, 64000)(rng);
    } else if (r % 4 == 3) {
      spec.n = std::uniform_int_distribution<int>(20000, 30000)(rng);
    } else if (r % 11 == 5) {
      spec.n = std::uniform_int_distribution<int>(0, 2)(rng);
    } else {
      spec.n = std::uniform_int_distribution<int>(30, 1500)(rng);
    }
    if (r % 9 == 4 || r % 8 == 3) {
      spec.lattice = true;
      // h = spacing puts neighbours exactly at the cutoff (2h, or 3h); in 3-D a radius of 3
      // spacings would give 56 pairs per particle, so the wider kernels get h = spacing / 2.
      spec.lattice_h = spec.dim == 3 && spec.skf != 1 ? 0.5 : 1.0;
    }
    if ((r % 7 == 6 || r == 15) && spec.n > 2) {
      const int n = make_points(spec).n;
      spec.bad_particle = std::uniform_int_distribution<int>(1, n)(rng);
      spec.bad_axis = std::uniform_int_distribution<int>(1, spec.dim)(rng);
      spec.bad_value = (r / 7) % 2 == 0 ? kNaN : -kInf;
    }
    job.threads = thread_mode > 0 ? thread_mode : 1 + (r + finder) % 2;
    job.pairs_only = r % 5 == 2;
    job.slack = (r % 3) * 5;
  }
  return jobs;
}

void prepare(Job& job) {
  const PointSet s = make_points(job.spec);
  job.n = s.n;
  if (job.spec.bad_particle > 0) {
    job.want_status = BGRID_ERROR_NONFINITE_COORDINATE;
    job.want_message = "particle " + std::to_string(job.spec.bad_particle) + ": x(" +
                       std::to_string(job.spec.bad_axis) + ") is " +
                       (std::isnan(job.spec.bad_value) ? "NaN" : "-Inf");
    return;
  }
  const PairListData want = reference(s, job.spec.skf, !job.pairs_only, job.spec.seed);
  job.want_niac = want.niac;
  job.want_digest = digest_of(want, s.dim, s.n, !job.pairs_only);
}

// Runs the jobs of one finder in order; records the first problem of each job in job.failure.
// No gtest assertion is made here, so the worker needs nothing of gtest to be thread-safe.
void run_jobs(AnyFinder& finder, std::vector<Job>& jobs) {
  for (Job& job : jobs) {
    const PointSet s = make_points(job.spec);
    const std::vector<double> x0 = s.x, h0 = s.h;
    if (finder.set_threads(job.threads) != BGRID_OK) {
      job.failure = "set_threads refused";
      continue;
    }
    finder.set_pairs_only(job.pairs_only);
    GuardedOutput out(s.dim, s.n, job.want_niac + job.slack);
    const int status = finder.find(s, job.spec.skf, out);
    const std::string message = finder.last_error();
    if (status != job.want_status) {
      job.failure = "status " + std::to_string(status) + " (" + message + "), want " +
                    std::to_string(job.want_status);
    } else if (message != job.want_message) {
      job.failure = "message \"" + message + "\", want \"" + job.want_message + "\"";
    } else if (status != BGRID_OK) {
      if (!out.untouched()) job.failure = "a rejected call wrote to the output arrays";
      if (out.niac != kIntSentinel) job.failure = "a rejected call set niac";
    } else if (std::string e = out.damaged_guard(); !e.empty()) {
      job.failure = e;
    } else if (job.pairs_only && !std::all_of(out.w.begin(), out.w.end(), [](double v) {
                 return bgrid_test::same_bits(v, kDoubleSentinel);
               })) {
      job.failure = "pairs-only mode wrote w";
    } else if (out.niac != job.want_niac ||
               digest_of(s.dim, s.n, out.niac, out.pair_i.data(), out.pair_j.data(),
                         out.countiac.data(), out.w.data(), out.dwdx.data(),
                         !job.pairs_only) != job.want_digest) {
      job.failure = "the pair list differs from the reference";
      job.got = std::make_unique<PairListData>(out.data(!job.pairs_only));
    }
    if (job.failure.empty() && !(same_bits(s.x, x0) && same_bits(s.h, h0)))
      job.failure = "the input was modified";
  }
}

// Four finders on four std::threads, `rounds` jobs each; thread_mode 1 or 2 gives every job that
// many OpenMP threads, 0 alternates them from round to round (and between the finders).
void run_concurrently(int thread_mode, int rounds, unsigned seed) {
  constexpr int kFinders = 4;
  std::mt19937 rng(seed);
  std::vector<std::vector<Job>> jobs(kFinders);
  for (int f = 0; f < kFinders; ++f) jobs[f] = make_jobs(f, rounds, thread_mode, rng);
  for (auto& list : jobs)
    for (Job& job : list) prepare(job);
  ASSERT_FALSE(::testing::Test::HasFailure()) << "a reference failed its own check";

  std::vector<std::unique_ptr<AnyFinder>> finders;
  for (int f = 0; f < kFinders; ++f) finders.push_back(std::make_unique<AnyFinder>(f % 2 == 0));
  std::promise<void> go;
  std::shared_future<void> start = go.get_future().share();
  std::vector<std::thread> workers;
  for (int f = 0; f < kFinders; ++f)
    workers.emplace_back([&, f] {
      start.wait();
      run_jobs(*finders[f], jobs[f]);
    });
  go.set_value();
  for (std::thread& t : workers) t.join();

  int failures = 0;
  for (int f = 0; f < kFinders; ++f) {
    for (std::size_t r = 0; r < jobs[f].size(); ++r) {
      Job& job = jobs[f][r];
      if (job.failure.empty()) continue;
      const std::string what = std::string(finders[f]->c_api() ? "C" : "C++") + " finder " +
                               std::to_string(f) + ", round " + std::to_string(r) + ", " +
                               std::to_string(job.threads) + " OpenMP threads, " +
                               describe(job.spec, job.n) + (job.pairs_only ? ", pairs only" : "");
      ADD_FAILURE() << what << ": " << job.failure;
      if (job.got) {
        const PointSet s = make_points(job.spec);
        expect_same_pairs(reference(s, job.spec.skf, !job.pairs_only, job.spec.seed), *job.got,
                          what);
      }
      if (++failures == 10) return;
    }
  }
}

TEST(Concurrency, FourFindersWithOneOpenMPThreadEach) {
  run_concurrently(1, 24, 101);
}

TEST(Concurrency, FourFindersWithTwoOpenMPThreadsEach) {
  run_concurrently(2, 24, 202);
}

TEST(Concurrency, FourFindersSwitchingBetweenOneAndTwoOpenMPThreads) {
  run_concurrently(0, 24, 303);
}

// ---------------------------------------------------------------------------------------------
// Reuse

// One call of a reused finder, checked against the oracle: a small set against the full brute
// force, with arrays exactly as large as the pair list, so that the guards sit right after the
// last pair; a large set against a fresh single-threaded finder plus the oracle on sampled rows
// (see reference()).
void check_reused_call(AnyFinder& finder, const SetSpec& spec, const std::string& what) {
  const PointSet s = make_points(spec);
  const PairListData want = reference(s, spec.skf, true, spec.seed);
  if (s.n == 10) {
    ASSERT_GT(want.niac, 0) << what << ": the small set should have pairs";
  }
  GuardedOutput out(s.dim, s.n, want.niac + (s.n > kBruteForceMax ? 7 : 0));
  ASSERT_EQ(finder.find(s, spec.skf, out), BGRID_OK) << what << ": " << finder.last_error();
  EXPECT_EQ(finder.last_error(), "") << what;
  EXPECT_EQ(out.damaged_guard(), "") << what;
  expect_same_pairs(want, out.data(true), what);
  if (s.n > kBruteForceMax) {
    EXPECT_EQ(check_sampled_rows(s, spec.skf, out, true, 24, spec.seed + 1), "") << what;
  }
  const std::array<int, 3> used = finder.divisions_used();
  for (int d = 0; d < 3; ++d) {
    if (d < s.dim) {
      EXPECT_GE(used[d], 1) << what;
    } else {
      EXPECT_EQ(used[d], 1) << what << ": axis " << d + 1 << " beyond dim";
    }
  }
}

SetSpec random_set(int dim, int n, bool per_particle_h, int skf, unsigned seed) {
  SetSpec spec;
  spec.dim = dim;
  spec.n = n;
  spec.per_particle_h = per_particle_h;
  spec.skf = skf;
  // Ten particles get a support that reaches a few of the others; 1e5 get about 8 neighbours.
  spec.neighbours = n <= 10 ? 4.0 : 8.0;
  spec.seed = seed;
  return spec;
}

// n grows and shrinks (1e5 -> 10 -> 1e5), dim changes (3 -> 1 -> 2 -> 3 ...), and nh switches
// between 1 and n, all on one finder with `threads` OpenMP threads (0: 1 and 2 in turn, from one
// large set to the next).
void run_reuse_sequence(bool c_api, int threads) {
  AnyFinder finder(c_api);
  const SetSpec steps[] = {
      random_set(3, 100000, false, 1, 1), random_set(1, 10, true, 2, 2),
      random_set(2, 100000, true, 3, 3),  random_set(3, 10, false, 1, 4),
      random_set(1, 100000, false, 2, 5), random_set(2, 10, true, 3, 6),
      random_set(3, 100000, true, 2, 7),  random_set(1, 10, false, 3, 8),
      random_set(2, 100000, false, 1, 9), random_set(3, 1000, true, 3, 10),
  };
  int step = 0;
  for (const SetSpec& spec : steps) {
    const int t = threads > 0 ? threads : 1 + (step / 2) % 2;
    ASSERT_EQ(finder.set_threads(t), BGRID_OK);
    check_reused_call(finder, spec,
                      std::string(c_api ? "C" : "C++") + " API, " + std::to_string(t) +
                          " threads, step " + std::to_string(++step) + ": " +
                          describe(spec, spec.n));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(Reuse, GrowShrinkAndSwitchDimensionAndHFormOnOneThread) {
  run_reuse_sequence(false, 1);
}

TEST(Reuse, GrowShrinkAndSwitchDimensionAndHFormOnTwoThreads) {
  run_reuse_sequence(false, 2);
}

TEST(Reuse, GrowShrinkAndSwitchDimensionAndHFormAndThreadsThroughTheCApi) {
  run_reuse_sequence(true, 0);
}

// A failed call, then a good one, for every kind of failure, on large sets (the parallel scan
// of the coordinates) and small ones: the failure writes nothing and names the right particle,
// and the next call succeeds with an empty message and the oracle's pairs.
void run_failures_then_good_calls(bool c_api, int big_n) {
  AnyFinder finder(c_api);
  ASSERT_EQ(finder.set_threads(2), BGRID_OK);
  const SetSpec big = random_set(2, big_n, true, 1, 21);
  const int bad = big_n / 9 * 7 + 1, bad_h = big_n / 2 + 3;
  const SetSpec small = random_set(3, 10, false, 2, 22);
  check_reused_call(finder, big, "first good call");

  struct Failure {
    const char* what;
    SetSpec spec;
    int status;
    std::string message;
  };
  std::vector<Failure> failures;
  {
    SetSpec s = big;
    s.bad_particle = bad;
    s.bad_axis = 2;
    s.bad_value = kNaN;
    failures.push_back({"NaN in a large set", s, BGRID_ERROR_NONFINITE_COORDINATE,
                        "particle " + std::to_string(bad) + ": x(2) is NaN"});
    s = small;
    s.bad_particle = 10;
    s.bad_axis = 3;
    s.bad_value = kInf;
    failures.push_back(
        {"+Inf in a small set", s, BGRID_ERROR_NONFINITE_COORDINATE, "particle 10: x(3) is +Inf"});
    s = big;
    s.bad_particle = 1;
    s.bad_axis = 1;
    s.bad_value = -kInf;
    failures.push_back({"-Inf at the first particle", s, BGRID_ERROR_NONFINITE_COORDINATE,
                        "particle 1: x(1) is -Inf"});
  }
  for (const Failure& f : failures) {
    const std::array<int, 3> used_before = finder.divisions_used();
    const PointSet s = make_points(f.spec);
    GuardedOutput out(s.dim, s.n, 4 * s.n);
    EXPECT_EQ(finder.find(s, f.spec.skf, out), f.status) << f.what;
    EXPECT_EQ(finder.last_error(), f.message) << f.what;
    EXPECT_TRUE(out.untouched()) << f.what << ": a rejected call wrote to the output arrays";
    EXPECT_EQ(out.niac, kIntSentinel) << f.what;
    EXPECT_EQ(finder.divisions_used(), used_before) << f.what << ": not a successful call";
    check_reused_call(finder, small, std::string("good small call after ") + f.what);
    check_reused_call(finder, f.spec.n > 10 ? big : small,
                      std::string("good call of the same size after ") + f.what);
  }

  // An h that is not positive, at a particle of a large set, then a NaN h, then a good call.
  {
    PointSet s = make_points(big);
    s.h[bad_h - 1] = -1.0;
    GuardedOutput out(s.dim, s.n, 4 * s.n);
    EXPECT_EQ(finder.find(s, 1, out), BGRID_ERROR_INVALID_SMOOTHING_LENGTH);
    EXPECT_EQ(finder.last_error(),
              "particle " + std::to_string(bad_h) + ": h = -1 is not positive");
    EXPECT_TRUE(out.untouched());
    s.h = {kNaN};
    EXPECT_EQ(finder.find(s, 1, out), BGRID_ERROR_INVALID_SMOOTHING_LENGTH);
    EXPECT_EQ(finder.last_error(), "h (one for all particles) is NaN");
    EXPECT_TRUE(out.untouched());
    check_reused_call(finder, big, "good call after bad h");
  }

  // Bad arguments: nh neither 1 nor n, skf 4; then a good call.
  {
    PointSet s = make_points(small);
    s.h.assign(5, 0.1);
    GuardedOutput out(s.dim, s.n, 100);
    EXPECT_EQ(finder.find(s, 2, out), BGRID_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(finder.last_error(), "nh = 5 is neither 1 nor n = 10");
    EXPECT_TRUE(out.untouched());
    s = make_points(small);
    EXPECT_EQ(finder.find(s, 4, out), BGRID_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(finder.last_error(), "skf = 4 is not 1, 2 or 3");
    EXPECT_TRUE(out.untouched());
    check_reused_call(finder, small, "good call after bad arguments");
  }

  // Too small arrays on the large set: the required count, nothing past the capacity, and the
  // divisions of the last successful call (the small one) still reported; then the small set
  // with exact arrays, then the large one with exact arrays.
  {
    const std::array<int, 3> used_before = finder.divisions_used();
    const PointSet s = make_points(big);
    const PairListData want = reference(s, big.skf, true, big.seed);
    GuardedOutput out(s.dim, s.n, want.niac / 2);
    EXPECT_EQ(finder.find(s, big.skf, out), BGRID_ERROR_CAPACITY_EXCEEDED);
    EXPECT_EQ(out.niac, want.niac);
    EXPECT_EQ(out.damaged_guard(), "");
    EXPECT_NE(finder.last_error(), "");
    EXPECT_EQ(finder.divisions_used(), used_before) << "an overflow is not a successful call";
    check_reused_call(finder, small, "good small call after an overflow");
    check_reused_call(finder, big, "good large call after an overflow");
  }

  // The C API's own failure (a NULL niac) is cleared by the next call as well.
  if (c_api) {
    const PointSet s = make_points(small);
    GuardedOutput out(s.dim, s.n, 100);
    EXPECT_EQ(bgrid_find(finder.c_handle(), s.dim, s.n, s.x.data(), 1, s.h.data(), 2, 100, nullptr,
                         out.pair_i.data(), out.pair_j.data(), out.w.data(), out.dwdx.data(),
                         out.countiac.data()),
              BGRID_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(finder.last_error(), "niac is NULL");
    EXPECT_TRUE(out.untouched());
    check_reused_call(finder, small, "good call after a NULL niac");
  }
}

// 1e5 particles take the parallel scan of the coordinates (from 50,000) and search; through the
// C API, whose layer adds only the niac check, 25,000 (the parallel search) suffice.
TEST(Reuse, FailedCallsLeaveNothingForTheNext) {
  run_failures_then_good_calls(false, 100000);
}

TEST(Reuse, FailedCallsLeaveNothingForTheNextThroughTheCApi) {
  run_failures_then_good_calls(true, 25000);
}

}  // namespace
