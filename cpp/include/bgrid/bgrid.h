/*
 * bgrid.h - the C API of bgrid, the bounding-grid pair finder for SPH.
 *
 * Every function is callable from C, C++ and Fortran (ISO_C_BINDING): only int, double and
 * pointers cross the boundary (Fortran: integer(c_int), real(c_double), type(c_ptr)). No function
 * throws, calls exit() or writes to a terminal: failures come back as a status code, with a
 * message from bgrid_last_error().
 */
#ifndef BGRID_H
#define BGRID_H

#include "bgrid/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @defgroup bgrid_c C API
 *
 * The pair finder returns the pair list of the Liu & Liu `direct_find` routine (or of
 * `link_list` with one h for all particles), bit for bit and in the same order.
 *
 * ### Radius semantics
 * A pair (i, j), i < j, is accepted when `sqrt(r2) < scale_k * hbar`, **strictly**, with
 * `r2 = ((0 + dx(1)**2) + dx(2)**2) + dx(3)**2` (the first dim terms, in this order),
 * `dx = x(:,i) - x(:,j)`, `scale_k` = 2 for skf = 1 and 3 for skf = 2, 3, and
 * `hbar = (h(i) + h(j)) / 2` when nh = n, or `hbar = h(1)` when nh = 1. Note: the radius is
 * scale_k * h, not h, and it is not squared.
 *
 * ### Index base and layouts (column-major, as Fortran passes them)
 * - `x`: dim * n doubles, `x[(i-1)*dim + (d-1)]` = x(d, i). Larger arrays (x(dim, maxn)) are fine.
 * - `h`: nh doubles, each finite and > 0.
 * - `pair_i`, `pair_j`: max_interaction ints; on return `pair_i[k-1] < pair_j[k-1]` are the
 *   **1-based** particle indices of pair k, for k = 1..niac, sorted by pair_i then pair_j.
 * - `w`: max_interaction doubles, `w[k-1]` = W(r, hbar) of pair k.
 * - `dwdx`: dim * max_interaction doubles, `dwdx[(k-1)*dim + (d-1)]` = dW/dx_i(d) of pair k, with
 *   x_ij = x_i - x_j (the gradient with respect to particle i).
 * - `countiac`: n ints, `countiac[i-1]` = number of pairs that contain particle i.
 *
 * ### Threads and determinism
 * The output is identical for every thread count and every division count.
 */

/** Status codes. Every function that can fail returns one of these; 0 is success. */
enum {
  BGRID_OK = 0,                             /**< success */
  BGRID_ERROR_INVALID_ARGUMENT = 1,         /**< null pointer, dim, n, nh, skf, capacity,
                                                 divisions or thread count out of range */
  BGRID_ERROR_NONFINITE_COORDINATE = 2,     /**< a coordinate is NaN or +-Inf */
  BGRID_ERROR_INVALID_SMOOTHING_LENGTH = 3, /**< an h is <= 0, NaN or +-Inf */
  BGRID_ERROR_CAPACITY_EXCEEDED = 4,        /**< more pairs than max_interaction */
  BGRID_ERROR_OUT_OF_MEMORY = 5,            /**< an internal buffer could not grow */
  BGRID_ERROR_INTERNAL = 6                  /**< an unexpected failure (a bug) */
};

/** Pair orders (bgrid_set_order). */
enum {
  BGRID_ORDER_CANONICAL = 0, /**< by pair_i, then pair_j: the legacy direct_find's order */
  BGRID_ORDER_ANY = 1        /**< the same pairs in an order of the finder's choosing */
};

/** The opaque pair finder. It owns work buffers that are reused from call to call. */
typedef struct bgrid_finder bgrid_finder;

/**
 * The version of the library that is linked, as 10000 * major + 100 * minor + patch.
 * Compare it with BGRID_VERSION_NUMBER to detect a header/library mismatch.
 */
int bgrid_version_number(void);

/** The version of the library that is linked, as "major.minor.patch". Never NULL. */
const char* bgrid_version_string(void);

/** A short name for a status code ("ok", "invalid argument", ...; "unknown status" for any
 *  other value). Never NULL; the string is static. */
const char* bgrid_status_name(int status);

/**
 * Creates a finder with automatic divisions, kernel values on, and the default thread count.
 * @param out  [out] the new finder; set to NULL on failure
 * @return BGRID_OK, BGRID_ERROR_INVALID_ARGUMENT (out is NULL) or BGRID_ERROR_OUT_OF_MEMORY.
 */
int bgrid_create(bgrid_finder** out);

/** Destroys a finder and frees its buffers. NULL is allowed and does nothing. */
void bgrid_destroy(bgrid_finder* finder);

/**
 * Sets the divisions per axis (the paper's parameter) for later finds with this dim.
 *
 * Each dim keeps its own setting (automatic until set). Any value >= 1 is legal and gives the
 * same pairs; the finder may use fewer divisions than asked to keep memory O(n) (see
 * bgrid_divisions_used()).
 *
 * @param dim        1, 2 or 3
 * @param divisions  dim ints: all 0 for the automatic choice, or all >= 1
 * @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (finder or divisions NULL, dim out of range,
 *         a negative value, or 0 mixed with positive values); the setting is then unchanged.
 */
int bgrid_set_divisions(bgrid_finder* finder, int dim, const int* divisions);

/**
 * Pairs-only mode. With on != 0, bgrid_find fills pair_i, pair_j and countiac only, and w and
 * dwdx may be NULL (they are never touched). With on == 0 (the default) w and dwdx are filled.
 * @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (finder NULL).
 */
int bgrid_set_pairs_only(bgrid_finder* finder, int on);

/**
 * The order of the pairs of later finds.
 *
 * BGRID_ORDER_CANONICAL (the default) sorts the pairs by pair_i, then pair_j, as the legacy
 * direct_find does. With BGRID_ORDER_ANY the finder writes them in the order it finds them
 * fastest: the pair set is the same (each pair once, pair_i < pair_j), each pair keeps the same
 * bits of w and dwdx, and countiac is the same, but the order may change with the thread count.
 * A caller's sums over the pairs then run in another order, so its results differ in the last
 * bits from a canonical run; they are no longer byte-identical to the legacy code's.
 *
 * With automatic divisions, BGRID_ORDER_ANY searches cells one support radius wide instead of
 * the bounding grid (bgrid_divisions_used reports them), and so does the canonical order where
 * the numbering does not follow space or, in 1-D, runs in increasing x; unless those cells
 * would outnumber 4n + 65536 (far outliers). Requested divisions keep the bounding grid in both
 * orders.
 *
 * @param order  BGRID_ORDER_CANONICAL (0) or BGRID_ORDER_ANY (1)
 * @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (finder NULL or another order; the setting
 *         is then unchanged).
 */
int bgrid_set_order(bgrid_finder* finder, int order);

/**
 * The number of OpenMP threads of bgrid_find: 0 (the default) for the OpenMP default, n >= 1
 * for n threads. Without OpenMP the finder always runs on one thread.
 * @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (finder NULL or threads < 0).
 */
int bgrid_set_threads(bgrid_finder* finder, int threads);

/**
 * Finds all interacting pairs and writes the legacy pair list into the caller's arrays.
 *
 * @param finder           the finder
 * @param dim              1, 2 or 3
 * @param n                number of particles, >= 0 (0 and 1 give no pairs)
 * @param x                x(dim, n); may be NULL when n == 0
 * @param nh               1: h[0] for all particles (link_list form, hbar = h[0]);
 *                         n: one h per particle (direct_find form, hbar = (h_i + h_j)/2)
 * @param h                nh smoothing lengths; may be NULL when n == 0
 * @param skf              kernel and radius: 1 cubic spline (2h), 2 Gaussian (3h),
 *                         3 quintic spline (3h)
 * @param max_interaction  capacity of pair_i, pair_j, w and of the second extent of dwdx, >= 0
 * @param niac             [out] number of pairs (on overflow: the required number)
 * @param pair_i, pair_j   [out] max_interaction ints each (may be NULL if max_interaction == 0)
 * @param w                [out] max_interaction doubles (NULL allowed in pairs-only mode)
 * @param dwdx             [out] dim * max_interaction doubles (NULL allowed in pairs-only mode)
 * @param countiac         [out] n ints (may be NULL if n == 0)
 * @return
 * - BGRID_OK: *niac pairs written in the order of bgrid_set_order (canonical by default).
 * - BGRID_ERROR_INVALID_ARGUMENT: bad dim, n, nh, skf or max_interaction, or a required NULL
 *   pointer; nothing is written.
 * - BGRID_ERROR_NONFINITE_COORDINATE: the message names the first bad particle (1-based) and
 *   coordinate, e.g. "particle 17: x(2) is NaN"; nothing is written.
 * - BGRID_ERROR_INVALID_SMOOTHING_LENGTH: an h <= 0, NaN or Inf; the message names the particle
 *   (e.g. "particle 5: h = -1 is not positive"); nothing is written.
 * - BGRID_ERROR_CAPACITY_EXCEEDED: *niac is set to the required count (INT_MAX if that does not
 *   fit an int; bgrid_required_pairs() has it exactly). Nothing is written past
 *   max_interaction entries; the contents of the output arrays are unspecified. The finder
 *   stays usable: call again with arrays of at least *niac entries.
 * - BGRID_ERROR_OUT_OF_MEMORY: an internal buffer could not grow; the output is unspecified
 *   and the finder stays usable.
 */
int bgrid_find(bgrid_finder* finder, int dim, int n, const double* x, int nh, const double* h,
               int skf, int max_interaction, int* niac, int* pair_i, int* pair_j, double* w,
               double* dwdx, int* countiac);

/**
 * The message of the finder's last failed call, or "" if the last call succeeded. Valid until
 * the next call on the same finder. For a NULL finder: a static message saying so. Never NULL.
 */
const char* bgrid_last_error(const bgrid_finder* finder);

/**
 * The divisions per axis that the last successful bgrid_find used (after the caps).
 * @param divisions  [out] 3 ints; axes beyond the dim of that call are 1; all 0 before any find
 * @return BGRID_OK or BGRID_ERROR_INVALID_ARGUMENT (a NULL pointer).
 */
int bgrid_divisions_used(const bgrid_finder* finder, int* divisions);

/** The bytes held by the finder's internal buffers (0 for NULL). */
double bgrid_memory_bytes(const bgrid_finder* finder);

/**
 * The number of pairs found by the last bgrid_find that got past its checks, also when it
 * exceeded max_interaction (as a double: exact up to 2^53). 0 for NULL.
 */
double bgrid_required_pairs(const bgrid_finder* finder);

#ifdef __cplusplus
}
#endif

#endif /* BGRID_H */
