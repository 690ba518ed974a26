// The caller's particle data in a cell-ordered grid's numbering (GridStorage::perm), and the
// pair counts back in the caller's.
//
// A search in cell order reads the coordinates of a cell's candidates from copies laid out in
// that order, so that nearby particles are in nearby memory even when the caller's numbering has
// nothing to do with space. The copies are exact (the same doubles), so every value the search
// computes from them has the same bits as from the caller's arrays.
#ifndef BGRID_SRC_CELL_ORDER_HPP
#define BGRID_SRC_CELL_ORDER_HPP

#include <algorithm>
#include <cstdint>

#include "parallel.hpp"
#include "stream_store.hpp"

namespace bgrid::detail {

/// xs(:, a) = x(:, perm[a]) for the Dim coordinates, and hs[a] = h[perm[a]] when h is given.
template <int Dim>
void gather_cell_order(const double* x, const double* h, const std::int32_t* perm, std::int64_t n,
                       int parts, double* xs, double* hs) {
#pragma omp parallel for num_threads(parts) schedule(static)
  for (std::int64_t a = 0; a < n; ++a) {
    const std::int64_t j = perm[a];
    for (int d = 0; d < Dim; ++d) xs[a * Dim + d] = x[j * Dim + d];
    if (h != nullptr) hs[a] = h[j];
  }
}

/// countiac[perm[a]] = counts[a]: the pair counts of a cell-ordered search, by caller's index.
inline void scatter_counts(const int* counts, const std::int32_t* perm, std::int64_t n, int parts,
                           int* countiac) {
#pragma omp parallel for num_threads(parts) schedule(static)
  for (std::int64_t a = 0; a < n; ++a) countiac[perm[a]] = counts[a];
}

/// A pair list in cell order, as a search in cell order wrote it: particle a's pairs (with
/// larger caller's indices, sorted by them) are entries [row_begin[a], row_begin[a] + rows[a]).
/// pair_i is not stored (it is perm[a] + 1); w and dwdx are null in pairs-only mode.
struct CellOrderPairs {
  const std::int32_t* rows = nullptr;
  std::int64_t* row_begin = nullptr;  // n + 1 values, computed by gather_rows
  const int* pair_j = nullptr;
  const double* w = nullptr;
  const double* dwdx = nullptr;
};

/**
 * Writes the pairs of `cell` into the caller's arrays in canonical order: the rows of the
 * caller's particles 0, 1, ..., each copied from its place in the cell-ordered list (`rank`:
 * caller's index -> cell order). The rows are read at scattered places, but each is contiguous
 * and its place is known well ahead, so the reads are prefetched; the output is written in
 * order (with streaming stores when `stream`). `sums` has room for parts + 1 values. Returns the
 * pair count.
 */
template <int Dim>
std::int64_t gather_rows(const CellOrderPairs& cell, const std::int32_t* rank, std::int64_t n,
                         int parts, bool stream, std::int64_t* sums, int* pair_i, int* pair_j,
                         double* w, double* dwdx) {
  constexpr int kStage = 256;          // pairs staged per streaming copy
  constexpr std::int64_t kAhead = 16;  // rows prefetched ahead
  std::int64_t* begin = cell.row_begin;
#pragma omp parallel num_threads(parts)
  {
    const int t = thread_index(), team = team_size();
    std::int64_t c0, c1;
    // The row starts in cell order.
    split_range(n, team, t, c0, c1);
    std::int64_t sum = 0;
    for (std::int64_t a = c0; a < c1; ++a) sum += cell.rows[a];
    sums[t + 1] = sum;
#pragma omp barrier
#pragma omp single
    {
      sums[0] = 0;
      for (int u = 0; u < team; ++u) sums[u + 1] += sums[u];
    }
    std::int64_t at = sums[t];
    for (std::int64_t a = c0; a < c1; ++a) {
      begin[a] = at;
      at += cell.rows[a];
    }
    if (t == team - 1) begin[n] = at;
#pragma omp barrier
    // Where each part of the caller's order starts in the output.
    sum = 0;
    for (std::int64_t i = c0; i < c1; ++i) sum += cell.rows[rank[i]];
#pragma omp barrier
    sums[t + 1] = sum;
#pragma omp barrier
#pragma omp single
    {
      sums[0] = 0;
      for (int u = 0; u < team; ++u) sums[u + 1] += sums[u];
    }
    alignas(64) int si[kStage], sj[kStage];
    alignas(64) double sw[kStage], sg[Dim * kStage];
    std::int64_t k = sums[t];  // the output position of the staged pairs
    int m = 0;
    const auto copy = [stream](auto* dst, const auto* src, int count) {
      if (stream) {
        stream_copy(dst, src, count);
      } else if (count > 0) {
        std::copy(src, src + count, dst);
      }
    };
    const auto flush = [&]() {
      copy(pair_i + k, si, m);
      copy(pair_j + k, sj, m);
      if (w != nullptr) {
        copy(w + k, sw, m);
        copy(dwdx + k * Dim, sg, m * Dim);
      }
      k += m;
      m = 0;
    };
    for (std::int64_t i = c0; i < c1; ++i) {
      if (i + kAhead < c1) {
        const std::int64_t a = rank[i + kAhead];
        __builtin_prefetch(begin + a);
        __builtin_prefetch(cell.rows + a);
      }
      if (i + kAhead / 2 < c1) {
        const std::int64_t src = begin[rank[i + kAhead / 2]];
        __builtin_prefetch(cell.pair_j + src);
        if (w != nullptr) {
          __builtin_prefetch(cell.w + src);
          __builtin_prefetch(cell.dwdx + src * Dim);
          __builtin_prefetch(cell.dwdx + src * Dim + 8);
        }
      }
      const std::int64_t a = rank[i];
      const std::int64_t src = begin[a];
      const int len = cell.rows[a];
      for (int e = 0; e < len; ++e) {
        if (m == kStage) flush();
        si[m] = static_cast<int>(i + 1);
        sj[m] = cell.pair_j[src + e];
        if (w != nullptr) {
          sw[m] = cell.w[src + e];
          for (int d = 0; d < Dim; ++d) sg[m * Dim + d] = cell.dwdx[(src + e) * Dim + d];
        }
        ++m;
      }
    }
    flush();
    stream_fence();
  }
  return begin[n];
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_CELL_ORDER_HPP
