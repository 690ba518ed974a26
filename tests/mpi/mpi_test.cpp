// Tests of bgrid_mpi, run under mpiexec on 1-4 ranks. Every rank computes the one-process
// reference from the whole set (generated from a seed) with the serial finder of bgrid.h, and
// checks its own share of the distributed result against it.
//
// Usage: bgrid_mpi_test pairs|migrate|ghosts|gather|errors
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bgrid/bgrid.h"
#include "bgrid/bgrid_mpi.h"

namespace {

int g_rank = 0;
int g_size = 1;
int g_failures = 0;

void expect(bool ok, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void expect(bool ok, const char* fmt, ...) {
  if (ok) return;
  ++g_failures;
  if (g_failures > 20) return;
  char text[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(text, sizeof text, fmt, args);
  va_end(args);
  std::fprintf(stderr, "rank %d: FAILED: %s\n", g_rank, text);
}

// A whole set: particle g (1-based) at x[(g-1)*dim ...] with h[g-1] (or h[0] for all).
struct Set {
  int dim = 3;
  int n = 0;
  int skf = 1;
  bool per_particle = false;
  std::vector<double> x, h;
};

Set make_set(int dim, int n, int skf, bool per_particle, std::uint64_t seed) {
  Set s;
  s.dim = dim;
  s.n = n;
  s.skf = skf;
  s.per_particle = per_particle;
  std::mt19937_64 rng(seed);
  auto unit = [&]() { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  s.x.resize(static_cast<std::size_t>(n) * dim);
  for (double& v : s.x) v = unit();
  double spacing = std::pow(static_cast<double>(n), -1.0 / dim);
  double scale = skf == 1 ? 2.0 : 3.0;
  // About 1.3 spacings of reach per unit of h.
  double h0 = 1.3 * spacing * 2.0 / scale;
  if (per_particle) {
    s.h.resize(n);
    for (double& v : s.h) v = h0 * (0.7 + 0.6 * unit());
  } else {
    s.h.assign(1, h0);
  }
  return s;
}

struct Reference {
  std::vector<int> pi, pj, countiac;
  std::vector<double> w, dwdx;
};

Reference serial_reference(const Set& s) {
  Reference r;
  bgrid_finder* f = nullptr;
  bgrid_create(&f);
  int niac = 0;
  r.countiac.resize(s.n);
  int nh = s.per_particle ? s.n : 1;
  int st = bgrid_find(f, s.dim, s.n, s.x.data(), nh, s.h.data(), s.skf, 0, &niac, nullptr, nullptr,
                      nullptr, nullptr, r.countiac.data());
  if (st == BGRID_ERROR_CAPACITY_EXCEEDED) {
    r.pi.resize(niac);
    r.pj.resize(niac);
    r.w.resize(niac);
    r.dwdx.resize(static_cast<std::size_t>(niac) * s.dim);
    st = bgrid_find(f, s.dim, s.n, s.x.data(), nh, s.h.data(), s.skf, niac, &niac, r.pi.data(),
                    r.pj.data(), r.w.data(), r.dwdx.data(), r.countiac.data());
  }
  expect(st == BGRID_OK, "serial reference: %s", bgrid_last_error(f));
  bgrid_destroy(f);
  return r;
}

// The rank a particle starts on, and its place there: scrambled by a seed, so that the
// partition's input order has nothing to do with space or global id.
std::uint64_t mix(std::uint64_t v) {
  v += 0x9e3779b97f4a7c15ULL;
  v = (v ^ (v >> 30)) * 0xbf58476d1ce4e5b9ULL;
  v = (v ^ (v >> 27)) * 0x94d049bb133111ebULL;
  return v ^ (v >> 31);
}

// This rank's initial particles (global ids), in a scrambled order.
std::vector<int> initial_share(int n, std::uint64_t seed) {
  std::vector<int> mine;
  for (int g = 1; g <= n; ++g) {
    if (static_cast<int>(mix(g * 31 + seed) % g_size) == g_rank) mine.push_back(g);
  }
  std::sort(mine.begin(), mine.end(),
            [&](int a, int b) { return mix(a ^ (seed << 20)) < mix(b ^ (seed << 20)); });
  return mine;
}

// Local arrays of a set: x(dim, cap), gid(cap), h(cap) with the given particles first.
struct Local {
  int n = 0;
  int cap = 0;
  std::vector<double> x, h;
  std::vector<int> gid;
};

Local load(const Set& s, const std::vector<int>& ids, int cap) {
  Local l;
  l.n = static_cast<int>(ids.size());
  l.cap = cap;
  l.x.assign(static_cast<std::size_t>(cap) * s.dim, std::numeric_limits<double>::quiet_NaN());
  l.gid.assign(cap, -7);
  l.h.assign(s.per_particle ? cap : 1, s.per_particle ? -1.0 : s.h[0]);
  for (int i = 0; i < l.n; ++i) {
    int g = ids[i];
    l.gid[i] = g;
    for (int d = 0; d < s.dim; ++d)
      l.x[static_cast<std::size_t>(i) * s.dim + d] =
          s.x[static_cast<std::size_t>(g - 1) * s.dim + d];
    if (s.per_particle) l.h[i] = s.h[g - 1];
  }
  return l;
}

// Partition and migrate x, gid and h; returns false (after reporting) on failure. The statuses
// are agreed on by all ranks, so every rank returns the same value and they stay in step.
bool distribute(bgrid_mpi_finder* f, const Set& s, Local& l) {
  int n_new = -1;
  int st = bgrid_mpi_partition(f, s.dim, l.n, l.x.data(), l.gid.data(), &n_new);
  expect(st == BGRID_OK, "partition: %s", bgrid_mpi_last_error(f));
  if (st != BGRID_OK) return false;
  expect(n_new <= l.cap, "n_new %d > capacity %d", n_new, l.cap);
  // In place: the caller's arrays hold both counts.
  st = bgrid_mpi_migrate_double(f, s.dim, l.x.data(), l.cap, l.x.data());
  expect(st == BGRID_OK, "migrate x: %s", bgrid_mpi_last_error(f));
  int st2 = bgrid_mpi_migrate_int(f, 1, l.gid.data(), l.cap, l.gid.data());
  expect(st2 == BGRID_OK, "migrate gid: %s", bgrid_mpi_last_error(f));
  if (st == BGRID_OK) st = st2;
  if (s.per_particle) {
    st2 = bgrid_mpi_migrate_double(f, 1, l.h.data(), l.cap, l.h.data());
    expect(st2 == BGRID_OK, "migrate h: %s", bgrid_mpi_last_error(f));
    if (st == BGRID_OK) st = st2;
  }
  bool ok = st == BGRID_OK;
  l.n = n_new;
  return ok;
}

bool all_ok() {
  int total = 0;
  MPI_Allreduce(&g_failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return total == 0;
}

// The pairs of each rank are the one-process pairs that contain its particles, in order, with
// the same bits; countiac of every local particle is the one-process count.
void test_pairs(bgrid_mpi_finder* f) {
  struct Case {
    int dim, n, skf;
    bool per_particle;
  };
  const Case cases[] = {{1, 1500, 1, false}, {1, 1500, 2, true},  {2, 2500, 1, true},
                        {2, 2500, 3, false}, {3, 3000, 1, false}, {3, 3000, 3, true},
                        {3, 40, 2, true},    {2, 3, 1, false},    {1, 2, 1, true}};
  std::uint64_t seed = 1;
  for (const Case& c : cases) {
    ++seed;
    Set s = make_set(c.dim, c.n, c.skf, c.per_particle, seed);
    Reference ref = serial_reference(s);
    Local l = load(s, initial_share(s.n, seed), s.n);
    if (!distribute(f, s, l)) return;
    int nghost = -1;
    int nh = s.per_particle ? l.n : 1;
    int st = bgrid_mpi_halo(f, s.dim, l.n, l.cap, l.x.data(), l.gid.data(), nh, l.h.data(), s.skf,
                            &nghost);
    expect(st == BGRID_OK, "halo: %s", bgrid_mpi_last_error(f));
    if (st != BGRID_OK) return;
    const int m = l.n + nghost;
    // Every rank with one particle and the same h: one h for all (bgrid_mpi_halo).
    int one = l.n == 1 ? 1 : 0, all_one = 0;
    MPI_Allreduce(&one, &all_one, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    double h_min = l.h[0], h_max = l.h[0], lo = 0, hi = 0;
    MPI_Allreduce(&h_min, &lo, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&h_max, &hi, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    const bool halo_uniform = !s.per_particle || (all_one && lo == hi);
    // First with no room: every rank gets the capacity status and its own count.
    int niac = -1;
    std::vector<int> countiac(m + 1, -5);
    int nhf = halo_uniform ? 1 : m;
    st = bgrid_mpi_find(f, s.dim, l.n, nghost, l.x.data(), l.gid.data(), nhf, l.h.data(), s.skf, 0,
                        &niac, nullptr, nullptr, nullptr, nullptr, countiac.data());
    std::vector<char> mine(s.n + 1, 0);
    for (int i = 0; i < l.n; ++i) mine[l.gid[i]] = 1;
    std::vector<int> want;
    for (std::size_t k = 0; k < ref.pi.size(); ++k) {
      if (mine[ref.pi[k]] || mine[ref.pj[k]]) want.push_back(static_cast<int>(k));
    }
    int any_pairs = 0, local_pairs = want.empty() ? 0 : 1;
    MPI_Allreduce(&local_pairs, &any_pairs, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (any_pairs) {
      expect(st == BGRID_ERROR_CAPACITY_EXCEEDED, "dim %d: find with no room gave %d", c.dim, st);
    }
    expect(niac == static_cast<int>(want.size()), "dim %d: required %d, want %zu", c.dim, niac,
           want.size());
    const int cap = static_cast<int>(want.size()) + 1;
    std::vector<int> pi(cap + 1, -3), pj(cap + 1, -3);
    std::vector<double> w(cap + 1, -3), dwdx(static_cast<std::size_t>(cap + 1) * s.dim, -3);
    st = bgrid_mpi_find(f, s.dim, l.n, nghost, l.x.data(), l.gid.data(), nhf, l.h.data(), s.skf,
                        cap, &niac, pi.data(), pj.data(), w.data(), dwdx.data(), countiac.data());
    expect(st == BGRID_OK, "find: %s", bgrid_mpi_last_error(f));
    expect(niac == static_cast<int>(want.size()), "dim %d skf %d: %d pairs, want %zu", c.dim, c.skf,
           niac, want.size());
    int bad = 0;
    for (int q = 0; q < std::min<int>(niac, static_cast<int>(want.size())); ++q) {
      int k = want[q];
      bool ok =
          pi[q] >= 1 && pi[q] <= m && pj[q] >= 1 && pj[q] <= m && l.gid[pi[q] - 1] == ref.pi[k] &&
          l.gid[pj[q] - 1] == ref.pj[k] && std::memcmp(&w[q], &ref.w[k], sizeof(double)) == 0 &&
          std::memcmp(&dwdx[static_cast<std::size_t>(q) * s.dim],
                      &ref.dwdx[static_cast<std::size_t>(k) * s.dim], sizeof(double) * s.dim) == 0;
      if (!ok && bad++ < 3) {
        expect(false, "dim %d: pair %d is (%d, %d), want global (%d, %d) with the same bits", c.dim,
               q + 1, pi[q] >= 1 && pi[q] <= m ? l.gid[pi[q] - 1] : -1,
               pj[q] >= 1 && pj[q] <= m ? l.gid[pj[q] - 1] : -1, ref.pi[k], ref.pj[k]);
      }
    }
    expect(bad == 0, "dim %d: %d pairs differ", c.dim, bad);
    // Nothing past the arrays.
    expect(pi[cap] == -3 && pj[cap] == -3 && w[cap] == -3 && countiac[m] == -5,
           "dim %d: a guard past the arrays changed", c.dim);
    for (int i = 0; i < l.n; ++i) {
      if (countiac[i] != ref.countiac[l.gid[i] - 1]) {
        expect(false, "dim %d: countiac of global id %d is %d, want %d", c.dim, l.gid[i],
               countiac[i], ref.countiac[l.gid[i] - 1]);
        break;
      }
    }
    // Each one-process pair is on the rank(s) of its particles: summed over ranks, every pair is
    // counted once or twice, and at least once.
    long long total = 0, local = niac;
    MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    expect(total >= static_cast<long long>(ref.pi.size()), "dim %d: %lld pairs over ranks < %zu",
           c.dim, total, ref.pi.size());
    if (g_rank == 0) {
      std::printf("dim %d n %d skf %d %s: %zu pairs; rank 0: %d locals, %d ghosts, %d pairs\n",
                  c.dim, c.n, c.skf, c.per_particle ? "h per particle" : "one h", ref.pi.size(),
                  l.n, nghost, niac);
    }
  }
}

// Every particle on exactly one rank, in increasing global-id order, with its fields; balance
// within 5 %; the result independent of the initial spread.
void test_migrate(bgrid_mpi_finder* f) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int n = 2000 + 7 * dim;
    Set s = make_set(dim, n, 1, true, 100 + dim);
    std::vector<std::vector<int>> finals;
    for (std::uint64_t spread = 1; spread <= 2; ++spread) {
      std::vector<int> ids = initial_share(n, spread * 1000 + dim);
      Local l = load(s, ids, n);
      std::vector<double> fd(static_cast<std::size_t>(n) * 3, -1);
      std::vector<int> fi(static_cast<std::size_t>(n) * 2, -1);
      for (int i = 0; i < l.n; ++i) {
        for (int c = 0; c < 3; ++c) fd[i * 3 + c] = ids[i] * 1.5 + c * 0.25;
        for (int c = 0; c < 2; ++c) fi[i * 2 + c] = ids[i] * 7 + c;
      }
      int n_old = l.n;
      if (!distribute(f, s, l)) return;
      std::vector<double> gd(static_cast<std::size_t>(l.n) * 3 + 3, -9);
      std::vector<int> gi(static_cast<std::size_t>(l.n) * 2 + 2, -9);
      int st = bgrid_mpi_migrate_double(f, 3, fd.data(), l.n, gd.data());
      expect(st == BGRID_OK, "migrate doubles: %s", bgrid_mpi_last_error(f));
      st = bgrid_mpi_migrate_int(f, 2, fi.data(), l.n, gi.data());
      expect(st == BGRID_OK, "migrate ints: %s", bgrid_mpi_last_error(f));
      expect(gd[l.n * 3] == -9 && gi[l.n * 2] == -9, "migrate wrote past max_out");
      for (int i = 0; i < l.n; ++i) {
        int g = l.gid[i];
        bool ok = g >= 1 && g <= n;
        for (int c = 0; c < 3 && ok; ++c) ok = gd[i * 3 + c] == g * 1.5 + c * 0.25;
        for (int c = 0; c < 2 && ok; ++c) ok = gi[i * 2 + c] == g * 7 + c;
        for (int d = 0; d < dim && ok; ++d) {
          ok = std::memcmp(&l.x[static_cast<std::size_t>(i) * dim + d],
                           &s.x[static_cast<std::size_t>(g - 1) * dim + d], sizeof(double)) == 0;
        }
        ok = ok && std::memcmp(&l.h[i], &s.h[g - 1], sizeof(double)) == 0;
        if (!ok) {
          expect(false, "dim %d: particle %d (global id %d) lost its fields", dim, i + 1, g);
          break;
        }
        if (i > 0 && l.gid[i - 1] >= g) {
          expect(false, "dim %d: local global ids not increasing at %d", dim, i + 1);
          break;
        }
      }
      // Every global id exactly once over the ranks.
      std::vector<int> counts(g_size);
      MPI_Allgather(&l.n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
      std::vector<int> displs(g_size + 1, 0);
      for (int r = 0; r < g_size; ++r) displs[r + 1] = displs[r] + counts[r];
      expect(displs[g_size] == n, "dim %d: %d particles after migration, want %d", dim,
             displs[g_size], n);
      std::vector<int> all(std::max(displs[g_size], 1));
      MPI_Allgatherv(l.gid.data(), l.n, MPI_INT, all.data(), counts.data(), displs.data(), MPI_INT,
                     MPI_COMM_WORLD);
      std::vector<int> seen(n + 1, 0);
      for (int k = 0; k < displs[g_size]; ++k) {
        if (all[k] >= 1 && all[k] <= n) ++seen[all[k]];
      }
      for (int g = 1; g <= n; ++g) {
        if (seen[g] != 1) {
          expect(false, "dim %d: global id %d is on %d ranks", dim, g, seen[g]);
          break;
        }
      }
      const double ideal = static_cast<double>(n) / g_size;
      for (int r = 0; r < g_size; ++r) {
        expect(std::fabs(counts[r] - ideal) <= 0.05 * ideal, "dim %d: rank %d has %d, ideal %.1f",
               dim, r, counts[r], ideal);
      }
      if (g_rank == 0 && spread == 1) {
        std::printf("dim %d n %d: counts", dim, n);
        for (int c : counts) std::printf(" %d", c);
        std::printf(" (rank 0 had %d before)\n", n_old);
      }
      finals.emplace_back(l.gid.begin(), l.gid.begin() + l.n);
    }
    expect(finals[0] == finals[1], "dim %d: the partition depends on the initial spread", dim);
  }
}

// A field = f(global id) on the locals arrives right on every ghost.
void test_ghosts(bgrid_mpi_finder* f) {
  for (int dim = 1; dim <= 3; ++dim) {
    const int n = 1500;
    Set s = make_set(dim, n, 2, dim != 2, 200 + dim);
    Local l = load(s, initial_share(n, 7 + dim), n);
    if (!distribute(f, s, l)) return;
    int nghost = -1;
    int st = bgrid_mpi_halo(f, dim, l.n, l.cap, l.x.data(), l.gid.data(), s.per_particle ? l.n : 1,
                            l.h.data(), s.skf, &nghost);
    expect(st == BGRID_OK, "halo: %s", bgrid_mpi_last_error(f));
    if (st != BGRID_OK) return;
    const int m = l.n + nghost;
    std::vector<char> local(n + 1, 0);
    for (int i = 0; i < l.n; ++i) local[l.gid[i]] = 1;
    for (int k = l.n; k < m; ++k) {
      int g = l.gid[k];
      bool ok = g >= 1 && g <= n && !local[g] && (k == l.n || l.gid[k - 1] < g);
      ok =
          ok && std::memcmp(&l.x[static_cast<std::size_t>(k) * dim],
                            &s.x[static_cast<std::size_t>(g - 1) * dim], sizeof(double) * dim) == 0;
      if (s.per_particle) ok = ok && l.h[k] == s.h[g - 1];
      if (!ok) {
        expect(false, "dim %d: ghost %d (global id %d) is wrong", dim, k + 1, g);
        break;
      }
    }
    if (g_size > 1 && l.n > 0) expect(nghost > 0, "dim %d: no ghosts on %d ranks", dim, g_size);
    for (int round = 0; round < 2; ++round) {
      std::vector<double> fd(static_cast<std::size_t>(m) * 2 + 2,
                             std::numeric_limits<double>::quiet_NaN());
      std::vector<int> fi(static_cast<std::size_t>(m) + 1, -1);
      for (int i = 0; i < l.n; ++i) {
        fd[i * 2] = l.gid[i] * 0.5 + round;
        fd[i * 2 + 1] = -l.gid[i] * 3.0;
        fi[i] = l.gid[i] * 11 + round;
      }
      fd[m * 2] = 42;
      fi[m] = 42;
      st = bgrid_mpi_update_ghosts_double(f, 2, fd.data());
      expect(st == BGRID_OK, "update doubles: %s", bgrid_mpi_last_error(f));
      st = bgrid_mpi_update_ghosts_int(f, 1, fi.data());
      expect(st == BGRID_OK, "update ints: %s", bgrid_mpi_last_error(f));
      for (int k = 0; k < m; ++k) {
        int g = l.gid[k];
        if (fd[k * 2] != g * 0.5 + round || fd[k * 2 + 1] != -g * 3.0 || fi[k] != g * 11 + round) {
          expect(false, "dim %d: particle %d (global id %d) has a wrong field after update", dim,
                 k + 1, g);
          break;
        }
      }
      expect(fd[m * 2] == 42 && fi[m] == 42, "update wrote past the ghosts");
    }
    if (g_rank == 0) std::printf("dim %d: rank 0 has %d locals and %d ghosts\n", dim, l.n, nghost);
  }
}

// gather gives the global-id order on rank 0.
void test_gather(bgrid_mpi_finder* f) {
  const int n = 1234;
  std::vector<int> ids = initial_share(n, 99);
  const int k = static_cast<int>(ids.size());
  std::vector<double> fd(static_cast<std::size_t>(k) * 2);
  std::vector<int> fi(k);
  for (int i = 0; i < k; ++i) {
    fd[i * 2] = ids[i] + 0.125;
    fd[i * 2 + 1] = -ids[i];
    fi[i] = ids[i] * 5;
  }
  std::vector<double> od(g_rank == 0 ? n * 2 + 1 : 0, -1);
  std::vector<int> oi(g_rank == 0 ? n + 1 : 0, -1);
  int st =
      bgrid_mpi_gather_double(f, k, ids.data(), 2, fd.data(), g_rank == 0 ? od.data() : nullptr);
  expect(st == BGRID_OK, "gather doubles: %s", bgrid_mpi_last_error(f));
  st = bgrid_mpi_gather_int(f, k, ids.data(), 1, fi.data(), g_rank == 0 ? oi.data() : nullptr);
  expect(st == BGRID_OK, "gather ints: %s", bgrid_mpi_last_error(f));
  if (g_rank == 0) {
    for (int g = 1; g <= n; ++g) {
      if (od[(g - 1) * 2] != g + 0.125 || od[(g - 1) * 2 + 1] != -g || oi[g - 1] != g * 5) {
        expect(false, "gather: global id %d is out of place", g);
        break;
      }
    }
    expect(od[n * 2] == -1 && oi[n] == -1, "gather wrote past N");
  }
  // A repeated id: every rank fails, rank 0's out is untouched.
  std::vector<int> bad = ids;
  int first_of_rank0 = ids.empty() ? -1 : ids[0];
  MPI_Bcast(&first_of_rank0, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (g_rank == g_size - 1 && !bad.empty()) {
    bad[0] = g_size == 1 ? (bad.size() > 1 ? bad[1] : bad[0]) : first_of_rank0;
  }
  std::vector<double> od2(od.size(), -1);
  st = bgrid_mpi_gather_double(f, k, bad.data(), 2, fd.data(), g_rank == 0 ? od2.data() : nullptr);
  if (g_size > 1 || k > 1) {
    expect(st == BGRID_ERROR_INVALID_ARGUMENT, "gather with a repeated id gave %d", st);
    expect(std::strstr(bgrid_mpi_last_error(f), "repeated") != nullptr, "gather message: %s",
           bgrid_mpi_last_error(f));
    if (g_rank == 0) {
      expect(std::all_of(od2.begin(), od2.end(), [](double v) { return v == -1; }),
             "a failed gather wrote to out");
    }
  }
}

// Checks that every rank got status want and a message naming the faulty rank and the needles.
void expect_error(bgrid_mpi_finder* f, const char* what, int st, int want, int bad_rank,
                  const char* needle) {
  const char* msg = bgrid_mpi_last_error(f);
  expect(st == want, "%s: status %s, want %s (%s)", what, bgrid_mpi_status_name(st),
         bgrid_mpi_status_name(want), msg);
  char rank_text[32];
  std::snprintf(rank_text, sizeof rank_text, "rank %d:", bad_rank);
  expect(std::strstr(msg, rank_text) != nullptr, "%s: message '%s' does not name %s", what, msg,
         rank_text);
  if (needle != nullptr) {
    expect(std::strstr(msg, needle) != nullptr, "%s: message '%s' lacks '%s'", what, msg, needle);
  }
  // The same message on every rank.
  char mine[512] = {0}, root[512] = {0};
  std::snprintf(mine, sizeof mine, "%s", msg);
  std::memcpy(root, mine, sizeof mine);
  MPI_Bcast(root, sizeof root, MPI_CHAR, 0, MPI_COMM_WORLD);
  expect(std::strcmp(root, mine) == 0, "%s: rank 0 says '%s', this rank '%s'", what, root, mine);
  if (g_rank == 0) std::printf("%s: %s\n", what, msg);
}

// Bad input: every rank gets the error, none hangs, and the message names the rank and the
// particle at fault (the last rank is the faulty one).
void test_errors(bgrid_mpi_finder* f) {
  const int last = g_size - 1;
  const int n = 600;
  Set s = make_set(3, n, 1, true, 77);
  std::vector<int> ids = initial_share(n, 5);
  char needle[64];

  {  // A global id repeated across ranks (or within the one rank).
    Local l = load(s, ids, n);
    int victim = -1;
    if (g_rank == last && l.n > 1) {
      victim = l.gid[0];
      l.gid[0] = g_size == 1 ? l.gid[1] : 1 + (l.gid[0] == 1);
    }
    MPI_Bcast(&victim, 1, MPI_INT, last, MPI_COMM_WORLD);
    int n_new = -1;
    int st = bgrid_mpi_partition(f, 3, l.n, l.x.data(), l.gid.data(), &n_new);
    expect_error(f, "repeated global id", st, BGRID_ERROR_INVALID_ARGUMENT, last, "repeated");
    expect(n_new == -1, "n_new written on failure");
  }
  {  // A particle missing: the ids no longer fit 1..N.
    Local l = load(s, ids, n);
    int top = -1;
    for (int i = 0; i < l.n; ++i) {
      if (l.gid[i] == n) top = g_rank;
    }
    int holder = -1;
    MPI_Allreduce(&top, &holder, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    // The holder of id N keeps it; the last rank drops another particle, so N is out of range.
    if (g_rank == last) {
      int drop = l.gid[l.n - 1] == n ? l.n - 2 : l.n - 1;
      l.gid[drop] = l.gid[l.n - 1];
      std::memcpy(&l.x[drop * 3], &l.x[(l.n - 1) * 3], sizeof(double) * 3);
      l.h[drop] = l.h[l.n - 1];
      --l.n;
    }
    int n_new = -1;
    int st = bgrid_mpi_partition(f, 3, l.n, l.x.data(), l.gid.data(), &n_new);
    std::snprintf(needle, sizeof needle, "global id %d is out of 1..%d", n, n - 1);
    expect_error(f, "missing global id", st, BGRID_ERROR_INVALID_ARGUMENT, holder, needle);
  }
  {  // dim differs between ranks.
    Local l = load(s, ids, n);
    int n_new = -1;
    int st = bgrid_mpi_partition(f, g_rank == last && g_size > 1 ? 2 : 3, l.n, l.x.data(),
                                 l.gid.data(), &n_new);
    if (g_size > 1) {
      expect_error(f, "dim differs", st, BGRID_ERROR_INVALID_ARGUMENT, last, "dim = 2");
    } else {
      expect(st == BGRID_OK, "partition: %s", bgrid_mpi_last_error(f));
    }
  }
  {  // NaN coordinates on one rank only: partition, halo and find.
    Local l = load(s, ids, n);
    int bad_gid = -1;
    if (g_rank == last && l.n > 0) {
      l.x[(l.n - 1) * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
      bad_gid = l.gid[l.n - 1];
    }
    MPI_Bcast(&bad_gid, 1, MPI_INT, last, MPI_COMM_WORLD);
    std::snprintf(needle, sizeof needle, "global id %d ", bad_gid);
    int n_new = -1;
    int st = bgrid_mpi_partition(f, 3, l.n, l.x.data(), l.gid.data(), &n_new);
    expect_error(f, "NaN in partition", st, BGRID_ERROR_NONFINITE_COORDINATE, last, needle);
    int nghost = -1;
    st = bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), l.n, l.h.data(), 1, &nghost);
    expect_error(f, "NaN in halo", st, BGRID_ERROR_NONFINITE_COORDINATE, last, needle);
    expect(nghost == -1, "nghost written on failure");
    int niac = -1;
    std::vector<int> countiac(l.n + 1);
    st = bgrid_mpi_find(f, 3, l.n, 0, l.x.data(), l.gid.data(), l.n, l.h.data(), 1, 0, &niac,
                        nullptr, nullptr, nullptr, nullptr, countiac.data());
    expect_error(f, "NaN in find", st, BGRID_ERROR_NONFINITE_COORDINATE, last, needle);
  }
  // A good distribution, then halo faults.
  Local l = load(s, ids, n);
  if (!distribute(f, s, l)) return;
  {  // skf differs.
    int nghost = -1;
    int st = bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), l.n, l.h.data(),
                            g_rank == last && g_size > 1 ? 2 : 1, &nghost);
    if (g_size > 1)
      expect_error(f, "skf differs", st, BGRID_ERROR_INVALID_ARGUMENT, last, "skf = 2");
  }
  {  // The h form (nh) differs: the last rank passes one h for all.
    int nghost = -1;
    int nh = g_rank == last && g_size > 1 ? 1 : l.n;
    int st = bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), nh, l.h.data(), 1, &nghost);
    if (g_size > 1) expect_error(f, "nh differs", st, BGRID_ERROR_INVALID_ARGUMENT, last, "nh = 1");
  }
  {  // One h for all, but not the same h on every rank.
    int nghost = -1;
    double h = g_rank == last && g_size > 1 ? 0.125 : 0.0625;
    int st = bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), 1, &h, 1, &nghost);
    if (g_size > 1) {
      expect_error(f, "h differs", st, BGRID_ERROR_INVALID_SMOOTHING_LENGTH, last,
                   "h = 0.125 differs from rank 0's h = 0.0625");
    } else {
      expect(st == BGRID_OK, "halo with one h: %s", bgrid_mpi_last_error(f));
    }
  }
  {  // Too small arrays for the ghosts on one rank: every rank fails, nothing is written.
    std::vector<int> gid_before(l.gid);
    int nghost = -1;
    int maxn = g_rank == last && g_size > 1 ? l.n : l.cap;
    int st = bgrid_mpi_halo(f, 3, l.n, maxn, l.x.data(), l.gid.data(), l.n, l.h.data(), 1, &nghost);
    if (g_size > 1) {
      expect_error(f, "ghost capacity", st, BGRID_ERROR_CAPACITY_EXCEEDED, last, "do not fit");
      expect(nghost >= 0, "the required ghost count is not reported");
      expect(gid_before == l.gid, "a failed halo wrote to gid");
    }
  }
  {  // The finder is still usable; a too small pair list on one rank fails every rank.
    int nghost = -1;
    int st =
        bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), l.n, l.h.data(), 1, &nghost);
    expect(st == BGRID_OK, "halo after errors: %s", bgrid_mpi_last_error(f));
    const int m = l.n + nghost;
    std::vector<int> countiac(m), pi(20000), pj(20000);
    std::vector<double> w(20000), dwdx(60000);
    int niac = -1;
    int cap = g_rank == last ? 1 : 20000;
    st = bgrid_mpi_find(f, 3, l.n, nghost, l.x.data(), l.gid.data(), m, l.h.data(), 1, cap, &niac,
                        pi.data(), pj.data(), w.data(), dwdx.data(), countiac.data());
    expect_error(f, "pair capacity", st, BGRID_ERROR_CAPACITY_EXCEEDED, last,
                 "max_interaction = 1");
    // A global id held twice among locals and ghosts.
    {
      std::vector<int> dup(l.gid);
      if (g_rank == last && m > 1) dup[m - 1] = dup[0];
      st = bgrid_mpi_find(f, 3, l.n, nghost, l.x.data(), dup.data(), m, l.h.data(), 1, 20000, &niac,
                          pi.data(), pj.data(), w.data(), dwdx.data(), countiac.data());
      expect_error(f, "held twice", st, BGRID_ERROR_INVALID_ARGUMENT, last, "held twice");
    }
  }
  {  // A bad h on one rank.
    std::vector<double> h(l.h);
    int bad_gid = -1;
    if (g_rank == last && l.n > 0) {
      h[0] = -1;
      bad_gid = l.gid[0];
    }
    MPI_Bcast(&bad_gid, 1, MPI_INT, last, MPI_COMM_WORLD);
    std::snprintf(needle, sizeof needle, "global id %d ", bad_gid);
    int nghost = -1;
    int st = bgrid_mpi_halo(f, 3, l.n, l.cap, l.x.data(), l.gid.data(), l.n, h.data(), 1, &nghost);
    expect_error(f, "bad h", st, BGRID_ERROR_INVALID_SMOOTHING_LENGTH, last, needle);
  }
  {  // Migration with too small an output on one rank.
    std::vector<double> out(static_cast<std::size_t>(l.cap));
    int st =
        bgrid_mpi_migrate_double(f, 1, l.h.data(), g_rank == last ? l.n - 1 : l.cap, out.data());
    expect_error(f, "migrate capacity", st, BGRID_ERROR_INVALID_ARGUMENT, last, "max_out");
  }
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  std::string mode = argc > 1 ? argv[1] : "";
  bgrid_mpi_finder* f = nullptr;
  int st = mode == "fortran-handle" || mode == "pairs"
               ? bgrid_mpi_create_f(static_cast<int>(MPI_Comm_c2f(MPI_COMM_WORLD)), &f)
               : bgrid_mpi_create(MPI_COMM_WORLD, &f);
  expect(st == BGRID_OK && f != nullptr, "create: status %d", st);
  expect(std::strcmp(bgrid_mpi_status_name(BGRID_ERROR_MPI), "MPI error") == 0 &&
             std::strcmp(bgrid_mpi_status_name(BGRID_ERROR_CAPACITY_EXCEEDED),
                         bgrid_status_name(BGRID_ERROR_CAPACITY_EXCEEDED)) == 0,
         "bgrid_mpi_status_name");
  if (f != nullptr) {
    if (mode == "pairs") {
      test_pairs(f);
    } else if (mode == "migrate") {
      test_migrate(f);
    } else if (mode == "ghosts") {
      test_ghosts(f);
    } else if (mode == "gather") {
      test_gather(f);
    } else if (mode == "errors") {
      test_errors(f);
    } else {
      expect(false, "unknown mode '%s'", mode.c_str());
    }
  }
  bool ok = all_ok();
  if (g_rank == 0) std::printf("%s on %d ranks: %s\n", mode.c_str(), g_size, ok ? "ok" : "FAILED");
  bgrid_mpi_destroy(f);
  MPI_Finalize();
  return ok ? 0 : 1;
}
