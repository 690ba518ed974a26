// The any-order search on a run grid (run_search.hpp), through the driver of search_driver.hpp.
#include "run_search.hpp"

#include "pipelined_search.hpp"
#include "search_driver.hpp"

namespace bgrid::detail {
namespace {

// Particle a's candidates: the runs of its half stencil. run_filter counts the partners, and the
// pairs come with either particle first in the caller's numbering: the sink of kRuns.
struct RunWalk {
  static constexpr bool kRuns = true;
  static constexpr bool kKeeps = false;
  template <int Dim>
  static std::int64_t weight(const SearchInput& in, std::int64_t a) {
    std::int64_t lo[5], hi[5];
    const int runs = half_stencil<Dim>(in, a, lo, hi);
    return run_candidates(lo, hi, runs);
  }
  template <Isa I, int Dim, bool kUniform>
  static std::int64_t count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
    return run_count_body<I, Dim, kUniform>(in, i0, i1);
  }
  // The count of the pipelined search, which runs on a run grid only in the caller's order:
  // in 1-D the particles lie in increasing x then, and one h is counted in one sweep.
  template <int Dim, bool kUniform>
  static std::int64_t count_in_order(Isa isa, const SearchInput& in, std::int64_t i0,
                                     std::int64_t i1) {
    if constexpr (Dim == 1 && kUniform) {
      (void)isa;
      return count_sorted_1d(in, i0, i1);
    } else {
      return driver::count_pairs<RunWalk, Dim, kUniform>(isa, in, i0, i1);
    }
  }
  template <Isa I, int Dim, bool kUniform, class Sink>
  static void scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
    run_scan_body<I, Dim, kUniform>(in, i0, i1, sink);
  }
};

}  // namespace

template <int Dim>
std::int64_t search_runs(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                         int* countiac, const SearchOptions& options, SearchScratch& scratch) {
  return driver::search_with_kernel<RunWalk, Dim>(in, n, out, countiac, options, scratch);
}

template <int Dim>
int search_runs_in_parts(const SearchInput& in, std::int64_t n, const SearchOutput* outs,
                         std::int64_t* totals, int* countiac, const SearchOptions& options,
                         SearchScratch& scratch) {
  // Pairs only: one instantiation serves every kernel.
  constexpr KernelType kAny = KernelType::kCubicSpline;
  const int threads = options.threads;
  return options.uniform ? driver::search_in_parts<RunWalk, Dim, kAny, true, false>(
                               in, n, outs, totals, countiac, threads, scratch)
                         : driver::search_in_parts<RunWalk, Dim, kAny, false, false>(
                               in, n, outs, totals, countiac, threads, scratch);
}

template int search_runs_in_parts<1>(const SearchInput&, std::int64_t, const SearchOutput*,
                                     std::int64_t*, int*, const SearchOptions&, SearchScratch&);
template int search_runs_in_parts<2>(const SearchInput&, std::int64_t, const SearchOutput*,
                                     std::int64_t*, int*, const SearchOptions&, SearchScratch&);
template int search_runs_in_parts<3>(const SearchInput&, std::int64_t, const SearchOutput*,
                                     std::int64_t*, int*, const SearchOptions&, SearchScratch&);
template std::int64_t search_runs<1>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                     const SearchOptions&, SearchScratch&);
template std::int64_t search_runs<2>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                     const SearchOptions&, SearchScratch&);
template std::int64_t search_runs<3>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                     const SearchOptions&, SearchScratch&);

}  // namespace bgrid::detail
