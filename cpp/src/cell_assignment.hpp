// Pass 1 of the grid: the inner cell of each particle and the cells it reaches on either side
// of it, four particles at a time with vector extensions (dispatched like the search).
#ifndef BGRID_SRC_CELL_ASSIGNMENT_HPP
#define BGRID_SRC_CELL_ASSIGNMENT_HPP

#include <array>
#include <cstdint>

#include "grid_layout.hpp"
#include "simd_isa.hpp"
#include "simd_vectors.hpp"

namespace bgrid::detail {

/// The cell geometry of one build, per axis position a (a = 0 is the fastest-varying index).
struct AxisCells {
  std::array<int, 3> axis{0, 1, 2};  // the coordinate at position a
  std::array<double, 3> lo{}, inv{}, last{};
  std::array<std::int64_t, 3> stride{1, 1, 1};
  double reach = 0.0;
  bool compressed = false;  // store cell coordinates instead of a cell number and corners
};

template <int Dim>
inline void add_corners(std::int64_t* diff, std::int64_t base, const std::uint8_t* sp,
                        const std::array<std::int64_t, 3>& stride);

/**
 * Cells of particles [b, e): inner[j] and the corners of its reach box in diff (or, for a
 * compressed grid, its cell coordinates), and its reach span[2a], span[2a+1] below and above.
 * Returns the number of registrations; ORs the spans into `wide` (more than 255 does not fit).
 * The vector lanes compute exactly what cell_of() computes.
 */
template <int Dim>
inline std::int64_t assign_cells(const double* x, std::int64_t b, std::int64_t e,
                                 const AxisCells& geometry, std::int32_t* inner, std::uint8_t* span,
                                 std::int32_t* coord, std::int64_t* diff, int& wide) {
  // A local copy: the span bytes written below may alias the caller's struct, which would make
  // the compiler reload every member after every byte store.
  const AxisCells c = geometry;
  std::int64_t regs = 0;
  int wide_all = 0;
  std::int64_t j = b;
  VecI wide_v{};
  for (; j + kLanes <= e; j += kLanes) {
    VecI lin{}, reached = VecI{} + 1, below[Dim], above[Dim], k[Dim];
    for (int a = 0; a < Dim; ++a) {
      const int d = c.axis[a];
      VecD v;
      for (int l = 0; l < kLanes; ++l) v[l] = x[(j + l) * Dim + d];
      VecD t = (v - c.lo[a]) * c.inv[a];
      t = t > 0.0 ? t : VecD{};
      t = t < c.last[a] ? t : VecD{} + c.last[a];
      VecD tl = ((v - c.reach) - c.lo[a]) * c.inv[a];
      tl = tl > 0.0 ? tl : VecD{};
      tl = tl < c.last[a] ? tl : VecD{} + c.last[a];
      VecD tu = ((v + c.reach) - c.lo[a]) * c.inv[a];
      tu = tu > 0.0 ? tu : VecD{};
      tu = tu < c.last[a] ? tu : VecD{} + c.last[a];
      k[a] = __builtin_convertvector(t, VecI);
      const VecI kl = __builtin_convertvector(tl, VecI);
      const VecI ku = __builtin_convertvector(tu, VecI);
      below[a] = k[a] - kl;
      above[a] = ku - k[a];
      wide_v |= below[a] | above[a];
      reached *= ku - kl + 1;
      lin += k[a] * static_cast<std::int32_t>(c.stride[a]);
    }
    for (int l = 0; l < kLanes; ++l) {
      const std::int64_t jl = j + l;
      std::uint8_t* sp = span + jl * 2 * Dim;
      for (int a = 0; a < Dim; ++a) {
        sp[2 * a] = static_cast<std::uint8_t>(below[a][l]);
        sp[2 * a + 1] = static_cast<std::uint8_t>(above[a][l]);
      }
      regs += reached[l];
      if (c.compressed) {
        for (int a = 0; a < Dim; ++a) coord[jl * Dim + a] = k[a][l];
      } else {
        inner[jl] = lin[l];
        add_corners<Dim>(diff, lin[l], sp, c.stride);
      }
    }
  }
  for (int l = 0; l < kLanes; ++l) wide_all |= wide_v[l];
  for (; j < e; ++j) {
    std::int64_t lin = 0, reached = 1;
    std::uint8_t* sp = span + j * 2 * Dim;
    for (int a = 0; a < Dim; ++a) {
      const double v = x[j * Dim + c.axis[a]];
      const int k = cell_of(v, c.lo[a], c.inv[a], c.last[a]);
      const int kl = cell_of(v - c.reach, c.lo[a], c.inv[a], c.last[a]);
      const int ku = cell_of(v + c.reach, c.lo[a], c.inv[a], c.last[a]);
      wide_all |= (k - kl) | (ku - k);
      sp[2 * a] = static_cast<std::uint8_t>(k - kl);
      sp[2 * a + 1] = static_cast<std::uint8_t>(ku - k);
      reached *= ku - kl + 1;
      if (c.compressed) {
        coord[j * Dim + a] = k;
      } else {
        lin += k * c.stride[a];
      }
    }
    regs += reached;
    if (!c.compressed) {
      inner[j] = static_cast<std::int32_t>(lin);
      add_corners<Dim>(diff, lin, sp, c.stride);
    }
  }
  wide |= wide_all;
  return regs;
}

/// Adds the particle's reach box to a difference array over the bordered grid: +-1 at its
/// 2^Dim corners, so that prefix sums along every axis count the registrations per cell.
template <int Dim>
inline void add_corners(std::int64_t* diff, std::int64_t base, const std::uint8_t* sp,
                        const std::array<std::int64_t, 3>& stride) {
  const std::int64_t l0 = -static_cast<std::int64_t>(sp[0]), u0 = sp[1] + 1;
  if constexpr (Dim == 1) {
    ++diff[base + l0];
    --diff[base + u0];
  } else {
    const std::int64_t l1 = -sp[2] * stride[1], u1 = (sp[3] + 1) * stride[1];
    if constexpr (Dim == 2) {
      ++diff[base + l0 + l1];
      --diff[base + u0 + l1];
      --diff[base + l0 + u1];
      ++diff[base + u0 + u1];
    } else {
      const std::int64_t l2 = -sp[4] * stride[2], u2 = (sp[5] + 1) * stride[2];
      ++diff[base + l0 + l1 + l2];
      --diff[base + u0 + l1 + l2];
      --diff[base + l0 + u1 + l2];
      ++diff[base + u0 + u1 + l2];
      --diff[base + l0 + l1 + u2];
      ++diff[base + u0 + l1 + u2];
      ++diff[base + l0 + u1 + u2];
      --diff[base + u0 + u1 + u2];
    }
  }
}

template <int Dim>
BGRID_FLATTEN std::int64_t assign_cells_generic(const double* x, std::int64_t b, std::int64_t e,
                                                const AxisCells& c, std::int32_t* inner,
                                                std::uint8_t* span, std::int32_t* coord,
                                                std::int64_t* diff, int& wide) {
  return assign_cells<Dim>(x, b, e, c, inner, span, coord, diff, wide);
}
#if BGRID_X86_SIMD
template <int Dim>
BGRID_FLATTEN BGRID_TARGET_AVX2 std::int64_t assign_cells_avx2(
    const double* x, std::int64_t b, std::int64_t e, const AxisCells& c, std::int32_t* inner,
    std::uint8_t* span, std::int32_t* coord, std::int64_t* diff, int& wide) {
  return assign_cells<Dim>(x, b, e, c, inner, span, coord, diff, wide);
}
#endif

/// assign_cells with the instruction set `isa`.
template <int Dim>
std::int64_t assign_cells(Isa isa, const double* x, std::int64_t b, std::int64_t e,
                          const AxisCells& c, std::int32_t* inner, std::uint8_t* span,
                          std::int32_t* coord, std::int64_t* diff, int& wide) {
#if BGRID_X86_SIMD
  if (isa != Isa::kGeneric)
    return assign_cells_avx2<Dim>(x, b, e, c, inner, span, coord, diff, wide);
#endif
  (void)isa;
  return assign_cells_generic<Dim>(x, b, e, c, inner, span, coord, diff, wide);
}

}  // namespace bgrid::detail

#endif  // BGRID_SRC_CELL_ASSIGNMENT_HPP
