// Repeated finds on inputs of the same size allocate nothing once the buffers have grown.
// This executable replaces the global operator new to count the calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <numeric>
#include <random>
#include <vector>

#include "support/pair_list.hpp"

namespace {
std::atomic<long> g_news{0};
}  // namespace

void* operator new(std::size_t size) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The finder's large buffers are aligned (to cache lines, or to huge pages).
void* operator new(std::size_t size, std::align_val_t align) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

// Calls find `calls` times on s (after one warm-up call) and returns the operator new calls made.
long news_during_finds(bgrid::PairFinder& finder, const bgrid_test::PointSet& s, int skf,
                       int calls) {
  std::vector<int> count(s.n);
  bgrid::Particles p{s.dim, s.n, s.x.data(), static_cast<int>(s.h.size()), s.h.data()};
  bgrid::PairList out;
  out.countiac = count.data();
  EXPECT_EQ(finder.find(p, skf, out), bgrid::Status::kCapacityExceeded);
  const int capacity = out.niac;
  std::vector<int> pi(capacity), pj(capacity);
  std::vector<double> w(capacity), dwdx(static_cast<std::size_t>(s.dim) * capacity);
  out.capacity = capacity;
  out.pair_i = pi.data();
  out.pair_j = pj.data();
  out.w = w.data();
  out.dwdx = dwdx.data();
  out.countiac = count.data();
  EXPECT_EQ(finder.find(p, skf, out), bgrid::Status::kOk) << finder.last_error();
  const long before = g_news.load();
  for (int k = 0; k < calls; ++k) EXPECT_EQ(finder.find(p, skf, out), bgrid::Status::kOk);
  return g_news.load() - before;
}

TEST(Allocation, RepeatedFindsAllocateNothing) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (int threads : {1, 2}) {
      // Just above the size at which the grid is built in parallel.
      const int per_axis = dim == 1 ? 52000 : (dim == 2 ? 230 : 38);
      bgrid_test::PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, 1.1);
      bgrid::PairFinder finder;
      finder.set_threads(threads);
      EXPECT_EQ(news_during_finds(finder, s, 1, 3), 0) << "dim " << dim << ", threads " << threads;
      bgrid_test::vary_h(s, 0.9, 1.1, 3);
      EXPECT_EQ(news_during_finds(finder, s, 3, 3), 0) << "variable h, dim " << dim;
    }
  }
}

// The same particles numbered at random: the finder then searches in cell order, and for the
// canonical order gathers the pairs from its own cell-ordered list.
TEST(Allocation, RepeatedFindsInRandomIndexOrderAllocateNothing) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (int threads : {1, 2}) {
      const int per_axis = dim == 1 ? 52000 : (dim == 2 ? 230 : 38);
      bgrid_test::PointSet s = bgrid_test::lattice(dim, per_axis, 1.0, 1.1);
      std::vector<int> order(s.n);
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), std::mt19937(7 + dim));
      std::vector<double> x(s.x.size());
      for (int k = 0; k < s.n; ++k)
        for (int d = 0; d < dim; ++d) x[k * dim + d] = s.x[order[k] * dim + d];
      s.x = x;
      for (const auto order_mode :
           {bgrid::PairFinder::Order::kCanonical, bgrid::PairFinder::Order::kAny}) {
        bgrid::PairFinder finder;
        finder.set_threads(threads);
        finder.set_order(order_mode);
        EXPECT_EQ(news_during_finds(finder, s, 1, 3), 0)
            << "dim " << dim << ", threads " << threads;
      }
    }
  }
}

TEST(Allocation, TheCountingOperatorNewIsInUse) {
  const long before = g_news.load();
  std::vector<int>* volatile v = new std::vector<int>(100, 3);
  EXPECT_EQ((*v)[99], 3);
  delete v;
  EXPECT_EQ(g_news.load(), before + 2);
}

}  // namespace
