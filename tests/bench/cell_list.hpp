// The expert baseline of the pair-search benchmark: the cell-linked list that every SPH code
// carries, written as well as we can, so that bgrid is measured against the best a careful SPH
// programmer would write by hand and not only against the legacy link_list and a k-d tree.
//
// What it does, for one h shared by all particles and the cubic spline (support R = 2h):
//
// - Cells of edge R (a hair more, see cell_list.cpp) over the bounding box, with one empty ghost
//   layer on every side, so that no stencil needs a bounds check. The particles are counting-
//   sorted by cell, and their coordinates copied into cell order as one contiguous array per
//   axis: the cells of one row of the stencil are then one contiguous run of memory, which the
//   inner loop streams instead of gathering through an index.
// - The distance test takes 4 candidates at a time (AVX2, chosen at run time; a scalar loop
//   elsewhere) and left-packs the accepted lanes (dx, r^2 and the partner's index) through a
//   16-entry table of lane permutations into a batch.
// - The batch goes through a 4-lane cubic spline that performs the operations of
//   bgrid::LiuKernel::evaluate in the same order (no FMA: -ffp-contract=off), so w and dwdx have
//   the bits of bgrid and of the legacy kernel; the records are written with streaming stores.
// - Any order: a half stencil (the own cell after the particle, then 1 of the 2 neighbours in
//   1-D, 4 of the 8 in 2-D and 13 of the 26 in 3-D), every pair found once, in cell order.
//   Canonical order (that of direct_find and bgrid): the particles in their own order, a full
//   stencil with j > i, the few partners of each particle sorted by j.
// - Threads (OpenMP) take contiguous shares of the work; the first writes straight into the
//   caller's arrays, the others into their own stashes, which are joined by a prefix sum.
//
// The accept test is the contract of bgrid and direct_find: sqrt(r2) < scale_k * h with
// r2 = ((0 + dx1^2) + dx2^2) + dx3^2 and dx = x_i - x_j, decided without a square root per
// candidate by comparing r2 with the smallest double whose square root reaches R.
#ifndef BGRID_BENCH_CELL_LIST_HPP
#define BGRID_BENCH_CELL_LIST_HPP

#include <cstdint>
#include <memory>
#include <string>

namespace bgrid_bench {

/// The order of the pair list a cell list writes.
enum class CellOrder {
  kCanonical,  ///< sorted by pair_i, then pair_j: direct_find's and bgrid's order
  kAny         ///< every pair once, pair_i < pair_j, in the order the cells are visited
};

/// The outcome of CellList::find.
enum class CellStatus {
  kOk = 0,            ///< niac pairs written
  kInvalidArgument,   ///< n < 0, a null array, threads < 1
  kNonFinite,         ///< a coordinate is NaN or +-Inf
  kInvalidH,          ///< h <= 0, NaN or +-Inf
  kCapacityExceeded,  ///< more pairs than the capacity: required() says how many; the arrays
                      ///< hold no usable list, nothing was written past the capacity
  kTooManyCells       ///< the bounding box needs more cells of edge R than the limit (4n +
                      ///< 65536): the set is too spread out for a dense grid
};

const char* cell_status_name(CellStatus s);

/// The cell-linked-list pair finder for dimension Dim (1, 2 or 3). It keeps its work arrays
/// from call to call, as an SPH code keeps its grid between steps.
template <int Dim>
class CellList {
 public:
  /// threads >= 1: the OpenMP threads of find() (1 without OpenMP).
  explicit CellList(int threads);
  ~CellList();
  CellList(const CellList&) = delete;
  CellList& operator=(const CellList&) = delete;

  /**
   * @brief The Liu pair list of n particles with one smoothing length, cubic spline (skf = 1).
   *
   * @param n        particles
   * @param x        x(Dim, n), column-major as Fortran passes it
   * @param h        the smoothing length of every particle; pairs with sqrt(r2) < 2h
   * @param order    canonical (sorted by i, then j) or any order
   * @param capacity room in pair_i, pair_j, w (capacity), dwdx (Dim * capacity)
   * @param niac     [out] the number of pairs
   * @param pair_i, pair_j [out] 1-based indices, pair_i < pair_j
   * @param w, dwdx  [out] W(r, h) and dW/dx_i, with dx = x_i - x_j
   * @param countiac [out] n counts: the pairs that contain each particle
   * @return kOk, or why nothing usable was written.
   */
  CellStatus find(int n, const double* x, double h, CellOrder order, std::int64_t capacity,
                  int* niac, int* pair_i, int* pair_j, double* w, double* dwdx, int* countiac);

  /// The pairs the last find needed (also after kCapacityExceeded).
  std::int64_t required() const;
  /// The candidate pairs the last find tested (each counted once per test).
  double candidates() const;
  /// The bytes of the work arrays (grid, sorted copies, stashes, batches).
  double memory_bytes() const;
  /// The cells of the last find per axis, without the ghost layer, e.g. "500x500".
  std::string grid() const;
  /// Whether the AVX2 loops are used (the CPU has AVX2 and they are not switched off); else the
  /// scalar ones.
  static bool uses_avx2();
  /// Switches the AVX2 loops off (true) or back to the CPU's choice (false), for every list:
  /// the scalar loops can then be checked on a machine with AVX2.
  static void force_scalar(bool on);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

extern template class CellList<1>;
extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace bgrid_bench

#endif  // BGRID_BENCH_CELL_LIST_HPP
