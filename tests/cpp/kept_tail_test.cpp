// The kept tail of the pipelined canonical search (pair_search.hpp: keep_body, replay_body;
// search_driver.hpp): the thread that counts a tail keeps one bit per candidate, and the thread
// that fills the tail replays the accepted ones instead of testing again. The replay must hand
// the sink exactly what the search hands it (every pair, in order, with the same dx, r2 and
// hbar bits, and the same row counts), for every instruction set, when all of a range was kept,
// when the room ran out part of the way, when nothing was, and when the replay resumes where
// an earlier one stopped.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bounding_grid.hpp"
#include "exact_radius.hpp"
#include "grid_layout.hpp"
#include "search_driver.hpp"
#include "support/pair_list.hpp"
#include "support/part_bounds.hpp"

namespace {

using bgrid::detail::Batch;
using bgrid::detail::Isa;
using bgrid::detail::SearchInput;
using bgrid_test::PointSet;

// The walk of the outer lists, as the pipelined search's (pipelined_search.cpp).
struct OuterLists {
  static constexpr bool kRuns = false;
  template <Isa I, int Dim, bool kUniform>
  static std::int64_t count_body(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
    return bgrid::detail::count_body<I, Dim, kUniform>(in, i0, i1);
  }
  template <Isa I, int Dim, bool kUniform, class Sink>
  static void scan_body(const SearchInput& in, std::int64_t i0, std::int64_t i1, Sink& sink) {
    bgrid::detail::scan_body<I, Dim, kUniform>(in, i0, i1, sink);
  }
};

// What a sink receives: per pair i, j and the bits of dx, r2 and (variable h) hbar; per
// particle its pair count.
template <int Dim, bool kUniform>
struct Recorder {
  static constexpr bool kValues = true;
  std::vector<std::int64_t> pairs, rows;
  template <Isa I>
  void flush(Batch<Dim>& b) {
    for (int e = 0; e < b.m; ++e) {
      pairs.push_back(b.i[e]);
      pairs.push_back(b.j[e]);
      const auto bits = [this](double v) {
        std::int64_t u;
        std::memcpy(&u, &v, sizeof u);
        pairs.push_back(u);
      };
      for (int d = 0; d < Dim; ++d) bits(b.dx[d][e]);
      bits(b.r2[e]);
      if (!kUniform) bits(b.hbar[e]);
    }
  }
  void row(std::int64_t i, std::int64_t n) {
    rows.push_back(i);
    rows.push_back(n);
  }
};

// The bounding grid of s in index order on one part, and the search's input for it.
struct Grid {
  bgrid::detail::GridStorage storage;
  SearchInput in;
};

void build(const PointSet& s, double scale, Grid& g) {
  const int dim = s.dim;
  const bgrid::detail::Bounds b = bgrid_test::bounds_of(s);
  const double hmax = *std::max_element(s.h.begin(), s.h.end());
  const double radius = bgrid::detail::support_radius(scale, hmax);
  bgrid::detail::GridLayout layout = bgrid::detail::plan_layout(dim, s.n, b, radius, nullptr);
  const std::int64_t max_cells = bgrid::detail::max_cells(s.n);
  for (;;) {
    bgrid::detail::choose_axis_order(dim, s.x.data(), s.n, layout);
    double needed = 0.0;
    const bool ok =
        dim == 1 ? bgrid::detail::build_grid<1>(s.x.data(), s.n, layout, max_cells, 1, {},
                                                bgrid::detail::GridOrder::kIndex, g.storage, needed)
        : dim == 2
            ? bgrid::detail::build_grid<2>(s.x.data(), s.n, layout, max_cells, 1, {},
                                           bgrid::detail::GridOrder::kIndex, g.storage, needed)
            : bgrid::detail::build_grid<3>(s.x.data(), s.n, layout, max_cells, 1, {},
                                           bgrid::detail::GridOrder::kIndex, g.storage, needed);
    if (ok) break;
    bgrid::detail::coarsen_layout(dim, b, needed, max_cells, layout);
  }
  const bool uniform = s.h.size() == 1;
  g.in.filter.x = s.x.data();
  g.in.filter.h = s.h.data();
  g.in.filter.scale = scale;
  g.in.filter.threshold =
      uniform ? bgrid::detail::sqrt_threshold(bgrid::detail::support_radius(scale, s.h[0])) : 0.0;
  g.in.filter.outer = g.storage.outer.data();
  g.in.h0 = s.h[0];
  g.in.inner = g.storage.inner.data();
  g.in.pos = g.storage.pos.data();
  g.in.end = g.storage.end.data();
}

// The candidates of particles [i0, i1): the bits keep_body stores for them.
std::int64_t candidates(const SearchInput& in, std::int64_t i0, std::int64_t i1) {
  std::int64_t c = 0;
  for (std::int64_t i = i0; i < i1; ++i) c += in.end[in.inner[i]] - in.pos[i] - 1;
  return c;
}

template <int Dim, bool kUniform>
void check_range(Isa isa, const SearchInput& in, std::int64_t i0, std::int64_t i1,
                 std::int64_t room, const std::string& what) {
  namespace driver = bgrid::detail::driver;
  SCOPED_TRACE(what + ", particles [" + std::to_string(i0) + ", " + std::to_string(i1) +
               "), room " + std::to_string(room));
  Recorder<Dim, kUniform> want, got;
  driver::scan_particles<OuterLists, Dim, kUniform>(isa, in, i0, i1, want);

  std::vector<std::uint64_t> words(static_cast<std::size_t>(room) + 1, ~std::uint64_t{0});
  std::atomic<std::int64_t> progress{-1};
  const std::int64_t total =
      driver::keep_pairs<Dim, kUniform>(isa, in, i0, i1, words.data(), room, progress);
  // The count is the search's, kept or not.
  std::int64_t found = 0;
  for (std::size_t k = 1; k < want.rows.size(); k += 2) found += want.rows[k];
  ASSERT_EQ(total, found);
  ASSERT_EQ(total, (driver::count_pairs<OuterLists, Dim, kUniform>(isa, in, i0, i1)));
  const std::int64_t upto = progress.load();
  ASSERT_GE(upto, i0);
  ASSERT_LE(upto, i1);
  // What was kept fits the room, and what was not would not have.
  EXPECT_LE((candidates(in, i0, upto) + 63) / 64, room);
  if (upto < i1) {
    EXPECT_GT((candidates(in, i0, upto + 1) + 63) / 64, room);
  }
  EXPECT_EQ(words[static_cast<std::size_t>(room)], ~std::uint64_t{0}) << "wrote past the room";

  // The kept particles replayed in two pieces, the rest searched.
  const std::int64_t cut = i0 + (upto - i0) / 3;
  std::int64_t bit = driver::replay_pairs<Dim, kUniform>(isa, in, i0, cut, words.data(), 0, got);
  EXPECT_EQ(bit, candidates(in, i0, cut));
  bit = driver::replay_pairs<Dim, kUniform>(isa, in, cut, upto, words.data(), bit, got);
  EXPECT_EQ(bit, candidates(in, i0, upto));
  driver::scan_particles<OuterLists, Dim, kUniform>(isa, in, upto, i1, got);
  EXPECT_EQ(got.rows, want.rows);
  ASSERT_EQ(got.pairs.size(), want.pairs.size());
  EXPECT_TRUE(got.pairs == want.pairs) << "a pair or its values differ";
}

template <int Dim, bool kUniform>
void check_set(const PointSet& s, const std::string& what) {
  Grid g;
  build(s, 2.0, g);
  const SearchInput& in = g.in;
  const std::int64_t all = candidates(in, 0, s.n);
  ASSERT_GT(all, 0);
  std::mt19937 rng(23);
  std::uniform_int_distribution<std::int64_t> at(0, s.n);
  for (int isa = 0; isa <= static_cast<int>(bgrid::detail::detected_isa()); ++isa) {
    const auto set = static_cast<Isa>(isa);
    const std::string name = what + ", instruction set " + std::to_string(isa);
    // All kept; a third of the room; no room; a word.
    for (const std::int64_t room : {all / 64 + 2, all / 192, std::int64_t{0}, std::int64_t{1}})
      check_range<Dim, kUniform>(set, in, 0, s.n, room, name);
    for (int k = 0; k < 6; ++k) {
      std::int64_t i0 = at(rng), i1 = at(rng);
      if (i0 > i1) std::swap(i0, i1);
      const std::int64_t c = candidates(in, i0, i1);
      check_range<Dim, kUniform>(set, in, i0, i1, c / 64 + 1, name);
      check_range<Dim, kUniform>(set, in, i0, i1, c / 128, name);
    }
  }
}

// Jittered lattices with pairs near the cutoff, in 1, 2 and 3 dimensions, with one h and with
// an h per particle.
PointSet jittered(int dim, int per_axis, double h, unsigned seed) {
  PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, h);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double& v : s.x) v += u(rng);
  return s;
}

TEST(KeptTail, ReplayGivesTheSearchsPairsAndBits1D) {
  check_set<1, true>(jittered(1, 3000, 1.3, 1), "1-D, one h");
  PointSet s = jittered(1, 3000, 1.3, 2);
  bgrid_test::vary_h(s, 0.8, 1.2, 3);
  check_set<1, false>(s, "1-D, h per particle");
}

TEST(KeptTail, ReplayGivesTheSearchsPairsAndBits2D) {
  check_set<2, true>(jittered(2, 60, 1.3, 4), "2-D, one h");
  PointSet s = jittered(2, 60, 1.3, 5);
  bgrid_test::vary_h(s, 0.8, 1.2, 6);
  check_set<2, false>(s, "2-D, h per particle");
}

TEST(KeptTail, ReplayGivesTheSearchsPairsAndBits3D) {
  check_set<3, true>(jittered(3, 16, 1.2, 7), "3-D, one h");
  PointSet s = jittered(3, 16, 1.2, 8);
  bgrid_test::vary_h(s, 0.8, 1.2, 9);
  check_set<3, false>(s, "3-D, h per particle");
}

}  // namespace
