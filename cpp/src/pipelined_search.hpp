// The search over all particles: on one thread for small inputs, otherwise pipelined over
// contiguous ranges of particles, one per thread (the split is in work_split.hpp).
#ifndef BGRID_SRC_PIPELINED_SEARCH_HPP
#define BGRID_SRC_PIPELINED_SEARCH_HPP

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "bgrid/kernel.hpp"
#include "buffer.hpp"
#include "output_slots.hpp"
#include "pair_search.hpp"

namespace bgrid::detail {

/// What the pipelined search learns of the machine from its calls, for the split of the next
/// one (work_split.hpp): how fast each thread of the team was, and what counting cost against
/// filling. The split decides only which thread finds which pairs, never the output.
struct SearchPace {
  int team = 0;              // the team the paces were measured with (0: none yet)
  std::vector<double> pace;  // per thread: its time per unit of work, relative to the team's
  // per walk (the outer lists, the run grid) and dimension: counting's time relative to filling
  // (0: none yet)
  double count_cost[2][3] = {};
  // per dimension: the time of filling a tail from the bits kept for it, per unit of work,
  // relative to filling the range before it (0: none yet; only the outer lists keep them)
  double replay_cost[3] = {};
  // The last call's measurements, per thread: the time it took to count the tail it counted,
  // to fill its own range, and to fill it up to its mid.
  std::vector<double> count_time, fill_time, head_time;
};

/// The scratch space of the parallel search; it persists in the finder so that calls reuse it.
struct SearchScratch {
  SearchPace pace;
  Buffer<int> private_counts;         // per thread after the first: its countiac contributions
  Buffer<std::int64_t> block_pairs;   // block weights, then the ranges of the threads
  Buffer<double> block_estimates;     // per block: its expected pairs (the any-order slots)
  Buffer<OutputSlot> slots;           // per chunk: its slot of the output (any order)
  Buffer<std::int64_t> chunk_bounds;  // the chunks' first blocks (any order)
  // Per thread after the first: the outcomes of the candidates it tested while counting the
  // tail of the range before its own, one bit each, for the thread of that range to replay
  // (search_driver.hpp: plan_kept), in equal segments.
  Buffer<std::uint64_t> kept;
  // Per thread: an output position, -1 until known; then per thread: how far its kept bits
  // reach.
  std::unique_ptr<std::atomic<std::int64_t>[]> published;
  int published_size = 0;

  std::size_t bytes() const {
    return private_counts.bytes() + block_pairs.bytes() + block_estimates.bytes() + slots.bytes() +
           chunk_bounds.bytes() + kept.bytes() +
           (pace.pace.capacity() + pace.count_time.capacity() + pace.fill_time.capacity() +
            pace.head_time.capacity()) *
               sizeof(double);
  }
};

/// What a search computes, besides the pair set: the kernel, the h form and the outputs.
struct SearchOptions {
  KernelType kind = KernelType::kCubicSpline;
  bool uniform = false;     // one h for all pairs (the threshold of in.filter applies)
  bool pairs_only = false;  // no w and dwdx
  int threads = 1;          // the most threads to use
  // A cell-ordered grid (GridStorage::perm): perm maps the grid's numbers to the caller's
  // indices, and countiac is counted by the grid's numbers. The particles are searched in cell
  // order (any order), or in the caller's order through in.rank (canonical order).
  const std::int32_t* perm = nullptr;
  std::int32_t* rows = nullptr;  // when set: rows[i] = the number of pairs of particle i
  // A run grid whose numbering is the caller's (its perm is the identity): every particle's
  // partners come after it and in increasing index, so the run search in cell order gives the
  // canonical order, and it runs as the search in the caller's order does (pipelined).
  bool caller_order = false;
  // countiac need not be zero on entry: the search zeroes it first (the pipelined search in
  // parallel, so that no thread waits while one clears an array of n counts).
  bool zero_counts = false;
};

/**
 * Finds the pairs of particles [0, n) on the grid of `in`, in canonical order, and writes them
 * from the start of `out`, never past its capacity; adds each particle's pairs to countiac (n
 * entries, zero on entry unless options.zero_counts). The pairs, their order and every written
 * value are the same for every thread count. Returns the number of pairs, also when it exceeds the
 * capacity.
 *
 * With options.perm (a cell-ordered grid) countiac is counted by the grid's numbers; the pairs
 * are in canonical order with in.rank, otherwise in cell order (then the order depends on the
 * thread count).
 *
 * May throw std::bad_alloc (the scratch space grows).
 */
template <int Dim>
std::int64_t search_pairs(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                          int* countiac, const SearchOptions& options, SearchScratch& scratch);

/**
 * The same on a run grid (run_grid.hpp; the run fields of `in`), in any order: each pair once,
 * pair_i < pair_j, every value as search_pairs computes it; the order of the pairs depends on the
 * thread count. options.perm must be null: countiac is counted by the grid's numbers
 * (in.run_perm gives the caller's). With options.caller_order (in.run_perm is the identity) the
 * pairs are in canonical order, the same for every thread count.
 *
 * May throw std::bad_alloc (the scratch space grows).
 */
template <int Dim>
std::int64_t search_runs(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                         int* countiac, const SearchOptions& options, SearchScratch& scratch);

/**
 * The pairs of search_runs without kernel values (options.pairs_only is implied), each thread's
 * range of particles into its own output: part t of the pairs goes to outs[t] (outs holds
 * options.threads outputs), from its start, never past its capacity, and totals[t] receives its
 * count. Returns the number of parts (at most options.threads); together they hold each pair
 * once, and the parts depend only on the thread count. countiac as in search_runs.
 *
 * May throw std::bad_alloc (the scratch space grows).
 */
template <int Dim>
int search_runs_in_parts(const SearchInput& in, std::int64_t n, const SearchOutput* outs,
                         std::int64_t* totals, int* countiac, const SearchOptions& options,
                         SearchScratch& scratch);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_PIPELINED_SEARCH_HPP
