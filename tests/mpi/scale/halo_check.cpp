// mpi.halo_volume_matches_ranks: the in-process halo of halo_model.hpp (what
// bgrid_mpi_halo_volume counts) against the real bgrid_mpi_partition, migrate and halo on P = 1,
// 2, 3 and 4 ranks (sub-communicators of MPI_COMM_WORLD, which needs 4 processes). For each set
// and P, every rank's local and ghost counts and the global ids of its locals and ghosts, in
// order, must be those of the model. The particles start spread over the ranks in a scrambled
// order, so that the partition really moves them.
#include <mpi.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bgrid/bgrid_mpi.h"
#include "halo_model.hpp"

namespace {

// Runs the library on comm and returns, on the communicator's rank 0, the global ids of each
// rank's locals then ghosts, with the counts. Returns false (on every rank) if a call failed.
bool real_halo(MPI_Comm comm, const halo_model::Set& s, std::vector<std::vector<int>>& ids,
               std::vector<int>& local, std::vector<int>& ghosts) {
  int rank = 0, P = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &P);
  const int dim = s.dim;
  const bool per_particle_h = s.h.size() > 1;
  std::vector<double> x, h;
  std::vector<int> gid;
  for (int g = 0; g < s.n; ++g) {
    if (static_cast<int>((static_cast<long long>(g) * 7919 + 13) % P) != rank) continue;
    gid.push_back(g + 1);
    for (int d = 0; d < dim; ++d) x.push_back(s.x[static_cast<std::size_t>(g) * dim + d]);
    if (per_particle_h) h.push_back(s.h[g]);
  }
  if (!per_particle_h) h = s.h;
  int n = static_cast<int>(gid.size());
  bgrid_mpi_finder* f = nullptr;
  int st = bgrid_mpi_create(comm, &f);
  int n_new = 0;
  if (st == BGRID_OK) st = bgrid_mpi_partition(f, dim, n, x.data(), gid.data(), &n_new);
  // Room for every particle as a ghost: the counts are what is checked, not the capacity.
  const int maxn = n_new + s.n;
  std::vector<double> x2(static_cast<std::size_t>(maxn) * dim), h2(per_particle_h ? maxn : 1);
  std::vector<int> gid2(maxn);
  if (st == BGRID_OK) st = bgrid_mpi_migrate_double(f, dim, x.data(), maxn, x2.data());
  if (st == BGRID_OK) st = bgrid_mpi_migrate_int(f, 1, gid.data(), maxn, gid2.data());
  if (st == BGRID_OK && per_particle_h) {
    st = bgrid_mpi_migrate_double(f, 1, h.data(), maxn, h2.data());
  } else {
    h2 = h;
  }
  int nghost = 0;
  if (st == BGRID_OK) {
    st = bgrid_mpi_halo(f, dim, n_new, maxn, x2.data(), gid2.data(), per_particle_h ? n_new : 1,
                        h2.data(), s.skf, &nghost);
  }
  if (st != BGRID_OK) {
    if (rank == 0) {
      std::printf("%s on %d ranks: %s: %s\n", s.name.c_str(), P, bgrid_mpi_status_name(st),
                  bgrid_mpi_last_error(f));
    }
    bgrid_mpi_destroy(f);
    return false;
  }
  bgrid_mpi_destroy(f);
  int counts[2] = {n_new, nghost};
  std::vector<int> all(2 * P);
  MPI_Gather(counts, 2, MPI_INT, all.data(), 2, MPI_INT, 0, comm);
  std::vector<int> sizes(P), displs(P + 1, 0);
  for (int r = 0; r < P; ++r) {
    sizes[r] = all[2 * r] + all[2 * r + 1];
    displs[r + 1] = displs[r] + sizes[r];
  }
  std::vector<int> every(rank == 0 ? displs[P] : 0);
  MPI_Gatherv(gid2.data(), n_new + nghost, MPI_INT, every.data(), sizes.data(), displs.data(),
              MPI_INT, 0, comm);
  if (rank == 0) {
    ids.assign(P, {});
    local.assign(P, 0);
    ghosts.assign(P, 0);
    for (int r = 0; r < P; ++r) {
      local[r] = all[2 * r];
      ghosts[r] = all[2 * r + 1];
      ids[r].assign(every.begin() + displs[r], every.begin() + displs[r + 1]);
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int world_rank = 0, world_size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  if (world_size != 4) {
    if (world_rank == 0) std::printf("run on 4 processes, not %d\n", world_size);
    MPI_Finalize();
    return 1;
  }
  const std::vector<halo_model::Set> sets = {halo_model::cavity(30), halo_model::lattice3d(10),
                                             halo_model::scattered2d(1500, 20261217)};
  int failures = 0;
  for (int P = 1; P <= 4; ++P) {
    MPI_Comm comm = MPI_COMM_NULL;
    MPI_Comm_split(MPI_COMM_WORLD, world_rank < P ? 0 : MPI_UNDEFINED, world_rank, &comm);
    if (comm == MPI_COMM_NULL) continue;
    for (const halo_model::Set& s : sets) {
      std::vector<std::vector<int>> ids;
      std::vector<int> local, ghosts;
      if (!real_halo(comm, s, ids, local, ghosts)) {
        ++failures;
        continue;
      }
      if (world_rank != 0) continue;
      halo_model::Ranks m = halo_model::model(s, P, true);
      long long ghost_sum = 0;
      for (int r = 0; r < P; ++r) {
        ghost_sum += ghosts[r];
        const bool same = local[r] == m.local[r] && ghosts[r] == m.ghosts[r] && ids[r] == m.gid[r];
        std::printf("%-18s P = %d rank %d: local %5d (model %5d), ghosts %5d (model %5lld)%s\n",
                    s.name.c_str(), P, r, local[r], m.local[r], ghosts[r], m.ghosts[r],
                    same ? "" : "  <-- differs");
        if (!same) {
          ++failures;
          if (local[r] == m.local[r] && ghosts[r] == m.ghosts[r]) {
            std::printf("  the same counts, but other global ids\n");
          }
        }
      }
      // A halo that finds nothing would agree with a model that finds nothing.
      if (P > 1 && ghost_sum == 0) {
        std::printf("%s on %d ranks: no ghosts at all\n", s.name.c_str(), P);
        ++failures;
      }
    }
    MPI_Comm_free(&comm);
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (world_rank == 0) {
    if (total == 0) {
      std::printf("the model's halo is the library's on 1 to 4 ranks\n");
    } else {
      std::printf("%d differences\n", total);
    }
  }
  MPI_Finalize();
  return total == 0 ? 0 : 1;
}
