/* A C program on an installed bgrid_mpi: 2-D particles spread over the ranks, partitioned,
 * migrated, given ghosts, and each rank's pairs checked against bgrid_find on the whole set
 * (global ids, order, w bit for bit). Exit status 0 when every rank agrees. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <bgrid/bgrid.h>
#include <bgrid/bgrid_mpi.h>

enum { N = 400, DIM = 2, MAXP = 20000 };

static double coord(unsigned long long* state) {
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*state >> 11) / 9007199254740992.0;
}

int main(int argc, char** argv) {
  static double xall[N * DIM], x[N * DIM], w_all[MAXP], w[MAXP], dwdx_all[MAXP * DIM],
      dwdx[MAXP * DIM];
  static int gid[N], pi_all[MAXP], pj_all[MAXP], cnt_all[N], pi[MAXP], pj[MAXP], cnt[N];
  double h = 0.06;
  unsigned long long state = 12345;
  int rank, size, n = 0, n_new = 0, nghost = 0, niac_all = 0, niac = 0, bad = 0, total = 0;
  int i, k, q;
  bgrid_finder* serial = NULL;
  bgrid_mpi_finder* f = NULL;

  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (i = 0; i < N * DIM; ++i) xall[i] = coord(&state);
  if (bgrid_create(&serial) != BGRID_OK ||
      bgrid_find(serial, DIM, N, xall, 1, &h, 1, MAXP, &niac_all, pi_all, pj_all, w_all, dwdx_all,
                 cnt_all) != BGRID_OK) {
    fprintf(stderr, "serial find failed\n");
    bad = 1;
  }
  for (i = 0; i < N; ++i) {
    if (i % size != rank) continue;
    memcpy(&x[n * DIM], &xall[i * DIM], sizeof(double) * DIM);
    gid[n++] = i + 1;
  }
  if (bgrid_mpi_create(MPI_COMM_WORLD, &f) != BGRID_OK ||
      bgrid_mpi_partition(f, DIM, n, x, gid, &n_new) != BGRID_OK ||
      bgrid_mpi_migrate_double(f, DIM, x, N, x) != BGRID_OK ||
      bgrid_mpi_migrate_int(f, 1, gid, N, gid) != BGRID_OK ||
      bgrid_mpi_halo(f, DIM, n_new, N, x, gid, 1, &h, 1, &nghost) != BGRID_OK ||
      bgrid_mpi_find(f, DIM, n_new, nghost, x, gid, 1, &h, 1, MAXP, &niac, pi, pj, w, dwdx, cnt) !=
          BGRID_OK) {
    fprintf(stderr, "rank %d: %s\n", rank, bgrid_mpi_last_error(f));
    bad = 1;
  }
  if (!bad) {
    static char mine[N + 1];
    for (i = 0; i < n_new; ++i) mine[gid[i]] = 1;
    q = 0;
    for (k = 0; k < niac_all && !bad; ++k) {
      if (!mine[pi_all[k]] && !mine[pj_all[k]]) continue;
      if (q >= niac || gid[pi[q] - 1] != pi_all[k] || gid[pj[q] - 1] != pj_all[k] ||
          memcmp(&w[q], &w_all[k], sizeof(double)) != 0) {
        fprintf(stderr, "rank %d: pair %d differs from the one-process pair %d\n", rank, q + 1,
                k + 1);
        bad = 1;
      }
      ++q;
    }
    if (q != niac) bad = 1;
  }
  MPI_Allreduce(&bad, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0)
    printf("consumer on %d ranks: %d pairs in all, %s\n", size, niac_all, total ? "FAILED" : "ok");
  bgrid_mpi_destroy(f);
  bgrid_destroy(serial);
  MPI_Finalize();
  return total ? 1 : 0;
}
