// The Liu kernels for groups of pairs, L at a time with explicit SIMD (GCC/Clang vector
// extensions), bit-identical to LiuKernel::evaluate for every pair: L = 4 (one AVX2 register) in
// the baseline and AVX2 searches, L = 8 (one AVX-512 register) in the AVX-512 search.
//
// Every lane performs exactly the operations of the scalar code in kernel.hpp, in the same
// order; vector division and square root are correctly rounded like their scalar forms, and the
// library is built with -ffp-contract=off, so nothing is fused. Branches become selects between
// operands, so that each lane performs only operations of its own branch of the Fortran (see
// LiuKernel::gradient): no lane raises a floating-point exception the legacy code would not.
#ifndef BGRID_SRC_KERNEL_BATCH_HPP
#define BGRID_SRC_KERNEL_BATCH_HPP

#include <cmath>
#include <cstdint>
#include <cstring>

#include "bgrid/kernel.hpp"
#include "simd_isa.hpp"
#include "simd_vectors.hpp"

namespace bgrid::detail {

// Vectors are passed by reference only (see simd_vectors.hpp).

// The kernel templates, for the baseline and AVX2 searches (L = 4).
#include "kernel_lanes.inc"

#if BGRID_X86_SIMD
// The same templates compiled for AVX-512 (L = 8), in their own namespace. They must carry the
// target themselves: GCC lowers the vector operations of a function for that function's own
// instruction set before inlining it, so templates without it, inlined into the AVX-512 search,
// had their 8-lane masks turned into scalar code.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq")
namespace avx512 {
#include "kernel_lanes.inc"
}  // namespace avx512
#pragma GCC pop_options
#endif

}  // namespace bgrid::detail

#undef SELECT
#undef BGRID_SHUFFLE

#endif  // BGRID_SRC_KERNEL_BATCH_HPP
