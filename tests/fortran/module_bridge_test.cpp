// The Fortran module driven from C++: module bgrid's find (through bind(C) entry points in
// module_bridge.f90) and the C API's bgrid_find give the same pair lists, kernel values and
// errors, bit for bit, on the same data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bgrid/bgrid.h"

extern "C" {
int module_bridge_find(int dim, int n, const double* x, int nh, const double* h, int skf,
                       int capacity, int* niac, int* pair_i, int* pair_j, double* w, double* dwdx,
                       int* countiac, char* errmsg, int errlen);
void module_bridge_release(void);
}

namespace {

struct PairList {
  int status = -1;
  int niac = 0;
  std::vector<int> pair_i, pair_j, countiac;
  std::vector<double> w, dwdx;
  std::string message;

  PairList(int dim, int n, int capacity)
      : pair_i(capacity), pair_j(capacity), countiac(n), w(capacity), dwdx(dim * capacity) {}
};

std::vector<double> random_points(int dim, int n, double side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  std::vector<double> x(static_cast<size_t>(dim) * n);
  for (double& v : x) v = u(rng);
  return x;
}

PairList run_module(int dim, int n, const std::vector<double>& x, const std::vector<double>& h,
                    int skf, int capacity) {
  PairList p(dim, n, capacity);
  char msg[512];
  p.status = module_bridge_find(dim, n, x.data(), static_cast<int>(h.size()), h.data(), skf,
                                capacity, &p.niac, p.pair_i.data(), p.pair_j.data(), p.w.data(),
                                p.dwdx.data(), p.countiac.data(), msg, sizeof msg);
  p.message = msg;
  return p;
}

PairList run_c_api(int dim, int n, const std::vector<double>& x, const std::vector<double>& h,
                   int skf, int capacity) {
  PairList p(dim, n, capacity);
  bgrid_finder* f = nullptr;
  EXPECT_EQ(bgrid_create(&f), BGRID_OK);
  p.status =
      bgrid_find(f, dim, n, x.data(), static_cast<int>(h.size()), h.data(), skf, capacity, &p.niac,
                 p.pair_i.data(), p.pair_j.data(), p.w.data(), p.dwdx.data(), p.countiac.data());
  p.message = bgrid_last_error(f);
  bgrid_destroy(f);
  return p;
}

void expect_identical(const PairList& a, const PairList& b, int dim) {
  ASSERT_EQ(a.status, BGRID_OK) << a.message;
  ASSERT_EQ(b.status, BGRID_OK) << b.message;
  ASSERT_EQ(a.niac, b.niac);
  ASSERT_GT(a.niac, 0);
  for (int k = 0; k < a.niac; ++k) {
    ASSERT_EQ(a.pair_i[k], b.pair_i[k]) << "pair " << k + 1;
    ASSERT_EQ(a.pair_j[k], b.pair_j[k]) << "pair " << k + 1;
    ASSERT_EQ(std::memcmp(&a.w[k], &b.w[k], sizeof(double)), 0) << "w of pair " << k + 1;
    ASSERT_EQ(std::memcmp(&a.dwdx[k * dim], &b.dwdx[k * dim], dim * sizeof(double)), 0)
        << "dwdx of pair " << k + 1;
  }
  EXPECT_EQ(a.countiac, b.countiac);
}

class ModuleBridge : public ::testing::Test {
 protected:
  void TearDown() override { module_bridge_release(); }
};

TEST_F(ModuleBridge, SamePairListAsTheCApiInEveryDimensionAndKernel) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (int skf = 1; skf <= 3; ++skf) {
      SCOPED_TRACE("dim " + std::to_string(dim) + ", skf " + std::to_string(skf));
      const int n = 500;
      const auto x = random_points(dim, n, 1.0, 100 * dim + skf);
      std::vector<double> h(n);
      std::mt19937 rng(7 * dim + skf);
      std::uniform_real_distribution<double> u(0.5, 1.5);
      const double h0 = std::pow(4.0 / n, 1.0 / dim);
      for (double& v : h) v = h0 * u(rng);
      const int capacity = 200000;
      expect_identical(run_module(dim, n, x, h, skf, capacity),
                       run_c_api(dim, n, x, h, skf, capacity), dim);
      const std::vector<double> h1{h0};
      expect_identical(run_module(dim, n, x, h1, skf, capacity),
                       run_c_api(dim, n, x, h1, skf, capacity), dim);
    }
  }
}

TEST_F(ModuleBridge, SameErrorAsTheCApi) {
  const int dim = 2, n = 50;
  auto x = random_points(dim, n, 1.0, 3);
  x[2 * 9 + 1] = std::nan("");  // particle 10, coordinate 2
  const std::vector<double> h(n, 0.1);
  const PairList m = run_module(dim, n, x, h, 1, 1000);
  const PairList c = run_c_api(dim, n, x, h, 1, 1000);
  EXPECT_EQ(m.status, BGRID_ERROR_NONFINITE_COORDINATE);
  EXPECT_EQ(m.status, c.status);
  EXPECT_EQ(m.message, c.message);
  EXPECT_NE(m.message.find("10"), std::string::npos) << m.message;
}

}  // namespace
