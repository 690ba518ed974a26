/**
 * @file pair_finder.hpp
 * @brief bgrid::PairFinder, the bounding-grid pair finder (C++ API).
 *
 * The finder returns the pair list of the Liu & Liu `direct_find` routine, bit for bit and in the
 * same order, in O(N) time, using the bounding-grid algorithm of Kawada, Gan, Imran and
 * Ninomiya: the particles' bounding box is divided into inner cells; the outer cell of an inner
 * cell is the inner cell widened by the support radius on every side; every particle is
 * registered, in particle order, in every outer cell that contains it; and the candidates of
 * particle i are the particles after i in the outer list of i's inner cell.
 *
 * ## The pair contract (that of the legacy direct_find and link_list)
 *
 * - A pair (i, j) with i < j is accepted when
 *     `sqrt(r2) < scale_k * hbar`   (strict),
 *   where `r2 = ((0 + dx(1)*dx(1)) + dx(2)*dx(2)) + dx(3)*dx(3)` (for the first dim terms, in
 *   this order), `dx(d) = x(d,i) - x(d,j)`, `hbar = (h(i) + h(j)) / 2` for per-particle h (the
 *   direct_find form) or the one scalar h for everybody (the link_list form), and
 *   `scale_k = 2` for skf = 1 and 3 for skf = 2 and 3. Every operation is rounded as the Fortran
 *   compiled with `-ffp-contract=off` rounds it, so pairs that sit exactly at the cutoff (common
 *   on lattices) are accepted or rejected exactly as the legacy code does.
 * - Pairs come in canonical order: sorted by i, then by j, for every division count and every
 *   thread count. The pair set does not depend on the divisions.
 * - Indices are 1-based (as the Fortran caller counts): `pair_i[k] < pair_j[k]` are in 1..n.
 * - `w[k] = W(r, hbar)` and `dwdx(:,k)` = dW/dx_i with x_ij = x_i - x_j, from the legacy kernel
 *   (see kernel.hpp), evaluated at `r = sqrt(r2)`; bit-identical to the Fortran routine.
 * - `countiac[i-1]` = the number of pairs that contain particle i; the counts sum to 2*niac.
 *
 * ## Array layouts (all caller-owned; column-major as in Fortran)
 *
 * | array    | C extent           | Fortran             | element                         |
 * |----------|--------------------|---------------------|---------------------------------|
 * | x        | dim * n            | x(dim, n)           | x[(i-1)*dim + (d-1)] = x(d, i)   |
 * | h        | 1 or n             | hsml or hsml(n)     | h[i-1] = hsml(i)                |
 * | pair_i/j | capacity           | pair_i(max_inter.)  | pair_i[k-1] = pair_i(k)         |
 * | w        | capacity           | w(max_interaction)  |                                 |
 * | dwdx     | dim * capacity     | dwdx(dim, max_int.) | dwdx[(k-1)*dim + (d-1)]         |
 * | countiac | n                  | countiac(n)         |                                 |
 *
 * Arrays may be larger than needed (a Fortran `x(dim, maxn)` with n < maxn is fine).
 *
 * ## Divisions
 *
 * The number of inner cells per axis is the paper's parameter. By default it is chosen
 * automatically: cells about one support radius wide (R = scale_k * the largest h), which in
 * the paper's shock-tube and cavity cases lands within a few per cent of the best value of a
 * full division sweep. A caller may set it per axis; any value from 1 upwards is legal and gives
 * the same pairs. To keep memory O(n), the divisions actually used are capped: an inner cell is
 * never narrower than R/16 (1-D), R/4 (2-D) or R/2 (3-D), so that a particle is registered in at
 * most 33, 81 or 125 outer cells; an axis never has more than 8n + 4096 cells; rows of cells
 * that no particle reaches (for example between a cluster and far outliers) are not stored; and
 * if the cells still outnumber 4n + 65536, all axes are coarsened together. divisions_used()
 * reports what the last call used.
 *
 * ## Threads and instruction sets
 *
 * The finder runs with OpenMP when the library was built with it: the bounding box, the grid
 * and the search are parallel, and the output is identical for every thread count. The hot loop
 * is compiled for the baseline instruction set and, on x86-64, also for AVX2 and AVX-512; the
 * best one the CPU supports is chosen at run time. All of them perform the same IEEE operations
 * in the same order (no FMA), so the output does not depend on the CPU either.
 *
 * ## Memory
 *
 * The finder owns its work buffers and keeps them between calls: once they have grown for an
 * input, later calls on inputs of the same size allocate nothing (buffers grow with 25 %
 * headroom). Per particle they hold 12 + 2 * dim bytes plus 4 bytes per registration (about 3,
 * 9 and 27 registrations per particle in 1-, 2- and 3-D with the automatic divisions): about 40,
 * 70 and 150 bytes per particle, plus 4 bytes per particle and extra thread. memory_bytes()
 * reports them. Large pair lists (from 2^17 particles on) are written with streaming stores, which
 * bypass the cache.
 */
#ifndef BGRID_PAIR_FINDER_HPP
#define BGRID_PAIR_FINDER_HPP

#include <array>
#include <cstdint>
#include <memory>

#include "bgrid/status.hpp"

namespace bgrid {

/// Read-only view of the caller's particles.
struct Particles {
  int dim = 0;                ///< space dimension, 1..3
  int n = 0;                  ///< number of particles, >= 0
  const double* x = nullptr;  ///< coordinates x(dim, n), column-major (may be null if n == 0)
  /// The number of smoothing lengths: 1 (one h for all, the link_list form) or n (one per
  /// particle, the direct_find form; a pair uses hbar = (h_i + h_j)/2).
  int nh = 1;
  const double* h = nullptr;  ///< nh smoothing lengths, each finite and > 0
};

/// The caller's output arrays: the legacy pair list.
struct PairList {
  int capacity = 0;         ///< max_interaction: room for this many pairs, >= 0
  int* pair_i = nullptr;    ///< [out] capacity entries, 1-based first index of each pair
  int* pair_j = nullptr;    ///< [out] capacity entries, 1-based second index (> pair_i)
  double* w = nullptr;      ///< [out] capacity entries; may be null in pairs-only mode
  double* dwdx = nullptr;   ///< [out] dim*capacity entries; may be null in pairs-only mode
  int* countiac = nullptr;  ///< [out] n entries (may be null if n == 0)
  int niac = 0;             ///< [out] the number of pairs (the required number on overflow)
};

/**
 * @brief The bounding-grid pair finder. Owns reusable buffers and options; not thread-safe
 *        (use one finder per calling thread), but a finder may be used from any thread.
 *
 * No member throws except the constructor (std::bad_alloc): failures are returned as a Status
 * with a message (last_error()). A moved-from finder may only be destroyed or assigned to.
 */
class PairFinder {
 public:
  PairFinder();
  ~PairFinder();
  PairFinder(PairFinder&&) noexcept;
  PairFinder& operator=(PairFinder&&) noexcept;
  PairFinder(const PairFinder&) = delete;
  PairFinder& operator=(const PairFinder&) = delete;

  /**
   * @brief Sets the divisions per axis for calls with this dim.
   *
   * @param dim        1..3; the setting applies to later calls with the same dim (each dim keeps
   *                   its own setting, automatic until set).
   * @param divisions  dim values: all 0 for the automatic choice, or all >= 1. Mixing 0 and
   *                   positive values, negative values or a null pointer is invalid.
   * @return kOk, or kInvalidArgument (the setting is then unchanged).
   */
  Status set_divisions(int dim, const int* divisions) noexcept;

  /// Pairs-only mode: when on, find() fills pair_i, pair_j and countiac but leaves w and dwdx
  /// untouched (they may be null). Off by default.
  void set_pairs_only(bool on) noexcept;

  /**
   * @brief The order of the pairs that find() writes.
   *
   * kCanonical (the default) is the order of the legacy direct_find: by pair_i, then pair_j.
   * kAny writes the same pairs (each once, pair_i < pair_j), with the same bits of w and dwdx
   * and the same countiac, in an order of the finder's choosing that may change with the thread
   * count: a user's sums over pairs then run in another order and differ in the last bits.
   * With automatic divisions, kAny searches cells one support radius wide instead of the
   * bounding grid (divisions_used() reports them), and so does kCanonical where the numbering
   * does not follow space or, in 1-D, runs in increasing x; unless those cells would outnumber
   * 4n + 65536 (far outliers). Requested divisions keep the bounding grid in both orders.
   */
  enum class Order { kCanonical = 0, kAny = 1 };

  /// Sets the order of later finds (see Order). Canonical by default.
  void set_order(Order order) noexcept;

  /// The number of OpenMP threads for find(): 0 (the default) uses the OpenMP default
  /// (omp_get_max_threads()), n >= 1 uses n. Returns kInvalidArgument for n < 0.
  Status set_threads(int threads) noexcept;

  /**
   * @brief Finds every pair and fills the caller's arrays.
   *
   * @param particles  coordinates and smoothing lengths (see Particles)
   * @param skf        kernel: 1 cubic spline, 2 Gaussian, 3 quintic spline
   * @param out        output arrays and capacity; out.niac is set on success and on
   *                   kCapacityExceeded
   * @return
   * - kOk: out.niac pairs written in canonical order, with w, dwdx (unless pairs-only) and
   *   countiac.
   * - kInvalidArgument: dim not 1..3, n < 0, nh not 1 or n, skf not 1..3, capacity < 0, or a
   *   required pointer is null. Nothing is written.
   * - kNonFiniteCoordinate: a coordinate is NaN or infinite; the message names the first such
   *   particle (1-based) and coordinate, e.g. "particle 17: x(2) is NaN". Nothing is written.
   * - kInvalidSmoothingLength: an h is <= 0, NaN or infinite; the message names the particle.
   *   Nothing is written.
   * - kCapacityExceeded: more than capacity pairs. out.niac is the required count (clamped to
   *   INT_MAX; required_pairs() has it exactly). Nothing is written beyond capacity entries; the
   *   contents of the output arrays are unspecified. The finder stays usable: retry with
   *   larger arrays.
   * - kOutOfMemory: an internal buffer could not grow. The output is unspecified; the finder
   *   stays usable.
   */
  Status find(const Particles& particles, int skf, PairList& out) noexcept;

  /// The message of the last failed call ("" after a successful one). Valid until the next
  /// call on this finder. Never null.
  const char* last_error() const noexcept;

  /// The divisions per axis used by the last successful find (axes beyond its dim are 1;
  /// all 0 before the first find).
  std::array<int, 3> divisions_used() const noexcept;

  /// The bytes held by the finder's internal buffers.
  double memory_bytes() const noexcept;

  /// The number of pairs of the last find that got past argument checking, even when it
  /// exceeded the capacity.
  std::int64_t required_pairs() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bgrid

#endif  // BGRID_PAIR_FINDER_HPP
