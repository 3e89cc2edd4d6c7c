// SPDX-License-Identifier: Apache-2.0
// Internal: the choice between the vector kernels (SSE2, AVX2) and the portable code.
//
// RADIANCE_SIMD_CLONES has the compiler build a function twice (AVX2 and baseline) and pick one
// at load time; kernels written with AVX2 intrinsics are marked RADIANCE_AVX2 and called only when
// use_avx2(), SSE2 ones (x86-64's baseline) only when use_sse2(). AVX2 kernels exist only where
// the clones do: sanitizer builds therefore test the SSE2 and portable code, the others all three.
// Elsewhere (aarch64) only the portable code is built, and every kernel must give its bytes:
// set_simd_limit lowers what a process uses, so the tests compare the kernels with it on x86.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#define RADIANCE_SSE2_KERNELS 1
#else
#define RADIANCE_SSE2_KERNELS 0
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(RADIANCE_NO_TARGET_CLONES)
#include <immintrin.h>
#define RADIANCE_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#define RADIANCE_AVX2_KERNELS 1
// BMI1 (tzcnt) comes with every AVX2 processor; the kernels may use it too.
#define RADIANCE_AVX2 __attribute__((target("avx2,bmi")))
#else
#define RADIANCE_SIMD_CLONES
#define RADIANCE_AVX2_KERNELS 0
#endif

#include <atomic>

namespace radiance {

// The kernels' instruction sets, each a superset of the one before.
enum class SimdLevel { Portable = 0, Sse2 = 1, Avx2 = 2 };

// The most this build and this processor have.
SimdLevel simd_best();

// The most the kernels may use, simd_best() unless lowered; returns the limit before. For the
// tests: a change while a read or write runs makes its bytes no different, only its speed.
SimdLevel set_simd_limit(SimdLevel limit);

namespace detail {
extern std::atomic<int> simd_allowed;  // min(limit, simd_best())
}

inline bool simd_allows(SimdLevel level) {
    return detail::simd_allowed.load(std::memory_order_relaxed) >= static_cast<int>(level);
}
inline bool use_sse2() { return RADIANCE_SSE2_KERNELS && simd_allows(SimdLevel::Sse2); }
inline bool use_avx2() { return RADIANCE_AVX2_KERNELS && simd_allows(SimdLevel::Avx2); }

}  // namespace radiance
