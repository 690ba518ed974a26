// The vector types of the explicit-SIMD code (GCC/Clang vector extensions): the kernel batches,
// the input scans and the cell assignment.
#ifndef BGRID_SRC_SIMD_VECTORS_HPP
#define BGRID_SRC_SIMD_VECTORS_HPP

#include <cstdint>

namespace bgrid::detail {

/// Vectors of L doubles, and of L 64-bit masks (all bits set where true).
template <int L>
struct Lanes {
  typedef double D __attribute__((vector_size(L * sizeof(double))));
  typedef std::int64_t M __attribute__((vector_size(L * sizeof(double))));
};

/// The four-lane vectors of the input scans and the cell assignment (one AVX2 register of
/// doubles), and four 32-bit cell indices.
constexpr int kLanes = 4;
typedef Lanes<kLanes>::D VecD;
typedef Lanes<kLanes>::M VecM;
typedef std::int32_t VecI __attribute__((vector_size(kLanes * sizeof(std::int32_t))));

// Vectors are passed by reference only: by value they would change the ABI between the
// instruction sets the functions are compiled for (everything here is inlined anyway).

}  // namespace bgrid::detail

#endif  // BGRID_SRC_SIMD_VECTORS_HPP
