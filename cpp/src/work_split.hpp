// How the parallel search splits the particles among threads.
#ifndef BGRID_SRC_WORK_SPLIT_HPP
#define BGRID_SRC_WORK_SPLIT_HPP

#include <cstdint>

namespace bgrid::detail {

/**
 * Splits blocks of particles into `threads` contiguous ranges for a pipelined search: thread 0
 * fills range 0 from the start of the output, and thread t >= 1 first counts the pairs of range
 * t-1 (so that the offset of range t is known once the counts of ranges 0..t-1 are in), then
 * fills range t. With a counting cost of `count_cost` per unit of work (filling costs 1), the
 * ranges are chosen so that all threads finish together:
 *   work(0) = W(0),   work(t) = count_cost * W(t-1) + W(t).
 *
 * @param prefix   prefix sums of the block weights, blocks + 1 values, prefix[0] = 0
 * @param bounds   [out] threads + 1 block indices, bounds[0] = 0, bounds[threads] = blocks
 */
void split_pipelined(const std::int64_t* prefix, std::int64_t blocks, int threads,
                     double count_cost, std::int64_t* bounds);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_WORK_SPLIT_HPP
