// A differential fuzzer of the C API: random cases through bgrid_find against the O(N^2) brute
// force of the direct_find contract (pairs, their order, countiac, and w and dwdx bit for bit),
// and the error paths against what bgrid.h promises (status, the particle the message names,
// nothing written, nothing past the arrays, the required count and a retry).
//
// Every case is drawn from (seed, case) alone and runs on a finder of its own, so that
// `--seed K --case C` re-runs exactly one case. Within a case the finder is called several times
// (other threads, divisions, modes, and an error path in between), as a program reuses it.
#include <algorithm>
#include <cfloat>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bgrid/bgrid.h"
#include "random_cases.hpp"
#include "support/brute_force.hpp"

namespace {

using bgrid_fuzz::PointCase;
using bgrid_fuzz::Rng;
using bgrid_test::PairListData;

struct Options {
  std::uint64_t seed = 1;
  std::int64_t first = 0;   // the first case index
  std::int64_t cases = -1;  // how many (-1: until `seconds` have passed)
  double seconds = 0.0;
  int dim = 0;         // 0: drawn per case
  bool large = false;  // every case of tens of thousands of particles
  bool keep_going = false;
  bool verbose = false;
  std::string program;
};

struct Stats {
  std::int64_t cases = 0, calls = 0, pairs = 0, largest_n = 0, large_cases = 0;
  std::int64_t nonfinite = 0, bad_h = 0, short_capacity = 0, invalid = 0, failures = 0;
};

std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

double from_bits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

std::string show(double v) {
  return format("%.17g (%#018llx)", v, static_cast<unsigned long long>(bits_of(v)));
}

// The values the output arrays hold before a call: entries the call may write, and guards past
// the end of each array that it must not. Quiet NaNs with a payload, so that no computed value
// can equal them by accident.
int fill_int(std::size_t k) {
  return -1000000 - static_cast<int>(k % 1000);
}
int guard_int(std::size_t k) {
  return 0x5a5a0000 + static_cast<int>(k % 1000);
}
double fill_double(std::size_t k) {
  return from_bits(0x7ff8dead00000000ull | k);
}
double guard_double(std::size_t k) {
  return from_bits(0x7ff8beef00000000ull | k);
}

/// One call's settings, drawn per call.
struct Config {
  int threads = 1;
  int divisions[3] = {0, 0, 0};  // all 0: automatic
  bool pairs_only = false;
  bool any_order = false;    // BGRID_ORDER_ANY: the list is sorted before the comparison
  bool null_kernel = false;  // pass NULL w and dwdx (pairs-only mode only)
  int slack = 0;             // capacity beyond the pairs needed

  std::string describe(int dim) const {
    std::string s = format("threads %d, divisions ", threads);
    if (divisions[0] == 0) {
      s += "auto";
    } else {
      for (int d = 0; d < dim; ++d) s += format(d == 0 ? "%d" : "x%d", divisions[d]);
    }
    if (pairs_only) s += null_kernel ? ", pairs only (w, dwdx NULL)" : ", pairs only";
    if (any_order) s += ", any order";
    return s + format(", capacity niac+%d", slack);
  }
};

Config draw_config(Rng& rng, int dim, int n) {
  Config c;
  c.threads = static_cast<int>(rng.pick({1, 1, 2, 2, 0}));
  int how = static_cast<int>(rng.integer(0, 6));
  // Few cells make the search O(n^2) (one cell: every pair a candidate), which is legal but
  // slow: large sets get the automatic divisions or many.
  if (n > 6000 && (how == 2 || how == 3 || how == 6)) how = how == 6 ? 5 : 4;
  for (int d = 0; d < dim; ++d) {
    switch (how) {
      case 0:
      case 1:
        c.divisions[d] = 0;
        break;
      case 2:
        c.divisions[d] = 1;
        break;
      case 3:
        c.divisions[d] = static_cast<int>(rng.integer(1, 8));
        break;
      case 4:  // far more than the caps allow
        c.divisions[d] = static_cast<int>(rng.pick({1000000, INT_MAX, 65536}));
        break;
      case 5:  // more than the particles
        c.divisions[d] = n + 13;
        break;
      default:  // one axis coarse, the others fine, or the reverse
        c.divisions[d] = rng.chance(0.5) ? 1 : static_cast<int>(rng.integer(2, 5000));
        break;
    }
  }
  c.pairs_only = rng.chance(0.3);
  c.null_kernel = c.pairs_only && rng.chance(0.5);
  c.any_order = rng.chance(0.3);
  c.slack = rng.chance(0.5) ? 0 : static_cast<int>(rng.integer(1, 100));
  return c;
}

/// The caller's output arrays, with guards past the end of each.
struct Outputs {
  int dim, n, capacity, guard;
  std::vector<int> pi, pj, count;
  std::vector<double> w, dwdx;
  int niac = -12345;
  double seconds = 0.0;  // the time of the last call
  int* pi_ptr;
  int* pj_ptr;
  double* w_ptr;
  double* dwdx_ptr;
  int* count_ptr;

  Outputs(Rng& rng, int dim_, int n_, int capacity_, bool null_kernel)
      : dim(dim_), n(n_), capacity(capacity_), guard(static_cast<int>(rng.integer(1, 8))) {
    const std::size_t cap = static_cast<std::size_t>(std::max(capacity, 0));
    pi.resize(cap + guard);
    pj.resize(cap + guard);
    w.resize(cap + guard);
    dwdx.resize(cap * dim + guard);
    count.resize(static_cast<std::size_t>(std::max(n, 0)) + guard);
    for (std::vector<int>* v : {&pi, &pj}) {
      for (std::size_t k = 0; k < v->size(); ++k) (*v)[k] = k < cap ? fill_int(k) : guard_int(k);
    }
    for (std::size_t k = 0; k < count.size(); ++k)
      count[k] = k < static_cast<std::size_t>(n) ? fill_int(k) : guard_int(k);
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = k < cap ? fill_double(k) : guard_double(k);
    for (std::size_t k = 0; k < dwdx.size(); ++k)
      dwdx[k] = k < cap * dim ? fill_double(k) : guard_double(k);
    // NULL where the header allows it.
    const bool no_pairs = capacity == 0 && rng.chance(0.5);
    pi_ptr = no_pairs ? nullptr : pi.data();
    pj_ptr = no_pairs ? nullptr : pj.data();
    w_ptr = null_kernel ? nullptr : w.data();
    dwdx_ptr = null_kernel ? nullptr : dwdx.data();
    count_ptr = n == 0 && rng.chance(0.5) ? nullptr : count.data();
  }

  int call(bgrid_finder* f, int dim_arg, int n_arg, const double* x, int nh, const double* h,
           int skf, int capacity_arg, int* niac_ptr) {
    const auto start = std::chrono::steady_clock::now();
    const int s = bgrid_find(f, dim_arg, n_arg, x, nh, h, skf, capacity_arg, niac_ptr, pi_ptr,
                             pj_ptr, w_ptr, dwdx_ptr, count_ptr);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  }
  int call(bgrid_finder* f, const PointCase& c, int skf) {
    return call(f, c.dim, c.n, c.x.data(), c.nh, c.h.data(), skf, capacity, &niac);
  }

  /// The first guard past the end of an array that was overwritten, or "".
  std::string guards() const {
    const std::size_t cap = static_cast<std::size_t>(std::max(capacity, 0));
    for (std::size_t k = cap; k < pi.size(); ++k) {
      if (pi[k] != guard_int(k)) return format("pair_i[%zu] past the capacity was written", k);
      if (pj[k] != guard_int(k)) return format("pair_j[%zu] past the capacity was written", k);
      if (bits_of(w[k]) != bits_of(guard_double(k)))
        return format("w[%zu] past the capacity was written", k);
    }
    for (std::size_t k = cap * dim; k < dwdx.size(); ++k)
      if (bits_of(dwdx[k]) != bits_of(guard_double(k)))
        return format("dwdx[%zu] past dim * capacity was written", k);
    for (std::size_t k = static_cast<std::size_t>(n); k < count.size(); ++k)
      if (count[k] != guard_int(k)) return format("countiac[%zu] past n was written", k);
    return "";
  }

  /// The first entry of w or dwdx that was written, or "" (pairs-only mode leaves them).
  std::string kernel_untouched() const {
    const std::size_t cap = static_cast<std::size_t>(std::max(capacity, 0));
    for (std::size_t k = 0; k < cap; ++k)
      if (bits_of(w[k]) != bits_of(fill_double(k)))
        return format("w[%zu] was written in pairs-only mode", k);
    for (std::size_t k = 0; k < cap * dim; ++k)
      if (bits_of(dwdx[k]) != bits_of(fill_double(k)))
        return format("dwdx[%zu] was written in pairs-only mode", k);
    return "";
  }

  /// The first entry of any output that a failed call wrote, or "" ("nothing is written").
  std::string untouched() const {
    if (niac != -12345) return format("niac was set to %d", niac);
    const std::size_t cap = static_cast<std::size_t>(std::max(capacity, 0));
    for (std::size_t k = 0; k < cap; ++k) {
      if (pi[k] != fill_int(k)) return format("pair_i[%zu] was written", k);
      if (pj[k] != fill_int(k)) return format("pair_j[%zu] was written", k);
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
      if (count[k] != fill_int(k)) return format("countiac[%zu] was written", k);
    if (std::string s = kernel_untouched(); !s.empty()) return s.substr(0, s.find(" in pairs"));
    return guards();
  }
};

/// The first difference between the oracle's list and the finder's, or "".
// A list of any order put into canonical order in place, each pair with its own w and dwdx
// (when the call wrote them); only the first niac entries move, the guards stay.
void sort_into_canonical_order(Outputs& out, bool kernel) {
  if (out.niac <= 0 || out.pi_ptr == nullptr) return;
  std::vector<int> order(out.niac);
  for (int k = 0; k < out.niac; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return out.pi[a] != out.pi[b] ? out.pi[a] < out.pi[b] : out.pj[a] < out.pj[b];
  });
  const Outputs was = out;
  for (int k = 0; k < out.niac; ++k) {
    out.pi[k] = was.pi[order[k]];
    out.pj[k] = was.pj[order[k]];
    if (!kernel) continue;
    out.w[k] = was.w[order[k]];
    for (int d = 0; d < out.dim; ++d)
      out.dwdx[static_cast<std::size_t>(k) * out.dim + d] =
          was.dwdx[static_cast<std::size_t>(order[k]) * out.dim + d];
  }
}

std::string compare(const PairListData& want, const Outputs& got, bool kernel) {
  if (got.niac != want.niac) return format("niac = %d, want %d", got.niac, want.niac);
  for (int k = 0; k < want.niac; ++k) {
    if (got.pi[k] != want.pair_i[k] || got.pj[k] != want.pair_j[k])
      return format("pair %d is (%d, %d), want (%d, %d)", k + 1, got.pi[k], got.pj[k],
                    want.pair_i[k], want.pair_j[k]);
  }
  for (int i = 0; i < got.n; ++i) {
    if (got.count[i] != want.countiac[i])
      return format("countiac(%d) = %d, want %d", i + 1, got.count[i], want.countiac[i]);
  }
  if (!kernel) return "";
  for (int k = 0; k < want.niac; ++k) {
    if (bits_of(got.w[k]) != bits_of(want.w[k]))
      return format("w of pair %d (%d, %d) is ", k + 1, want.pair_i[k], want.pair_j[k]) +
             show(got.w[k]) + ", want " + show(want.w[k]);
  }
  const std::size_t entries = static_cast<std::size_t>(want.niac) * got.dim;
  for (std::size_t e = 0; e < entries; ++e) {
    if (bits_of(got.dwdx[e]) != bits_of(want.dwdx[e])) {
      const std::size_t k = e / got.dim;
      return format("dwdx(%zu) of pair %zu (%d, %d) is ", e % got.dim + 1, k + 1, want.pair_i[k],
                    want.pair_j[k]) +
             show(got.dwdx[e]) + ", want " + show(want.dwdx[e]);
    }
  }
  return "";
}

/**
 * The brute force's list for a sorted 1-D set with one h, in O(N + pairs): for x_j >= x_i,
 * dx = x_i - x_j, dx*dx and its square root are monotone in x_j (every operation is correctly
 * rounded, hence monotone), and the radius is the same for every pair, so the first rejected j
 * ends the scan of i. The accepted pairs are computed with the brute force's own operations.
 */
PairListData sweep_oracle(const PointCase& c, int skf) {
  PairListData out;
  out.countiac.assign(c.n, 0);
  const int scale_k = skf == 1 ? 2 : 3;
  const double* x = c.x.data();
  const double* h = c.h.data();
  for (int i = 0; i < c.n - 1; ++i) {
    for (int j = i + 1; j < c.n; ++j) {
      double dx[3] = {x[i] - x[j], 0.0, 0.0};
      double r2 = 0.0;
      r2 = r2 + dx[0] * dx[0];
      const double hbar = c.nh == 1 ? h[0] : (h[i] + h[j]) / 2;
      if (!(std::sqrt(r2) < scale_k * hbar)) break;
      out.pair_i.push_back(i + 1);
      out.pair_j.push_back(j + 1);
      ++out.countiac[i];
      ++out.countiac[j];
      double w, dwdx[3];
      bgrid::kernel(1, skf, std::sqrt(r2), dx, hbar, &w, dwdx);
      out.w.push_back(w);
      out.dwdx.push_back(dwdx[0]);
    }
  }
  out.niac = static_cast<int>(out.pair_i.size());
  return out;
}

/// The first difference between two oracle lists, or "".
std::string same_lists(const PairListData& a, const PairListData& b) {
  if (a.niac != b.niac) return format("niac %d and %d", a.niac, b.niac);
  for (int k = 0; k < a.niac; ++k) {
    if (a.pair_i[k] != b.pair_i[k] || a.pair_j[k] != b.pair_j[k] ||
        bits_of(a.w[k]) != bits_of(b.w[k]) || bits_of(a.dwdx[k]) != bits_of(b.dwdx[k]))
      return format("pair %d", k + 1);
  }
  return a.countiac == b.countiac ? "" : "countiac";
}

std::string status_text(int s, bgrid_finder* f) {
  return format("status %d (%s): \"%s\"", s, bgrid_status_name(s), bgrid_last_error(f));
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// One case: its draws, its finder, and the failure (the first difference), if any.
class CaseRun {
 public:
  CaseRun(const Options& o, std::int64_t index, Stats& stats)
      : rng_(o.seed, static_cast<std::uint64_t>(index)), stats_(stats), verbose_(o.verbose) {
    dim_ = static_cast<int>(rng_.integer(1, 3));
    if (o.dim != 0) dim_ = o.dim;
    skf_ = static_cast<int>(rng_.integer(1, 3));
    const int n = bgrid_fuzz::draw_n(rng_, dim_, o.large);
    if (dim_ == 1 && rng_.chance(o.large ? 0.5 : 0.05)) {
      pc_ = bgrid_fuzz::draw_sorted_line(rng_, o.large, skf_);
      want_ = sweep_oracle(pc_, skf_);
      // The sweep against the brute force wherever that is cheap.
      if (pc_.n <= 3000) {
        const PairListData brute =
            bgrid_test::brute_force(1, pc_.n, pc_.x.data(), pc_.nh, pc_.h.data(), skf_, true);
        if (std::string d = same_lists(brute, want_); !d.empty())
          fail("the sweep oracle differs from the brute force: " + d);
      }
    } else {
      pc_ = bgrid_fuzz::draw_points(rng_, dim_, n, skf_);
      want_ = bgrid_test::brute_force(dim_, pc_.n, pc_.x.data(), pc_.nh, pc_.h.data(), skf_, true);
    }
    if (pc_.n == 0 && rng_.chance(0.5)) {
      // x and h may be NULL when n == 0.
      null_input_ = true;
    }
    if (bgrid_create(&finder_) != BGRID_OK) fail("bgrid_create failed");
  }
  ~CaseRun() { bgrid_destroy(finder_); }

  std::string describe() const {
    return format("dim %d, n %d, skf %d, nh %d, %d pairs: ", dim_, pc_.n, skf_, pc_.nh,
                  want_.niac) +
           pc_.what;
  }
  const std::string& failure() const { return failure_; }
  const std::string& step() const { return step_; }

  void run() {
    if (!failure_.empty()) return;
    stats_.largest_n = std::max<std::int64_t>(stats_.largest_n, pc_.n);
    if (pc_.n >= 20000) ++stats_.large_cases;
    // One to three good calls, and among them at most one error path and perhaps one call on
    // another input.
    const int calls = static_cast<int>(rng_.integer(1, 3));
    const int mode = static_cast<int>(rng_.integer(0, 9));
    const int error_at = static_cast<int>(rng_.integer(0, calls));
    const bool other = rng_.chance(0.3);
    const int other_at = static_cast<int>(rng_.integer(0, calls));
    for (int k = 0; k <= calls && failure_.empty(); ++k) {
      if (k == error_at) {
        if (mode == 0 || mode == 1) nonfinite_coordinates();
        if (mode == 2 || mode == 3) bad_smoothing_length();
        if (mode == 4 || mode == 5) short_capacity();
        if (mode == 6) invalid_argument();
      }
      if (other && k == other_at && failure_.empty()) other_input();
      if (k < calls && failure_.empty()) good_call(k + 1);
    }
  }

 private:
  void fail(const std::string& what) {
    if (failure_.empty()) failure_ = what;
  }

  const double* x() const { return null_input_ ? nullptr : pc_.x.data(); }
  const double* h() const { return null_input_ ? nullptr : pc_.h.data(); }

  void apply(const Config& c, int dim) {
    if (bgrid_set_threads(finder_, c.threads) != BGRID_OK) fail("bgrid_set_threads failed");
    if (bgrid_set_divisions(finder_, dim, c.divisions) != BGRID_OK)
      fail("bgrid_set_divisions failed: " + std::string(bgrid_last_error(finder_)));
    std::copy(c.divisions, c.divisions + 3, requested_[dim]);
    if (rng_.chance(0.2)) {
      // The setting of another dim must change nothing here.
      const int other = dim % 3 + 1;
      const int div[3] = {2, 3, 1};
      if (bgrid_set_divisions(finder_, other, div) != BGRID_OK) fail("bgrid_set_divisions failed");
      std::copy(div, div + 3, requested_[other]);
    }
    if (bgrid_set_pairs_only(finder_, c.pairs_only ? 1 : 0) != BGRID_OK)
      fail("bgrid_set_pairs_only failed");
    if (bgrid_set_order(finder_, c.any_order ? BGRID_ORDER_ANY : BGRID_ORDER_CANONICAL) != BGRID_OK)
      fail("bgrid_set_order failed");
  }
  void apply(const Config& c) { apply(c, dim_); }

  // A successful call must give the oracle's list; checked with everything the header says
  // about a success.
  void check_success(int status, Outputs& out, const Config& c, const PairListData& want, int dim) {
    ++stats_.calls;
    if (verbose_) std::printf("  %s: %.4f s\n", step_.c_str(), out.seconds);
    if (status != BGRID_OK) return fail(status_text(status, finder_));
    if (std::strcmp(bgrid_last_error(finder_), "") != 0)
      return fail(format("bgrid_last_error after a success is \"%s\"", bgrid_last_error(finder_)));
    if (c.any_order) sort_into_canonical_order(out, !c.pairs_only);
    if (std::string d = compare(want, out, !c.pairs_only); !d.empty()) return fail(d);
    if (std::string d = out.guards(); !d.empty()) return fail(d);
    if (c.pairs_only && !c.null_kernel) {
      if (std::string d = out.kernel_untouched(); !d.empty()) return fail(d);
    }
    if (bgrid_required_pairs(finder_) != want.niac)
      return fail(format("bgrid_required_pairs = %.17g, want %d", bgrid_required_pairs(finder_),
                         want.niac));
    int used[3] = {-1, -1, -1};
    if (bgrid_divisions_used(finder_, used) != BGRID_OK) return fail("bgrid_divisions_used failed");
    const int* asked = requested_[dim];
    for (int d = 0; d < 3; ++d) {
      const bool ok =
          d >= dim ? used[d] == 1 : used[d] >= 1 && (asked[0] == 0 || used[d] <= asked[d]);
      if (!ok)
        return fail(format("divisions used %d x %d x %d, asked for %d x %d x %d", used[0], used[1],
                           used[2], asked[0], asked[1], asked[2]));
    }
    stats_.pairs += want.niac;
  }
  void check_success(int status, Outputs& out, const Config& c) {
    check_success(status, out, c, want_, dim_);
  }

  void good_call(int number) {
    const Config c = draw_config(rng_, dim_, pc_.n);
    step_ = format("call %d: ", number) + c.describe(dim_);
    apply(c);
    Outputs out(rng_, dim_, pc_.n, want_.niac + c.slack, c.null_kernel);
    const int s = out.call(finder_, dim_, pc_.n, x(), pc_.nh, h(), skf_, out.capacity, &out.niac);
    check_success(s, out, c);
  }

  // Another input on the same finder, whose buffers have grown or must grow for it: the first
  // m particles (x(dim, maxn) with m < maxn), or the same coordinates read in another dim, with
  // another kernel; against an oracle of its own.
  void other_input() {
    int dim = dim_, n = pc_.n;
    if (pc_.n <= 1500 && rng_.chance(0.4)) {
      dim = dim_ % 3 + static_cast<int>(rng_.integer(0, 1)) + 1;
      if (dim > 3) dim -= 3;
      n = pc_.n * dim_ / dim;
    } else {
      // (The brute force of a prefix of a large set would cost as much as the set's.)
      n = static_cast<int>(rng_.integer(0, pc_.sorted_line ? pc_.n : std::min(pc_.n, 6000)));
    }
    const int nh = pc_.nh == pc_.n && n <= pc_.n && n > 0 ? n : 1;
    const int skf = static_cast<int>(rng_.integer(1, 3));
    const std::vector<double> one_h = {pc_.h.empty() ? 1.0 : pc_.h[0]};
    const double* h = nh == 1 ? one_h.data() : pc_.h.data();
    PairListData want;
    if (pc_.sorted_line && dim == 1) {
      PointCase prefix = pc_;
      prefix.n = n;
      prefix.nh = nh;
      prefix.h.assign(h, h + nh);
      want = sweep_oracle(prefix, skf);
    } else {
      want = bgrid_test::brute_force(dim, n, pc_.x.data(), nh, h, skf, true);
    }
    const Config c = draw_config(rng_, dim, n);
    step_ = format("another input: dim %d, n %d, nh %d, skf %d, %d pairs; ", dim, n, nh, skf,
                   want.niac) +
            c.describe(dim);
    apply(c, dim);
    Outputs out(rng_, dim, n, want.niac + c.slack, c.null_kernel);
    const int s = out.call(finder_, dim, n, pc_.x.data(), nh, h, skf, out.capacity, &out.niac);
    check_success(s, out, c, want, dim);
  }

  // A particle index for a bad value: often the first or the last (the ends of the vector
  // loops), otherwise anywhere.
  int bad_index(int count) {
    const double u = rng_.uniform();
    if (u < 0.15) return 0;
    if (u < 0.3) return count - 1;
    return static_cast<int>(rng_.integer(0, count - 1));
  }

  void nonfinite_coordinates() {
    if (pc_.n == 0) return;
    ++stats_.nonfinite;
    const Config c = draw_config(rng_, dim_, pc_.n);
    apply(c);
    std::vector<double> x = pc_.x, h = pc_.h;
    const int bad = static_cast<int>(rng_.integer(1, 3));
    std::int64_t first = INT64_MAX;
    for (int b = 0; b < bad; ++b) {
      const int j = bad_index(pc_.n), d = static_cast<int>(rng_.integer(0, dim_ - 1));
      const double v = rng_.pick<double>({NAN, -NAN, HUGE_VAL, -HUGE_VAL});
      x[static_cast<std::size_t>(j) * dim_ + d] = v;
      first = std::min(first, static_cast<std::int64_t>(j) * dim_ + d);
    }
    // (A later draw may have overwritten an earlier one at the same place.)
    const std::string first_kind = std::isnan(x[first]) ? "NaN" : "Inf";
    // Sometimes a bad h as well: the header does not rank the two, so either report must name
    // its first offender.
    int first_h = -1;
    if (rng_.chance(0.25)) {
      first_h = bad_index(pc_.nh);
      h[first_h] = -1.0;
    }
    const int j = static_cast<int>(first / dim_) + 1, d = static_cast<int>(first % dim_) + 1;
    step_ = format("non-finite coordinate, first x(%d) of particle %d%s; ", d, j,
                   first_h >= 0 ? format(", and h(%d) = -1", first_h + 1).c_str() : "") +
            c.describe(dim_);
    Outputs out(rng_, dim_, pc_.n, want_.niac + c.slack, c.null_kernel);
    const int s =
        out.call(finder_, dim_, pc_.n, x.data(), pc_.nh, h.data(), skf_, out.capacity, &out.niac);
    ++stats_.calls;
    const std::string msg = bgrid_last_error(finder_);
    if (s == BGRID_ERROR_NONFINITE_COORDINATE) {
      const std::string prefix = format("particle %d: x(%d)", j, d);
      if (!starts_with(msg, prefix) || msg.find(first_kind) == std::string::npos)
        return fail(format("message \"%s\", want \"%s ... %s\"", msg.c_str(), prefix.c_str(),
                           first_kind.c_str()));
    } else if (s == BGRID_ERROR_INVALID_SMOOTHING_LENGTH && first_h >= 0) {
      check_h_message(msg, first_h);
    } else {
      return fail(status_text(s, finder_) + ", want BGRID_ERROR_NONFINITE_COORDINATE");
    }
    if (std::string w = out.untouched(); !w.empty()) return fail(w);
  }

  void check_h_message(const std::string& msg, int first) {
    if (pc_.nh == 1) {
      if (msg.find('h') == std::string::npos)
        fail(format("message \"%s\" does not name h", msg.c_str()));
      return;
    }
    const std::string prefix = format("particle %d: h", first + 1);
    if (!starts_with(msg, prefix))
      fail(format("message \"%s\", want \"%s ...\"", msg.c_str(), prefix.c_str()));
  }

  void bad_smoothing_length() {
    if (pc_.n == 0) return;
    ++stats_.bad_h;
    const Config c = draw_config(rng_, dim_, pc_.n);
    apply(c);
    std::vector<double> h = pc_.h;
    const int bad = static_cast<int>(rng_.integer(1, 3));
    int first = INT_MAX;
    for (int b = 0; b < bad; ++b) {
      const int j = bad_index(pc_.nh);
      h[j] = rng_.pick<double>(
          {0.0, -0.0, -1.0, -DBL_TRUE_MIN, -DBL_MAX, HUGE_VAL, -HUGE_VAL, NAN, -NAN, -pc_.h[j]});
      first = std::min(first, j);
    }
    step_ = format("bad h, first h(%d) = %g; ", first + 1, h[first]) + c.describe(dim_);
    Outputs out(rng_, dim_, pc_.n, want_.niac + c.slack, c.null_kernel);
    const int s = out.call(finder_, dim_, pc_.n, pc_.x.data(), pc_.nh, h.data(), skf_, out.capacity,
                           &out.niac);
    ++stats_.calls;
    if (s != BGRID_ERROR_INVALID_SMOOTHING_LENGTH)
      return fail(status_text(s, finder_) + ", want BGRID_ERROR_INVALID_SMOOTHING_LENGTH");
    check_h_message(bgrid_last_error(finder_), first);
    if (std::string w = out.untouched(); !w.empty()) return fail(w);
  }

  void short_capacity() {
    if (want_.niac == 0) return;
    ++stats_.short_capacity;
    Config c = draw_config(rng_, dim_, pc_.n);
    apply(c);
    const double u = rng_.uniform();
    const int capacity = u < 0.25  ? want_.niac - 1
                         : u < 0.4 ? 0
                                   : static_cast<int>(rng_.integer(0, want_.niac - 1));
    step_ = format("capacity %d of %d; ", capacity, want_.niac) + c.describe(dim_);
    Outputs out(rng_, dim_, pc_.n, capacity, c.null_kernel);
    const int s = out.call(finder_, pc_, skf_);
    ++stats_.calls;
    if (s != BGRID_ERROR_CAPACITY_EXCEEDED)
      return fail(status_text(s, finder_) + ", want BGRID_ERROR_CAPACITY_EXCEEDED");
    if (out.niac != want_.niac)
      return fail(format("niac = %d on overflow, want the required %d", out.niac, want_.niac));
    if (bgrid_required_pairs(finder_) != want_.niac)
      return fail(format("bgrid_required_pairs = %.17g, want %d", bgrid_required_pairs(finder_),
                         want_.niac));
    if (std::strlen(bgrid_last_error(finder_)) == 0) return fail("no message on overflow");
    if (std::string d = out.guards(); !d.empty()) return fail(d);
    if (c.pairs_only && !c.null_kernel) {
      if (std::string d = out.kernel_untouched(); !d.empty()) return fail(d);
    }
    // The retry with the count it gave, on the same finder.
    step_ += format("; the retry with capacity %d", out.niac);
    c.slack = 0;
    Outputs again(rng_, dim_, pc_.n, out.niac, c.null_kernel);
    check_success(again.call(finder_, pc_, skf_), again, c);
  }

  void invalid_argument() {
    ++stats_.invalid;
    const Config c = draw_config(rng_, dim_, pc_.n);
    apply(c);
    Outputs out(rng_, dim_, pc_.n, want_.niac + c.slack, c.null_kernel);
    int dim = dim_, n = pc_.n, nh = pc_.nh, skf = skf_, capacity = out.capacity;
    const double* xp = pc_.x.data();
    const double* hp = pc_.h.data();
    int* niac = &out.niac;
    int which = static_cast<int>(rng_.integer(0, 10));
    if (n == 0 && which >= 5 && which <= 7) which = 0;
    if (capacity == 0 && (which == 8 || which == 9)) which = 3;
    if (which == 9 && c.pairs_only) which = 4;
    std::string what;
    switch (which) {
      case 0:
        dim = rng_.pick({0, 4, -1, INT_MIN, INT_MAX});
        what = format("dim %d", dim);
        break;
      case 1:
        n = rng_.pick({-1, INT_MIN});
        what = format("n %d", n);
        break;
      case 2:
        nh = n == 2 ? 3 : (n == 0 ? 2 : rng_.pick({0, -1, 2, n + 1}));
        if (nh == n || nh == 1) nh = -1;
        what = format("nh %d", nh);
        break;
      case 3:
        skf = rng_.pick({0, 4, -1, 5});
        what = format("skf %d", skf);
        break;
      case 4:
        capacity = rng_.pick({-1, INT_MIN});
        what = format("max_interaction %d", capacity);
        break;
      case 5:
        xp = nullptr;
        what = "x NULL";
        break;
      case 6:
        hp = nullptr;
        what = "h NULL";
        break;
      case 7:
        out.count_ptr = nullptr;
        what = "countiac NULL";
        break;
      case 8:
        (rng_.chance(0.5) ? out.pi_ptr : out.pj_ptr) = nullptr;
        what = "pair_i or pair_j NULL";
        break;
      case 9:
        (rng_.chance(0.5) ? out.w_ptr : out.dwdx_ptr) = nullptr;
        what = "w or dwdx NULL outside pairs-only mode";
        break;
      default:
        niac = nullptr;
        what = "niac NULL";
        break;
    }
    step_ = "invalid argument: " + what + "; " + c.describe(dim_);
    const int s = out.call(finder_, dim, n, xp, nh, hp, skf, capacity, niac);
    ++stats_.calls;
    if (s != BGRID_ERROR_INVALID_ARGUMENT)
      return fail(status_text(s, finder_) + ", want BGRID_ERROR_INVALID_ARGUMENT");
    if (std::strlen(bgrid_last_error(finder_)) == 0) return fail("no message");
    if (std::string w = out.untouched(); !w.empty()) return fail(w);
  }

  Rng rng_;
  Stats& stats_;
  int dim_ = 1, skf_ = 1;
  PointCase pc_;
  PairListData want_;
  bool null_input_ = false;
  bool verbose_ = false;
  int requested_[4][3] = {};  // per dim: the divisions last set (all 0: automatic)
  bgrid_finder* finder_ = nullptr;
  std::string failure_, step_;
};

std::string reproducer(const Options& o, std::int64_t index) {
  std::string s = format("%s --seed %llu --case %lld", o.program.c_str(),
                         static_cast<unsigned long long>(o.seed), static_cast<long long>(index));
  if (o.dim != 0) s += format(" --dim %d", o.dim);
  if (o.large) s += " --large";
  return s;
}

void usage(const char* program) {
  std::fprintf(stderr,
               "usage: %s [--seed K] [--cases N | --seconds S | --case C] [--first C] [--dim D]\n"
               "          [--large] [--keep-going] [--verbose]\n"
               "  --seed K      the seed of every case (default 1)\n"
               "  --cases N     run the cases first..first+N-1 (default 200)\n"
               "  --seconds S   run cases from first on until S seconds have passed\n"
               "  --case C      run case C only (the reproducer of a failure)\n"
               "  --first C     the first case index (default 0)\n"
               "  --dim D       every case in dimension D (1, 2 or 3) instead of a drawn one\n"
               "  --large       every case with tens of thousands of particles\n"
               "  --keep-going  report every failing case, not only the first\n"
               "  --verbose     print every case\n",
               program);
}

bool parse(int argc, char** argv, Options& o) {
  o.program = argv[0];
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const bool has_value = a + 1 < argc;
    char* end = nullptr;
    if (arg == "--keep-going") {
      o.keep_going = true;
    } else if (arg == "--large") {
      o.large = true;
    } else if (arg == "--verbose") {
      o.verbose = true;
    } else if (!has_value) {
      return false;
    } else if (arg == "--seed") {
      o.seed = std::strtoull(argv[++a], &end, 10);
    } else if (arg == "--cases") {
      o.cases = std::strtoll(argv[++a], &end, 10);
    } else if (arg == "--case") {
      o.first = std::strtoll(argv[++a], &end, 10);
      o.cases = 1;
    } else if (arg == "--first") {
      o.first = std::strtoll(argv[++a], &end, 10);
    } else if (arg == "--seconds") {
      o.seconds = std::strtod(argv[++a], &end);
    } else if (arg == "--dim") {
      o.dim = static_cast<int>(std::strtol(argv[++a], &end, 10));
      if (o.dim < 1 || o.dim > 3) return false;
    } else {
      return false;
    }
    if (end != nullptr && *end != '\0') return false;
  }
  if (o.cases < 0 && o.seconds <= 0.0) o.cases = 200;
  return o.cases != 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    usage(argv[0]);
    return 2;
  }
  Stats stats;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (std::int64_t index = o.first;; ++index) {
    if (o.cases >= 0 && index >= o.first + o.cases) break;
    if (o.cases < 0 && elapsed() >= o.seconds) break;
    const double case_start = elapsed();
    CaseRun run(o, index, stats);
    run.run();
    if (o.verbose)
      std::printf("case %lld (%.3f s): %s\n", static_cast<long long>(index), elapsed() - case_start,
                  run.describe().c_str());
    ++stats.cases;
    if (!run.failure().empty()) {
      ++stats.failures;
      std::printf("FAILED: %s\n  case %lld: %s\n  at %s\n  first difference: %s\n",
                  reproducer(o, index).c_str(), static_cast<long long>(index),
                  run.describe().c_str(), run.step().c_str(), run.failure().c_str());
      std::fflush(stdout);
      if (!o.keep_going) break;
    }
  }
  std::printf(
      "seed %llu: %lld cases from %lld (%lld calls, %lld pairs compared, largest n %lld, %lld "
      "cases of n >= 20000; error paths: %lld non-finite x, %lld bad h, %lld short capacity, "
      "%lld invalid arguments) in %.1f s: %lld failed\n",
      static_cast<unsigned long long>(o.seed), static_cast<long long>(stats.cases),
      static_cast<long long>(o.first), static_cast<long long>(stats.calls),
      static_cast<long long>(stats.pairs), static_cast<long long>(stats.largest_n),
      static_cast<long long>(stats.large_cases), static_cast<long long>(stats.nonfinite),
      static_cast<long long>(stats.bad_h), static_cast<long long>(stats.short_capacity),
      static_cast<long long>(stats.invalid), elapsed(), static_cast<long long>(stats.failures));
  return stats.failures == 0 ? 0 : 1;
}
