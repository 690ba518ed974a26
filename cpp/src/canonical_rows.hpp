// The canonical order from a pair set found in any order: each pair moved into the row of its
// first particle, each row sorted, and the record written row by row in the caller's order.
//
// When the caller's numbering has nothing to do with space, a search in the caller's order
// misses the cache at every candidate, and a search in cell order finds each particle's pairs
// at a scattered place in time. The any-order search on the run grid (run_search.hpp) is then
// the fastest way to the pair set, and the canonical order is a permutation of it that is known
// from the counts alone: row i of the canonical list holds the partners j > i of particle i,
// ascending, and starts after the rows of particles 0 .. i-1. So the pairs (i, j) are counted
// per row, the row starts come from a prefix sum, each j is written into its row (pair_j only:
// 4 bytes a pair at a scattered place), and each row is then sorted where it lies. The kernel
// values are computed last, in canonical order from the caller's coordinates, so that w and
// dwdx are written once and in order; the coordinates of the partners are the only scattered
// reads, Dim doubles a pair from an array of n particles.
//
// Every value is computed as the search computes it: dx = x_i - x_j, r2 summed in the legacy
// order, hbar = (h_i + h_j) * 0.5, and the kernel of the same batches (pair_search.hpp).
#ifndef BGRID_SRC_CANONICAL_ROWS_HPP
#define BGRID_SRC_CANONICAL_ROWS_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bgrid/kernel.hpp"
#include "buffer.hpp"
#include "pair_search.hpp"

namespace bgrid::detail {

/// The scratch space of the canonical rows; it persists in the finder so that calls reuse it.
struct RowScratch {
  /// The pairs of one part of the any-order search (one thread's range), 1-based, i < j.
  struct Part {
    Buffer<int> pair_i, pair_j;
    std::int64_t capacity = 0;  // pairs pair_i and pair_j have room for
    std::int64_t pairs = 0;     // pairs found (held when at most capacity)
  };
  std::vector<Part> parts;
  std::vector<SearchOutput> outputs;  // per part: where the search writes it
  Buffer<std::int64_t> totals;        // per part: the pairs the search found
  Buffer<std::int32_t> cursors;       // per part and particle: row counts, then write positions
  Buffer<std::int32_t> row_start;     // n + 1: where each particle's row starts
  Buffer<std::int64_t> sums;          // per thread

  /// Room for `count` parts (allocates only when the count grows).
  void ensure_parts(int count) {
    if (static_cast<int>(parts.size()) < count) {
      parts.resize(count);
      outputs.resize(count);
    }
    totals.ensure(count);
  }

  std::size_t bytes() const {
    std::size_t b = totals.bytes() + cursors.bytes() + row_start.bytes() + sums.bytes();
    for (const Part& p : parts) b += p.pair_i.bytes() + p.pair_j.bytes();
    return b;
  }
};

/**
 * Moves the pairs of parts 0 .. nparts-1 of `s` (each Part's first `pairs` pairs) of n
 * particles into rows: s.row_start[i] is where the row of particle i (0-based) starts,
 * s.row_start[n] = the pair count, and pair_j[row_start[i] ..) receives the partners of particle
 * i, in no particular order. The pair count must fit an int (it fits the caller's arrays). Runs
 * on up to `threads` threads; the rows hold the same partners for any number.
 *
 * May throw std::bad_alloc (the scratch space grows).
 */
void place_rows(int nparts, std::int64_t n, int threads, RowScratch& s, int* pair_j);

/**
 * Sorts each row of pair_j (as place_rows left it) and writes the rest of the record in that
 * order: pair_i, and with `kernel` also w and dwdx of kernel `kind` for the particles x(Dim, n)
 * with smoothing lengths h (per particle; null for the one h0). `stream`: with streaming
 * stores. Runs on up to `parts` threads, each on a contiguous range of rows; every value is the
 * same for any number.
 */
template <int Dim>
void fill_rows(const double* x, const double* h, double h0, KernelType kind, bool kernel,
               std::int64_t n, const std::int32_t* row_start, int parts, bool stream,
               const SearchOutput& out);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_CANONICAL_ROWS_HPP
