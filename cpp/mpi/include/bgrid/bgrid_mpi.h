/*
 * bgrid_mpi.h - the pair finder of bgrid over MPI ranks, byte-identical to one process.
 *
 * Each rank holds some of the N particles of a simulation, each with its global id (1..N over
 * all ranks). bgrid assigns space to ranks (partition), moves the particles and any caller field
 * there (migrate), copies to each rank the other ranks' particles within reach of its own
 * (halo), and finds the pair list of each rank's particles (find). Every pair of a local particle
 * is on its rank, in the order of global ids, with the same bits of w and dwdx as the
 * one-process finder of bgrid.h gives for the whole set: so every per-particle sum a program
 * runs over that list runs in the one-process order, and its results are the same, bit for bit,
 * on any number of ranks.
 *
 * Conventions (those of bgrid.h): only int, double, pointers and the communicator cross the
 * boundary; arrays are column-major as Fortran passes them, x(dim, n) is
 * x[(i-1)*dim + (d-1)]; particle indices in pair lists are 1-based; global ids are 1-based.
 * No function throws, calls exit() or MPI_Abort, or writes to a terminal.
 *
 * Every function that takes a finder is collective: all ranks of the finder's communicator must
 * call it, with the same dim, skf and ncomp. Errors are agreed on collectively before any rank
 * returns, so that every rank returns the same status (none returns while another waits), and
 * bgrid_mpi_last_error() gives on every rank the same message, which names the rank and the
 * particle (by global id) at fault, e.g. "rank 2: global id 17 (local particle 5): x(2) is NaN".
 * When several ranks fail, status and message are those of the lowest of them, except that a
 * capacity shortfall (BGRID_ERROR_CAPACITY_EXCEEDED) gives way to any other error. A failed call
 * changes none of the caller's arrays (but the count outputs documented below), and leaves the
 * finder's plans as they were.
 * Not agreed on: BGRID_ERROR_MPI (a failed MPI call), and running out of memory for the buffers
 * of an exchange after the checks; the rank that meets one returns it at once, and the others
 * may then wait in the exchange. Both mean that the run cannot go on.
 *
 * The usual step of a distributed SPH program:
 *   bgrid_mpi_partition(f, dim, n, x, gid, &n_new);       new owners, a migration plan
 *   bgrid_mpi_migrate_double(f, dim, x, maxn, x);         coordinates (in place is fine)
 *   bgrid_mpi_migrate_int(f, 1, gid, maxn, gid);          global ids
 *   bgrid_mpi_migrate_double(f, 1, h, maxn, h);           ... and every other field
 *   n = n_new;
 *   bgrid_mpi_halo(f, dim, n, maxn, x, gid, nh, h, skf, &nghost);   ghosts after the locals
 *   bgrid_mpi_find(f, dim, n, nghost, x, gid, nh', h, skf, max_interaction, &niac, pair_i,
 *                  pair_j, w, dwdx, countiac);
 *   bgrid_mpi_update_ghosts_double(f, 1, rho);            owners' values into the ghost slots
 *   bgrid_mpi_gather_double(f, n, gid, 1, rho, rho_all);  rank 0: rho_all(N) in global-id order
 * (nh' is 1 when nh is 1, else n + nghost.)
 */
#ifndef BGRID_MPI_H
#define BGRID_MPI_H

#include <mpi.h>

#include "bgrid/bgrid.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @defgroup bgrid_mpi_c C API over MPI ranks
 *
 * Status codes are those of bgrid.h (BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT, ...), plus
 * BGRID_ERROR_MPI when an MPI call fails.
 */

/** An MPI call failed (its error string is in the message). */
#define BGRID_ERROR_MPI 7

/** bgrid_status_name, and "MPI error" for BGRID_ERROR_MPI. Never NULL; the string is static. */
const char* bgrid_mpi_status_name(int status);

/** The opaque distributed finder: a duplicate of the communicator, the migration plan of the
 *  last partition, the ghost plan of the last halo, and a serial finder with its buffers. */
typedef struct bgrid_mpi_finder bgrid_mpi_finder;

/**
 * Creates a distributed finder on a communicator (collective). The finder works on a duplicate
 * of comm, so that its messages never mix with the caller's.
 * @param out  [out] the new finder; NULL on failure
 * @return BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT (out NULL, comm MPI_COMM_NULL, MPI not
 *         initialised), BGRID_ERROR_OUT_OF_MEMORY or BGRID_ERROR_MPI.
 */
int bgrid_mpi_create(MPI_Comm comm, bgrid_mpi_finder** out);

/** bgrid_mpi_create with a Fortran communicator handle (an integer, as `MPI_COMM_WORLD` is in
 *  `use mpi`), converted with MPI_Comm_f2c. */
int bgrid_mpi_create_f(int fortran_comm, bgrid_mpi_finder** out);

/** Destroys a finder (collective: it frees the duplicated communicator). NULL does nothing. */
void bgrid_mpi_destroy(bgrid_mpi_finder* finder);

/** The message of the finder's last failed call, "" after a success; the same on every rank.
 *  For a NULL finder, a static message saying so. Never NULL. */
const char* bgrid_mpi_last_error(const bgrid_mpi_finder* finder);

/** This rank and the number of ranks of the finder's communicator (NULL pointers are skipped).
 *  @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (finder NULL). Not collective. */
int bgrid_mpi_rank(const bgrid_mpi_finder* finder, int* rank, int* size);

/**
 * Assigns space to ranks by recursive coordinate bisection, and keeps the plan that moves each
 * particle to its new rank (collective).
 *
 * The ranks are split in two halves (the lower half gets floor(P/2) ranks), the particles by
 * the axis of largest extent of their bounding box, in proportion to the ranks of each half,
 * and so on down to one rank each (each split rounds down, by less than one particle): every
 * rank gets N/P particles to within the number of levels, ceil(log2 P), so within 5 % whenever
 * N/P >= 20 ceil(log2 P). Ties along an axis are broken by global id, so that the
 * result depends only on the global set of (global id, coordinates), not on how it was spread
 * over the ranks before. After bgrid_mpi_migrate_*, a rank's particles are in increasing
 * global-id order.
 *
 * The bisection is computed on every rank from all N coordinates (gathered): this call needs
 * O(N * dim) memory on every rank.
 *
 * @param dim    1, 2 or 3, the same on every rank
 * @param n      this rank's particle count, >= 0
 * @param x      x(dim, n)
 * @param gid    n global ids; over all ranks each of 1..N exactly once
 * @param n_new  [out] this rank's particle count after migration
 * @return BGRID_OK; BGRID_ERROR_INVALID_ARGUMENT (dim differs between ranks or out of range,
 *         n < 0, a NULL pointer, a global id out of 1..N, repeated or missing);
 *         BGRID_ERROR_NONFINITE_COORDINATE; BGRID_ERROR_OUT_OF_MEMORY; BGRID_ERROR_MPI.
 *         On failure the previous plan is kept and *n_new is not written.
 */
int bgrid_mpi_partition(bgrid_mpi_finder* finder, int dim, int n, const double* x, const int* gid,
                        int* n_new);

/**
 * Moves a field along the plan of the last bgrid_mpi_partition (collective).
 * @param ncomp    values per particle, >= 1, the same on every rank
 * @param in       field(ncomp, n) in the particle order given to bgrid_mpi_partition
 * @param max_out  capacity of out in particles (>= n_new)
 * @param out      [out] field(ncomp, n_new) in the new order (increasing global id). out may be
 *                 in (in place) when its capacity holds both counts.
 * @return BGRID_OK; BGRID_ERROR_INVALID_ARGUMENT (no plan, ncomp differs or < 1, max_out < n_new,
 *         a NULL pointer); BGRID_ERROR_OUT_OF_MEMORY; BGRID_ERROR_MPI.
 */
int bgrid_mpi_migrate_double(bgrid_mpi_finder* finder, int ncomp, const double* in, int max_out,
                             double* out);
/** bgrid_mpi_migrate_double for an int field (types, flags, global ids). */
int bgrid_mpi_migrate_int(bgrid_mpi_finder* finder, int ncomp, const int* in, int max_out,
                          int* out);

/**
 * Copies to this rank the other ranks' particles within reach of its own, after its own
 * (collective).
 *
 * Particle j of rank s goes to rank r != s when its distance to the bounding box of r's
 * particles is below scale_k * (h_j + h_max) / 2 (h_max: the largest h of all ranks; scale_k:
 * 2 for skf = 1, 3 otherwise), which holds every j that can pair with a particle of r. The
 * ghosts are written to slots n+1..n+nghost of x, gid and (when nh == n) h, in increasing
 * global-id order, and the plan is kept for bgrid_mpi_update_ghosts_*.
 *
 * @param maxn    capacity of x, gid and (nh == n) h in particles
 * @param x       x(dim, maxn): the n local particles; the ghosts are appended
 * @param gid     gid(maxn): the local global ids; the ghosts' are appended
 * @param nh      1 (one h, the same on every rank) or n (one h per particle; nh == 1 or nh == n
 *                must be the same choice on every rank; a rank with n == 1 follows the
 *                others; when every rank has n == 1, equal h mean one h for all, so that the
 *                ghosts' h are not written and bgrid_mpi_find takes nh = 1, and unequal h one
 *                h per particle)
 * @param h       h(maxn) or h(1); the ghosts' h are appended when nh == n
 * @param nghost  [out] the number of ghosts (on BGRID_ERROR_CAPACITY_EXCEEDED: the required
 *                number; then nothing is written, on any rank)
 * @return BGRID_OK; BGRID_ERROR_INVALID_ARGUMENT (dim, skf or the h form differ between ranks
 *         or are out of range, a global id out of 1..N, a NULL pointer);
 *         BGRID_ERROR_NONFINITE_COORDINATE; BGRID_ERROR_INVALID_SMOOTHING_LENGTH (also when
 *         nh == 1 and h differs between ranks); BGRID_ERROR_CAPACITY_EXCEEDED (n + nghost >
 *         maxn on some rank); BGRID_ERROR_OUT_OF_MEMORY; BGRID_ERROR_MPI.
 */
int bgrid_mpi_halo(bgrid_mpi_finder* finder, int dim, int n, int maxn, double* x, int* gid, int nh,
                   double* h, int skf, int* nghost);

/**
 * The pair list of this rank's particles (collective only to agree on errors).
 *
 * Holds every pair of the one-process pair list that contains at least one local particle, in
 * canonical order of global ids (lower global id first, then the other), with the one-process
 * w and dwdx bit for bit (dx = x of the lower global id minus x of the other); pair indices are
 * local (1-based; ghosts are n+1..n+nghost). The ghosts must hold every particle within reach of
 * the locals (as after bgrid_mpi_halo).
 *
 * @param n, nghost   local and ghost counts
 * @param x, gid      x(dim, n+nghost), gid(n+nghost): locals, then ghosts
 * @param nh          1 (h(1) for all) or n + nghost (one h per particle)
 * @param countiac    [out] n + nghost ints: for a local particle, its count in the one-process
 *                    list; for a ghost, the number of its pairs in this list
 * other parameters, the status codes and the capacity protocol as bgrid_find: on
 * BGRID_ERROR_CAPACITY_EXCEEDED *niac is the required count on that rank, nothing is written
 * past max_interaction, and the other ranks get the same status (with their own counts).
 * A global id repeated among locals and ghosts is BGRID_ERROR_INVALID_ARGUMENT.
 */
int bgrid_mpi_find(bgrid_mpi_finder* finder, int dim, int n, int nghost, const double* x,
                   const int* gid, int nh, const double* h, int skf, int max_interaction, int* niac,
                   int* pair_i, int* pair_j, double* w, double* dwdx, int* countiac);

/**
 * Refreshes the ghost slots of a field from the owners' values, along the plan of the last
 * bgrid_mpi_halo (collective).
 * @param field  field(ncomp, n + nghost): the locals are read, the ghosts written
 * @return BGRID_OK; BGRID_ERROR_INVALID_ARGUMENT (no halo yet, ncomp differs or < 1, NULL);
 *         BGRID_ERROR_OUT_OF_MEMORY; BGRID_ERROR_MPI.
 */
int bgrid_mpi_update_ghosts_double(bgrid_mpi_finder* finder, int ncomp, double* field);
/** bgrid_mpi_update_ghosts_double for an int field. */
int bgrid_mpi_update_ghosts_int(bgrid_mpi_finder* finder, int ncomp, int* field);

/**
 * Collects a field on rank 0 in global-id order (collective).
 * @param n      this rank's particle count (locals only)
 * @param gid    n global ids (over all ranks each of 1..N once, N the sum of n)
 * @param field  field(ncomp, n)
 * @param out    [out] on rank 0: field(ncomp, N), out(:, g) the value of global id g; ignored
 *               (may be NULL) on the other ranks
 * @return BGRID_OK; BGRID_ERROR_INVALID_ARGUMENT (ncomp differs or < 1, a NULL pointer, a global
 *         id out of 1..N, repeated or missing); BGRID_ERROR_OUT_OF_MEMORY; BGRID_ERROR_MPI.
 */
int bgrid_mpi_gather_double(bgrid_mpi_finder* finder, int n, const int* gid, int ncomp,
                            const double* field, double* out);
/** bgrid_mpi_gather_double for an int field. */
int bgrid_mpi_gather_int(bgrid_mpi_finder* finder, int n, const int* gid, int ncomp,
                         const int* field, int* out);

#ifdef __cplusplus
}
#endif

#endif /* BGRID_MPI_H */
