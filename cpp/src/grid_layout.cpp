// Divisions: the automatic choice, the caps, and coarsening.
#include "grid_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bgrid::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A cell is never narrower than reach / kMinCellsPerReach[dim-1]: this bounds the number of cells
// a particle is registered in by (2k + 1)^dim (33, 81, 125), hence memory by O(n).
constexpr double kMinCellsPerReach[3] = {16.0, 4.0, 2.0};

std::int64_t max_axis_cells(std::int64_t n) {
  return 8 * n + 4096;
}

int clamp_divisions(double v, std::int64_t cap) {
  if (!(v >= 1.0)) return 1;
  const double c =
      static_cast<double>(std::min<std::int64_t>(cap, std::numeric_limits<int>::max()));
  return static_cast<int>(std::min(v, c));
}

void set_inverse_widths(int dim, const Bounds& b, GridLayout& layout) {
  for (int d = 0; d < dim; ++d) {
    const double extent = b.hi[d] - b.lo[d];
    layout.lo[d] = b.lo[d];
    layout.inv[d] = layout.n[d] > 1 ? layout.n[d] / extent : 0.0;
  }
}

}  // namespace

double conservative_reach(double radius, double max_abs) {
  // Beyond DBL_MAX/2 the sum could overflow (a trap under -ffpe-trap): +Inf means the same here,
  // since plan_layout clamps the reach to the extent.
  if (!(radius <= 0x1p1022) || !(max_abs <= 0x1p1022)) return kInf;
  constexpr double kRel = 0x1p-40, kAbs = 0x1p-520;
  return radius * (1.0 + kRel) + max_abs * kRel + kAbs;
}

double support_radius(double scale, double h) {
  return h <= std::numeric_limits<double>::max() / scale ? scale * h : kInf;
}

std::int64_t max_cells(std::int64_t n) {
  return std::min<std::int64_t>(4 * n + 65536, std::numeric_limits<std::int32_t>::max());
}

GridLayout plan_layout(int dim, std::int64_t n, const Bounds& bounds, double radius,
                       const int* requested) {
  GridLayout layout;
  const double reach = conservative_reach(radius, bounds.max_abs);
  const double cap = static_cast<double>(max_axis_cells(n));
  double widest = 0.0;
  for (int d = 0; d < dim; ++d) {
    const double extent = bounds.hi[d] - bounds.lo[d];
    widest = std::max(widest, extent);
    double want;
    if (requested != nullptr) {
      want = requested[d];
    } else {
      // Automatic: cells one support radius wide, which balances the registrations per
      // particle ((1 + 2R/c)^dim) against the candidates per particle (the density times
      // (c + 2R)^dim / 2) in every dimension of the benchmark's division sweeps. extent / R
      // without overflowing (a wide box and a tiny h), capped.
      want = extent < radius * cap || radius >= 1.0 ? extent / radius : cap;
    }
    // Cap: cells at least reach/k wide (a NaN or infinite ratio gives one cell).
    const double by_width = std::floor(extent * kMinCellsPerReach[dim - 1] / reach);
    if (!(extent > 0.0) || !(extent < kInf)) want = 1.0;
    want = std::min(want, by_width);
    layout.n[d] = clamp_divisions(want, max_axis_cells(n));
  }
  // A reach beyond the widest extent reaches every cell of every axis, as the extent itself
  // does; the clamp keeps x -/+ reach finite (no overflow, and no 0 * Inf in the cell index).
  layout.reach = std::min(reach, widest);
  set_inverse_widths(dim, bounds, layout);
  return layout;
}

void choose_axis_order(int dim, const double* x, std::int64_t n, GridLayout& layout) {
  constexpr std::int64_t kSamples = 4096;
  std::array<std::int64_t, 3> changes{0, 0, 0};
  if (n >= 2) {
    const std::int64_t samples = std::min<std::int64_t>(kSamples, n - 1);
    for (std::int64_t s = 0; s < samples; ++s) {
      const std::int64_t j = s * (n - 1) / samples;
      for (int d = 0; d < dim; ++d) {
        const double last = layout.n[d] - 1;
        changes[d] += cell_of(x[j * dim + d], layout.lo[d], layout.inv[d], last) !=
                      cell_of(x[(j + 1) * dim + d], layout.lo[d], layout.inv[d], last);
      }
    }
  }
  // A stable insertion sort (std::stable_sort may allocate).
  layout.order = {0, 1, 2};
  for (int a = 1; a < dim; ++a)
    for (int b = a; b > 0 && changes[layout.order[b]] > changes[layout.order[b - 1]]; --b)
      std::swap(layout.order[b], layout.order[b - 1]);
}

void coarsen_layout(int dim, const Bounds& bounds, double cells, std::int64_t max_cells,
                    GridLayout& layout) {
  // Aim a little below the limit, since dropping empty rows makes the outcome approximate. The
  // factor is at most 0.9, so every axis of more than one division loses at least one, and a
  // refused layout always has one: a grid of one division per axis has 2^dim cells and reaches
  // no cell beyond its own. The caller's retry loop therefore ends.
  double factor = 0.5;
  if (cells > 0.0) factor = std::min(0.9, 0.9 * std::pow(max_cells / cells, 1.0 / dim));
  for (int d = 0; d < dim; ++d) {
    const int before = layout.n[d];
    layout.n[d] = clamp_divisions(std::floor(before * factor), before);
  }
  set_inverse_widths(dim, bounds, layout);
}

}  // namespace bgrid::detail
