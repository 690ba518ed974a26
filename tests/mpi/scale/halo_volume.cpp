// bgrid_mpi_halo_volume: how many particles and ghosts each of P ranks holds, and how many
// bytes a step moves, for P = 1, 2, 4, ..., Pmax, computed in one process with the library's own
// partition and ghost selection (halo_model.hpp).
//
//   bgrid_mpi_halo_volume OUT.dat [--cavity M] [--lattice3d M] [--pmax P]
//
// Defaults: the 1000 x 1000 cavity (with its 8000 virtual particles), the 100^3 lattice, and
// Pmax = 1024. One line per set and P; the columns are described in the file's header.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "halo_model.hpp"

namespace {

// The fields a distributed Liu & Liu step (summation density, physical viscosity, XSPH, as the
// cavity runs) moves per ghost, in doubles and ints:
//   the halo itself      x (dim doubles), h (1 double: a Liu program passes its hsml array, one h
//                        per particle) and the global id (1 int);
//   after the halo       the state the pair loops read of a neighbour: mass, vx (dim), u, rho
//                        (dim + 3 doubles) and itype (1 int), from which the ghost's eta, p and c
//                        follow locally (viscosity and the equation of state are per particle);
//   after the density    rho (1 double);
//   in int_force         the viscous strain tensor T_ab (dim (dim + 1) / 2 doubles), a pair sum
//                        that only the owner can complete.
int step_doubles(int dim) {
  return dim + 1 + (dim + 3) + 1 + dim * (dim + 1) / 2;
}
constexpr int kStepInts = 2;

void usage() {
  std::fprintf(stderr,
               "usage: bgrid_mpi_halo_volume OUT.dat [--cavity M] [--lattice3d M] [--pmax P]\n"
               "  M >= 1 particles per side (cavity: 1000, lattice3d: 100), P >= 1 (1024)\n");
}

bool parse_positive(const char* text, int* value) {
  char* end = nullptr;
  long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 1 << 20) return false;
  *value = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage();
    return 2;
  }
  int cavity_m = 1000, lattice_m = 100, pmax = 1024;
  for (int k = 2; k < argc; k += 2) {
    int* target = std::strcmp(argv[k], "--cavity") == 0      ? &cavity_m
                  : std::strcmp(argv[k], "--lattice3d") == 0 ? &lattice_m
                  : std::strcmp(argv[k], "--pmax") == 0      ? &pmax
                                                             : nullptr;
    if (target == nullptr || k + 1 >= argc || !parse_positive(argv[k + 1], target)) {
      usage();
      return 2;
    }
  }
  if (static_cast<long long>(lattice_m) * lattice_m * lattice_m > 50000000LL) {
    std::fprintf(stderr, "bgrid_mpi_halo_volume: --lattice3d %d is too large\n", lattice_m);
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (out == nullptr) {
    std::fprintf(stderr, "bgrid_mpi_halo_volume: cannot write %s\n", argv[1]);
    return 1;
  }
  std::fprintf(
      out,
      "# Halo volume of bgrid_mpi for P ranks, from the library's own bisection and ghost\n"
      "# selection run in one process (bgrid_mpi_halo_volume).\n"
      "# local: particles per rank after partition; ghosts: other ranks' particles within\n"
      "# reach of a rank's box, as bgrid_mpi_halo selects them; balance = local_max /\n"
      "# local_mean; peers: ranks a rank receives ghosts from.\n"
      "# upd_*: bytes one bgrid_mpi_update_ghosts_double of one field receives (8 per\n"
      "# ghost), largest rank and all ranks. step_*: the same for a Liu step (halo: x, h,\n"
      "# gid; then mass, vx, u, rho, itype; rho after the density; the strain tensor):\n"
      "# 2-D 12 doubles + 2 ints = 104 B per ghost, 3-D 17 doubles + 2 ints = 144 B.\n"
      "# part_rank: bytes every rank receives in one bgrid_mpi_partition (all N ids and\n"
      "# coordinates, 4 + 8 dim per particle); bisect_s: seconds of the bisection, which\n"
      "# every rank computes whole, and select_s: of rank 0's ghost selection, which tests\n"
      "# each local particle against the box of every rank (both on one core of this machine,\n"
      "# loaded).\n"
      "# set dim N P local_max local_mean balance ghost_max ghost_mean ghost_per_local "
      "peers_max peers_mean upd_max upd_total step_max step_total part_rank bisect_s select_s\n");
  std::vector<halo_model::Set> sets;
  sets.push_back(halo_model::cavity(cavity_m));
  sets.push_back(halo_model::lattice3d(lattice_m));
  for (const halo_model::Set& s : sets) {
    // Two blank lines between the sets: gnuplot's index 0 and index 1.
    if (&s != &sets.front()) std::fprintf(out, "\n\n");
    const long long per_ghost =
        8LL * step_doubles(s.dim) + static_cast<long long>(sizeof(int)) * kStepInts;
    for (int P = 1; P <= pmax; P *= 2) {
      auto t0 = std::chrono::steady_clock::now();
      halo_model::Ranks r = halo_model::model(s, P, false);
      double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      long long local_sum = 0, ghost_sum = 0, peer_sum = 0;
      int local_max = 0, peer_max = 0;
      long long ghost_max = 0;
      for (int k = 0; k < P; ++k) {
        local_sum += r.local[k];
        local_max = std::max(local_max, r.local[k]);
        ghost_sum += r.ghosts[k];
        ghost_max = std::max(ghost_max, r.ghosts[k]);
        peer_sum += r.peers[k];
        peer_max = std::max(peer_max, r.peers[k]);
      }
      if (local_sum != s.n) {
        std::fprintf(stderr,
                     "bgrid_mpi_halo_volume: %s, P = %d: %lld particles on the ranks, "
                     "not %d\n",
                     s.name.c_str(), P, local_sum, s.n);
        return 1;
      }
      const double local_mean = static_cast<double>(local_sum) / P;
      const double ghost_mean = static_cast<double>(ghost_sum) / P;
      std::fprintf(
          out,
          "%s %d %d %d %d %.1f %.4f %lld %.1f %.4f %d %.2f %lld %lld %lld %lld %lld %.3f %.4f\n",
          s.name.c_str(), s.dim, s.n, P, local_max, local_mean, local_max / local_mean, ghost_max,
          ghost_mean, ghost_mean / local_mean, peer_max, static_cast<double>(peer_sum) / P,
          8 * ghost_max, 8 * ghost_sum, per_ghost * ghost_max, per_ghost * ghost_sum,
          static_cast<long long>(s.n) * (4 + 8 * s.dim), r.bisect_seconds, r.select_seconds);
      std::fflush(out);
      std::fprintf(stderr, "%s P = %d: %.2f s\n", s.name.c_str(), P, seconds);
    }
  }
  return std::fclose(out) == 0 ? 0 : 1;
}
