// The search over the bounding grid's outer lists (pair_search.hpp), through the driver of
// search_driver.hpp.
#include "pipelined_search.hpp"

#include "search_driver.hpp"

namespace bgrid::detail {
namespace {

// Particle i's candidates: the particles after it in the outer list of its inner cell.
struct OuterListWalk {
  static constexpr bool kRuns = false;
  // The pipelined search's count keeps the partners, for the fill to replay.
  static constexpr bool kKeeps = true;
  template <int Dim>
  static std::int64_t weight(const SearchInput& in, std::int64_t i) {
    return in.end[in.inner[i]] - in.pos[i] - 1;
  }
  template <Isa I, int Dim, bool kUniform>
  static std::int64_t count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
    return detail::count_body<I, Dim, kUniform>(in, i0, i1);
  }
  template <int Dim, bool kUniform>
  static std::int64_t count_in_order(Isa isa, const SearchInput& in, std::int64_t i0,
                                     std::int64_t i1) {
    return driver::count_pairs<OuterListWalk, Dim, kUniform>(isa, in, i0, i1);
  }
  template <Isa I, int Dim, bool kUniform, class Sink>
  static void scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
    detail::scan_body<I, Dim, kUniform>(in, i0, i1, sink);
  }
};

}  // namespace

template <int Dim>
std::int64_t search_pairs(const SearchInput& in, std::int64_t n, const SearchOutput& out,
                          int* countiac, const SearchOptions& options, SearchScratch& scratch) {
  return driver::search_with_kernel<OuterListWalk, Dim>(in, n, out, countiac, options, scratch);
}

template std::int64_t search_pairs<1>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                      const SearchOptions&, SearchScratch&);
template std::int64_t search_pairs<2>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                      const SearchOptions&, SearchScratch&);
template std::int64_t search_pairs<3>(const SearchInput&, std::int64_t, const SearchOutput&, int*,
                                      const SearchOptions&, SearchScratch&);

}  // namespace bgrid::detail
