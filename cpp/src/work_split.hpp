// How the parallel search splits the particles among threads.
#ifndef BGRID_SRC_WORK_SPLIT_HPP
#define BGRID_SRC_WORK_SPLIT_HPP

#include <cstdint>

namespace bgrid::detail {

/**
 * Splits blocks of particles into `threads` contiguous ranges for a pipelined search. Thread 0
 * fills range 0 from the start of the output. Thread t >= 1 must know where its pairs start: it
 * counts the pairs of the tail of range t-1, from block mids[t-1] on, while thread t-1 fills that
 * range; thread t-1 publishes its output position when it reaches mids[t-1], and that position
 * plus the tail's count is thread t's offset. Thread t then fills range t (and publishes at
 * mids[t] in turn). With a counting cost of `count_cost` per unit of work (filling costs 1), and
 * Q(t) the time at which thread t can start filling (Q(0) = 0),
 *   Q(t) = max(Q(t-1) + W(range t-1 up to mids[t-1]), count_cost * W(tail of range t-1)),
 * the mids are chosen so that both terms meet, and the ranges so that all threads finish
 * together: Q(t) + W(range t) equal for every t. Counting only a tail costs count_cost/(1 +
 * count_cost) of thread t-1's range instead of count_cost of it.
 *
 * With `pace`, thread t takes pace[t] per unit of work (to count as to fill) instead of 1, and
 * every time above is scaled so: a thread on a slower core gets less. With `replay_cost` < 1,
 * thread t + 1 keeps the partners it counts, and thread t fills the tail of its range from them
 * at replay_cost per unit (search_driver.hpp): every range but the last then ends later. The
 * ranges never change the pairs found or their order, only which thread finds them.
 *
 * @param prefix   prefix sums of the block weights, blocks + 1 values, prefix[0] = 0
 * @param pace     null (all threads equally fast) or `threads` positive values
 * @param bounds   [out] threads + 1 block indices, bounds[0] = 0, bounds[threads] = blocks
 * @param mids     [out] threads block indices, bounds[t] <= mids[t] <= bounds[t + 1]
 *                 (mids[threads - 1] = blocks: nobody waits for the last thread)
 * @param replay_cost  the cost of filling a kept tail, per unit of work (1: nothing is kept)
 */
void split_pipelined(const std::int64_t* prefix, std::int64_t blocks, int threads,
                     double count_cost, const double* pace, std::int64_t* bounds,
                     std::int64_t* mids, double replay_cost = 1.0);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_WORK_SPLIT_HPP
