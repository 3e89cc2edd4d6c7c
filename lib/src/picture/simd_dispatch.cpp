// SPDX-License-Identifier: Apache-2.0
#include "simd_dispatch.hpp"

#include <algorithm>

namespace radiance {
namespace {

int best_level() {
#if RADIANCE_AVX2_KERNELS
    __builtin_cpu_init();  // the initialiser below may run before libgcc's own
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi"))
        return static_cast<int>(SimdLevel::Avx2);
#endif
    return static_cast<int>(RADIANCE_SSE2_KERNELS ? SimdLevel::Sse2 : SimdLevel::Portable);
}

}  // namespace

// Initialised before main (a dynamic initialiser), so every caller sees the processor's level;
// the library starts no threads of its own before that. A static initialiser elsewhere that runs
// first finds the zero every static starts as: the portable level, the same bytes, only slower.
std::atomic<int> detail::simd_allowed{best_level()};

SimdLevel simd_best() { return static_cast<SimdLevel>(best_level()); }

SimdLevel set_simd_limit(SimdLevel limit) {
    const int allowed = std::min(static_cast<int>(limit), best_level());
    return static_cast<SimdLevel>(detail::simd_allowed.exchange(allowed));
}

}  // namespace radiance
