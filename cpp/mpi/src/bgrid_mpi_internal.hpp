// Internal entry points of bgrid_mpi: the geometric decisions of bgrid_mpi_partition and
// bgrid_mpi_halo, without any communication, so that a tool can run them for P ranks inside one
// process (the halo-volume study of tests/mpi/scale) and get exactly what P real ranks would.
// Not installed and not part of the C API; the library's calls use these same functions.
#ifndef BGRID_MPI_INTERNAL_HPP
#define BGRID_MPI_INTERNAL_HPP

#include <vector>

namespace bgrid_mpi_internal {

/// The recursive coordinate bisection of bgrid_mpi_partition. x(dim, N) holds every particle,
/// particle g - 1 being global id g; ranks [r0, r0 + p) share the particles order[lo, hi), which
/// the call reorders. owner[g - 1] receives the rank of global id g. The whole partition is
/// bisect(dim, x, order, 0, N, 0, P, owner) with order = 0, 1, ..., N - 1.
void bisect(int dim, const std::vector<double>& x, std::vector<int>& order, int lo, int hi, int r0,
            int p, std::vector<int>& owner);

/// The box a rank announces in bgrid_mpi_halo: box[0] = 1 when n > 0 (else 0 and nothing else
/// is set), box[1 + d] and box[4 + d] the least and largest x(d) of the n particles x(dim, n).
void bounding_box(int dim, int n, const double* x, double box[7]);

/// The ghosts a rank sends in bgrid_mpi_halo: for each other rank r (in increasing order) with
/// particles, the local indices i (0-based, increasing) of x(dim, n) within reach of r's box
/// (boxes: 7 doubles per rank, as bounding_box writes them) are appended to send_index, and
/// send_counts[r] is their number (send_counts gets size entries, 0 for this rank). h holds one
/// value for all (uniform_h) or n values; hmax is the largest h over all ranks.
void select_ghosts(int dim, int n, const double* x, const double* h, bool uniform_h, double hmax,
                   int skf, int rank, int size, const double* boxes, std::vector<int>& send_counts,
                   std::vector<int>& send_index);

}  // namespace bgrid_mpi_internal

#endif  // BGRID_MPI_INTERNAL_HPP
