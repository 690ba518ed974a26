// Run-time choice of the instruction set of the hot loop.
#include "simd_isa.hpp"

#include <atomic>

namespace bgrid::detail {
namespace {

std::atomic<int> g_forced{-1};

Isa probe() {
#if BGRID_X86_SIMD
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512dq"))
    return Isa::kAvx512;
  if (__builtin_cpu_supports("avx2")) return Isa::kAvx2;
#endif
  return Isa::kGeneric;
}

}  // namespace

Isa detected_isa() {
  static const Isa isa = probe();
  return isa;
}

Isa active_isa() {
  const int forced = g_forced.load(std::memory_order_relaxed);
  return forced >= 0 ? static_cast<Isa>(forced) : detected_isa();
}

void force_isa(int isa) {
  const bool supported = isa >= 0 && isa <= static_cast<int>(detected_isa());
  g_forced.store(supported ? isa : -1, std::memory_order_relaxed);
}

}  // namespace bgrid::detail
