// Timing of the bgrid pair finder: the target cases, the clustered set with and without far
// outliers, and the paper's division sweeps with the automatic choice beside the best swept value.
// Prints whitespace tables. Usage:
//
//   bgrid_bench_pair_finder [--quick] [--reps N] [--section targets|clustered|sweep]
//
// --quick runs every section on small sizes (a smoke test); times are medians over N repetitions.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bgrid/pair_finder.hpp"
#include "point_sets.hpp"

namespace {

using bgrid_bench::PointSet;
using Clock = std::chrono::steady_clock;

struct Options {
  bool quick = false;
  int reps = 7;
  std::string section;  // empty: all
};

// The caller's arrays for one point set, sized by a first call that reports the pair count.
struct Arrays {
  std::vector<int> pair_i, pair_j, countiac;
  std::vector<double> w, dwdx;
  bgrid::PairList list;

  void prepare(bgrid::PairFinder& finder, const PointSet& s, int skf) {
    countiac.assign(s.n, 0);
    list = bgrid::PairList{};
    list.countiac = countiac.data();
    bgrid::Particles p{s.dim, s.n, s.x.data(), 1, &s.h};
    if (finder.find(p, skf, list) == bgrid::Status::kCapacityExceeded) {
      const std::size_t m = static_cast<std::size_t>(list.niac);
      pair_i.assign(m, 0);
      pair_j.assign(m, 0);
      w.assign(m, 0.0);
      dwdx.assign(m * s.dim, 0.0);
      list.capacity = list.niac;
      list.pair_i = pair_i.data();
      list.pair_j = pair_j.data();
      list.w = w.data();
      list.dwdx = dwdx.data();
    }
  }
};

struct Timing {
  double median_ms = 0.0;
  double min_ms = 0.0;
  int niac = 0;
  std::array<int, 3> divisions{};
  double bytes = 0.0;
};

// Median and minimum time per call over `reps` samples; a sample repeats the call until it
// lasts a few milliseconds, so that small cases are measured above the clock's resolution.
Timing time_finder(bgrid::PairFinder& finder, const PointSet& s, int skf, Arrays& a, int reps) {
  bgrid::Particles p{s.dim, s.n, s.x.data(), 1, &s.h};
  auto once = [&]() {
    if (finder.find(p, skf, a.list) != bgrid::Status::kOk) {
      std::fprintf(stderr, "%s: %s\n", s.name.c_str(), finder.last_error());
      std::exit(1);
    }
  };
  once();
  const auto t0 = Clock::now();
  once();
  const double single = std::chrono::duration<double>(Clock::now() - t0).count();
  const int inner = std::max(1, static_cast<int>(3e-3 / std::max(single, 1e-9)));
  std::vector<double> samples;
  for (int r = 0; r < reps; ++r) {
    const auto t = Clock::now();
    for (int k = 0; k < inner; ++k) once();
    samples.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count() / inner);
  }
  std::sort(samples.begin(), samples.end());
  Timing out;
  out.median_ms = samples[samples.size() / 2];
  out.min_ms = samples.front();
  out.niac = a.list.niac;
  out.divisions = finder.divisions_used();
  out.bytes = finder.memory_bytes();
  return out;
}

std::string divisions_text(const std::array<int, 3>& d, int dim) {
  std::string t = std::to_string(d[0]);
  for (int k = 1; k < dim; ++k) t += "x" + std::to_string(d[k]);
  return t;
}

bool same_output(const Arrays& a, const Arrays& b) {
  auto same_bits = [](const std::vector<double>& u, const std::vector<double>& v) {
    return u.size() == v.size() && std::memcmp(u.data(), v.data(), sizeof(double) * u.size()) == 0;
  };
  return a.list.niac == b.list.niac && a.pair_i == b.pair_i && a.pair_j == b.pair_j &&
         a.countiac == b.countiac && same_bits(a.w, b.w) && same_bits(a.dwdx, b.dwdx);
}

void section_targets(const Options& o) {
  std::printf("# targets: cubic kernel (skf 1), w and dwdx filled, automatic divisions\n");
  std::printf("%-20s %3s %9s %7s %9s %10s %10s %10s %9s %9s\n", "case", "dim", "n", "threads",
              "divisions", "pairs", "median_ms", "min_ms", "B/particle", "identical");
  std::vector<PointSet> sets;
  if (o.quick) {
    sets.push_back(bgrid_bench::cavity(100));
    sets.push_back(bgrid_bench::lattice_3d(20, 2.5e-5, 1.2 * 2.5e-5));
    sets.push_back(bgrid_bench::lattice_1d(20000, 0.0075, 0.015));
  } else {
    sets.push_back(bgrid_bench::cavity(1000));
    sets.push_back(bgrid_bench::lattice_3d(100, 2.5e-5, 1.2 * 2.5e-5));
    sets.push_back(bgrid_bench::lattice_1d(1000000, 0.0075, 0.015));
  }
  for (PointSet& s : sets) {
    Arrays first;
    for (int threads : {1, 2}) {
      bgrid::PairFinder finder;
      finder.set_threads(threads);
      Arrays a;
      a.prepare(finder, s, 1);
      const Timing t = time_finder(finder, s, 1, a, o.reps);
      const char* identical = "-";
      if (threads == 1) {
        first = std::move(a);
      } else {
        identical = same_output(first, a) ? "yes" : "NO";
      }
      std::printf("%-20s %3d %9d %7d %9s %10d %10.2f %10.2f %10.1f %9s\n", s.name.c_str(), s.dim,
                  s.n, threads, divisions_text(t.divisions, s.dim).c_str(), t.niac, t.median_ms,
                  t.min_ms, t.bytes / s.n, identical);
    }
  }
  std::printf("\n");
}

void section_clustered(const Options& o) {
  std::printf("# clustered: a 2-D Gaussian blob, alone and with 8 particles 1e6 h away\n");
  std::printf("%-20s %9s %9s %10s %10s %10s %9s\n", "case", "n", "divisions", "pairs", "median_ms",
              "min_ms", "ratio");
  const int n = o.quick ? 20000 : 1000000;
  double alone = 0.0;
  for (int outliers : {0, 8}) {
    const PointSet s = bgrid_bench::gaussian_blob(n, outliers);
    bgrid::PairFinder finder;
    finder.set_threads(1);
    Arrays a;
    a.prepare(finder, s, 1);
    const Timing t = time_finder(finder, s, 1, a, o.reps);
    if (outliers == 0) alone = t.median_ms;
    std::printf("%-20s %9d %9s %10d %10.2f %10.2f %9.2f\n", s.name.c_str(), s.n,
                divisions_text(t.divisions, 2).c_str(), t.niac, t.median_ms, t.min_ms,
                t.median_ms / alone);
  }
  std::printf("\n");
}

void section_sweep(const Options& o) {
  std::printf(
      "# sweep: the paper's cases, single thread, time per call against divisions per axis\n");
  std::printf("%-20s %9s %9s %9s %10s %10s\n", "case", "n", "requested", "used", "pairs",
              "median_ms");
  std::vector<PointSet> sets;
  for (int n : {100, 1000, 10000}) sets.push_back(bgrid_bench::shock_tube(n));
  for (int m : {50, 100, 200}) sets.push_back(bgrid_bench::cavity(m));
  if (!o.quick) sets.push_back(bgrid_bench::cavity(1000));
  struct Summary {
    std::string name;
    std::string auto_used;
    double auto_ms;
    int best_requested;
    double best_ms;
  };
  std::vector<Summary> summary;
  for (const PointSet& s : sets) {
    std::vector<int> sweep = s.dim == 1
                                 ? std::vector<int>{1,   2,   4,   6,    8,    16,   32,   64,
                                                    128, 256, 512, 1024, 2048, 4096, 8192, 16384}
                                 : std::vector<int>{1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024};
    // A single cell costs O(n^2): skip it where that would take minutes.
    if (s.n > 20000) sweep.erase(sweep.begin(), sweep.begin() + 3);
    bgrid::PairFinder finder;
    finder.set_threads(1);
    Arrays a;
    a.prepare(finder, s, 1);
    Summary sum{s.name, "", 0.0, 0, 1e300};
    for (int requested : sweep) {
      const std::array<int, 3> div{requested, requested, requested};
      finder.set_divisions(s.dim, div.data());
      const Timing t = time_finder(finder, s, 1, a, o.reps);
      std::printf("%-20s %9d %9d %9s %10d %10.4f\n", s.name.c_str(), s.n, requested,
                  divisions_text(t.divisions, s.dim).c_str(), t.niac, t.median_ms);
      if (t.median_ms < sum.best_ms) {
        sum.best_ms = t.median_ms;
        sum.best_requested = requested;
      }
    }
    const std::array<int, 3> automatic{0, 0, 0};
    finder.set_divisions(s.dim, automatic.data());
    const Timing t = time_finder(finder, s, 1, a, o.reps);
    std::printf("%-20s %9d %9s %9s %10d %10.4f\n", s.name.c_str(), s.n, "auto",
                divisions_text(t.divisions, s.dim).c_str(), t.niac, t.median_ms);
    sum.auto_used = divisions_text(t.divisions, s.dim);
    // On a busy machine the sweep and the automatic run see different loads: time the automatic
    // choice and the best swept value again, alternately, and keep the best time of each.
    const std::array<int, 3> best{sum.best_requested, sum.best_requested, sum.best_requested};
    double auto_ms = t.median_ms, best_ms = sum.best_ms;
    for (int round = 0; round < 3; ++round) {
      finder.set_divisions(s.dim, automatic.data());
      auto_ms = std::min(auto_ms, time_finder(finder, s, 1, a, o.reps).median_ms);
      finder.set_divisions(s.dim, best.data());
      best_ms = std::min(best_ms, time_finder(finder, s, 1, a, o.reps).median_ms);
    }
    sum.auto_ms = auto_ms;
    sum.best_ms = best_ms;
    summary.push_back(sum);
  }
  std::printf(
      "\n# automatic divisions against the best of the sweep (both re-timed alternately)\n");
  std::printf("%-20s %9s %10s %9s %10s %9s\n", "case", "auto", "auto_ms", "best", "best_ms",
              "auto/best");
  for (const Summary& s : summary)
    std::printf("%-20s %9s %10.4f %9d %10.4f %9.2f\n", s.name.c_str(), s.auto_used.c_str(),
                s.auto_ms, s.best_requested, s.best_ms, s.auto_ms / s.best_ms);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--quick") {
      o.quick = true;
      o.reps = 3;
    } else if (arg == "--reps" && k + 1 < argc) {
      o.reps = std::max(1, std::atoi(argv[++k]));
    } else if (arg == "--section" && k + 1 < argc) {
      o.section = argv[++k];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--reps N] [--section targets|clustered|sweep]\n",
                   argv[0]);
      return 2;
    }
  }
  if (o.section.empty() || o.section == "targets") section_targets(o);
  if (o.section.empty() || o.section == "clustered") section_clustered(o);
  if (o.section.empty() || o.section == "sweep") section_sweep(o);
  return 0;
}
