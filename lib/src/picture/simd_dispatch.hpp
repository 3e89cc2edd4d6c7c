// SPDX-License-Identifier: Apache-2.0
// Internal: the run-time choice between AVX2 code and the portable code.
//
// RADIANCE_SIMD_CLONES has the compiler build a function twice (AVX2 and baseline) and pick one
// at load time; kernels written with AVX2 intrinsics are marked RADIANCE_AVX2 and called only when
// cpu_has_avx2(). Both exist only where the clones do: sanitizer builds therefore test the
// portable code, the others the AVX2 code.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(RADIANCE_NO_TARGET_CLONES)
#include <immintrin.h>
#define RADIANCE_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#define RADIANCE_AVX2_KERNELS 1
// BMI1 (tzcnt) comes with every AVX2 processor; the kernels may use it too.
#define RADIANCE_AVX2 __attribute__((target("avx2,bmi")))

namespace radiance {
inline bool cpu_has_avx2() {
    static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi");
    return has;
}
}  // namespace radiance
#else
#define RADIANCE_SIMD_CLONES
#define RADIANCE_AVX2_KERNELS 0
#endif
