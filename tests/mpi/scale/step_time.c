/*
 * bgrid_mpi_step_time: the time of the distributed part of one Liu & Liu step on the shear
 * cavity, on the ranks it is started on:
 *
 *   mpiexec -n P bgrid_mpi_step_time M [STEPS]
 *
 * The set is the cavity of legacy_sph with M particles per side (M * M water particles and 8M
 * virtual ones, h = dx, cubic spline). The particles start in contiguous blocks of global ids,
 * as a program that reads one file holds them. Each step runs what the distributed step needs
 * of bgrid_mpi, in its order:
 *   partition and migrate   x, global id, the state (vx, mass, rho, u: 5 doubles) and itype;
 *   halo;
 *   find                    the pair list of the locals with w and dwdx;
 *   ghost updates           the state (5 doubles) and itype after the halo, rho after the
 *                           density, the strain tensor (3 doubles) after its pair sum.
 * No SPH arithmetic is done and the particles do not move, so every step does the same work;
 * the first step (the real migration, the first allocations) is not timed. Rank 0 prints one
 * line per timed step: the step number and the seconds of the slowest rank for the whole step
 * and for each part.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bgrid/bgrid_mpi.h"

enum { kParts = 4, kState = 5 };

static int fail(bgrid_mpi_finder* f, const char* what, int st) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    fprintf(stderr, "bgrid_mpi_step_time: %s: %s: %s\n", what, bgrid_mpi_status_name(st),
            bgrid_mpi_last_error(f));
  }
  return 1;
}

/* Global id g (1-based) of the cavity of side m: its coordinates, as shear_cavity and
 * virt_part place them. */
static void cavity_point(int m, int g, double* p) {
  const double xl = (double)1.e-3f * ((double)m / 40.0);
  const double dx = xl / m;
  int k = g - 1;
  if (k < m * m) {
    int i = k / m + 1, j = k % m + 1;
    p[0] = (i - 1) * dx + dx / 2.;
    p[1] = (j - 1) * dx + dx / 2.;
    return;
  }
  k -= m * m;
  if (k < 2 * m + 1) {
    p[0] = k * dx / 2;
    p[1] = xl;
    return;
  }
  k -= 2 * m + 1;
  if (k < 2 * m + 1) {
    p[0] = k * dx / 2;
    p[1] = 0.;
    return;
  }
  k -= 2 * m + 1;
  if (k < 2 * m - 1) {
    p[0] = 0.;
    p[1] = (k + 1) * dx / 2;
    return;
  }
  k -= 2 * m - 1;
  p[0] = xl;
  p[1] = (k + 1) * dx / 2;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int m = argc > 1 ? atoi(argv[1]) : 0;
  int steps = argc > 2 ? atoi(argv[2]) : 3;
  if (m < 2 || m > 4000 || steps < 1 || steps > 1000) {
    if (rank == 0) fprintf(stderr, "usage: mpiexec -n P bgrid_mpi_step_time M [STEPS]\n");
    MPI_Finalize();
    return 2;
  }
  const int dim = 2, skf = 1;
  const int N = m * m + 8 * m;
  const double h = (double)1.e-3f * ((double)m / 40.0) / m;
  /* Every rank may end with up to all particles as locals plus ghosts. */
  const int maxn = N;
  const int first = (int)((long long)N * rank / size),
            last = (int)((long long)N * (rank + 1) / size);
  int n = last - first;
  double* x = malloc(sizeof(double) * dim * maxn);
  double* state = malloc(sizeof(double) * kState * maxn);
  double* rho = malloc(sizeof(double) * maxn);
  double* strain = malloc(sizeof(double) * 3 * maxn);
  int* gid = malloc(sizeof(int) * maxn);
  int* itype = malloc(sizeof(int) * maxn);
  int* countiac = malloc(sizeof(int) * maxn);
  if (!x || !state || !rho || !strain || !gid || !itype || !countiac) {
    fprintf(stderr, "bgrid_mpi_step_time: out of memory\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  for (int k = 0; k < n; ++k) {
    gid[k] = first + k + 1;
    cavity_point(m, gid[k], &x[(size_t)k * dim]);
    for (int c = 0; c < kState; ++c) state[(size_t)k * kState + c] = gid[k] + 0.25 * c;
    itype[k] = gid[k] <= m * m ? 2 : -2;
  }
  int max_interaction = 0;
  int *pair_i = NULL, *pair_j = NULL;
  double *w = NULL, *dwdx = NULL;
  bgrid_mpi_finder* f = NULL;
  int st = bgrid_mpi_create(MPI_COMM_WORLD, &f);
  if (st != BGRID_OK) return fail(f, "create", st);
  for (int step = 0; step <= steps; ++step) {
    double t[kParts + 1];
    MPI_Barrier(MPI_COMM_WORLD);
    t[0] = MPI_Wtime();
    int n_new = 0;
    st = bgrid_mpi_partition(f, dim, n, x, gid, &n_new);
    if (st == BGRID_OK) st = bgrid_mpi_migrate_double(f, dim, x, maxn, x);
    if (st == BGRID_OK) st = bgrid_mpi_migrate_int(f, 1, gid, maxn, gid);
    if (st == BGRID_OK) st = bgrid_mpi_migrate_double(f, kState, state, maxn, state);
    if (st == BGRID_OK) st = bgrid_mpi_migrate_int(f, 1, itype, maxn, itype);
    if (st != BGRID_OK) return fail(f, "partition and migrate", st);
    n = n_new;
    t[1] = MPI_Wtime();
    int nghost = 0;
    double hh = h;
    st = bgrid_mpi_halo(f, dim, n, maxn, x, gid, 1, &hh, skf, &nghost);
    if (st != BGRID_OK) return fail(f, "halo", st);
    t[2] = MPI_Wtime();
    int niac = 0;
    for (;;) {
      st = bgrid_mpi_find(f, dim, n, nghost, x, gid, 1, &hh, skf, max_interaction, &niac, pair_i,
                          pair_j, w, dwdx, countiac);
      if (st != BGRID_ERROR_CAPACITY_EXCEEDED) break;
      /* The capacity protocol: each rank learns its own count; all grow and call again. */
      int need = niac > max_interaction ? niac : max_interaction;
      free(pair_i);
      free(pair_j);
      free(w);
      free(dwdx);
      max_interaction = need + need / 8 + 1;
      pair_i = malloc(sizeof(int) * max_interaction);
      pair_j = malloc(sizeof(int) * max_interaction);
      w = malloc(sizeof(double) * max_interaction);
      dwdx = malloc(sizeof(double) * dim * max_interaction);
      if (!pair_i || !pair_j || !w || !dwdx) {
        fprintf(stderr, "bgrid_mpi_step_time: out of memory for %d pairs\n", max_interaction);
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
    }
    if (st != BGRID_OK) return fail(f, "find", st);
    t[3] = MPI_Wtime();
    for (int k = 0; k < n; ++k) {
      rho[k] = countiac[k];
      for (int c = 0; c < 3; ++c) strain[(size_t)k * 3 + c] = countiac[k] + c;
    }
    st = bgrid_mpi_update_ghosts_double(f, kState, state);
    if (st == BGRID_OK) st = bgrid_mpi_update_ghosts_int(f, 1, itype);
    if (st == BGRID_OK) st = bgrid_mpi_update_ghosts_double(f, 1, rho);
    if (st == BGRID_OK) st = bgrid_mpi_update_ghosts_double(f, 3, strain);
    if (st != BGRID_OK) return fail(f, "update ghosts", st);
    t[4] = MPI_Wtime();
    double part[kParts + 1], slowest[kParts + 1];
    part[0] = t[4] - t[0];
    for (int p = 1; p <= kParts; ++p) part[p] = t[p] - t[p - 1];
    MPI_Reduce(part, slowest, kParts + 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    long long pairs = niac, ghosts = nghost, all_pairs = 0, all_ghosts = 0;
    MPI_Reduce(&pairs, &all_pairs, 1, MPI_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    MPI_Reduce(&ghosts, &all_ghosts, 1, MPI_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank == 0 && step > 0) {
      printf(
          "step %d N %d ranks %d total %.4f partition_migrate %.4f halo %.4f find %.4f "
          "update %.4f pairs %lld ghosts %lld\n",
          step, N, size, slowest[0], slowest[1], slowest[2], slowest[3], slowest[4], all_pairs,
          all_ghosts);
      fflush(stdout);
    }
  }
  bgrid_mpi_destroy(f);
  free(x);
  free(state);
  free(rho);
  free(strain);
  free(gid);
  free(itype);
  free(countiac);
  free(pair_i);
  free(pair_j);
  free(w);
  free(dwdx);
  MPI_Finalize();
  return 0;
}
