// The instruction sets the hot loop is compiled for, and the choice among them at run time.
//
// The search is compiled three times from the same templates: for the baseline (SSE2 on x86-64,
// whatever the compiler targets elsewhere), for AVX2 and for AVX-512, through per-function
// target attributes, and the best one the CPU supports is used. Every variant performs the same
// IEEE operations in the same order (no FMA: the library is built with -ffp-contract=off), so the
// output does not depend on the choice; the tests run every variant the machine supports.
#ifndef BGRID_SRC_SIMD_ISA_HPP
#define BGRID_SRC_SIMD_ISA_HPP

#if defined(__x86_64__) && defined(__GNUC__)
#define BGRID_X86_SIMD 1
#define BGRID_TARGET_AVX2 __attribute__((target("avx2")))
#define BGRID_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq")))
#else
#define BGRID_X86_SIMD 0
#endif

#if defined(__GNUC__)
#define BGRID_FLATTEN __attribute__((flatten))
#else
#define BGRID_FLATTEN
#endif

namespace bgrid::detail {

enum class Isa : int { kGeneric = 0, kAvx2 = 1, kAvx512 = 2 };

/// The best instruction set this CPU (and OS) supports among those compiled in.
Isa detected_isa();

/// The instruction set the finder uses: detected_isa(), unless a test forced another.
Isa active_isa();

/// Forces the instruction set (tests only). A value the CPU does not support, or a negative one,
/// restores the automatic choice.
void force_isa(int isa);

}  // namespace bgrid::detail

#endif  // BGRID_SRC_SIMD_ISA_HPP
