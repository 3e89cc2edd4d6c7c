// SPDX-License-Identifier: Apache-2.0
// The tests' one reference for Radiance's shared-exponent pixels (format spec A.5), for every C++
// test that needs expected pixel bytes or values: written from the spec alone, it includes nothing
// of the library and shares none of its methods.
//
// It does not look at float bits at all: it classifies with <cmath>, finds the exponent with frexp
// and scales with ldexp/floor in x86-64's 80-bit long double. That is exact, not an approximation:
// a float has a 24-bit significand and a binary exponent in [-149, 127], the scale factor 2^(8-e)
// has e in [-105, 128], so every product v * 2^(8-e) is a 24-bit significand times a power of two
// well inside long double's 64-bit significand and [-16382, 16383] exponent range; ldexp and floor
// of such values are exact. The library computes otherwise (shifts of the float's bits, tables
// of scale factors), so the two agree only where both are right.
// A static_assert refuses a platform whose long double is narrower.
//
// Encode: NaN, negatives and -0 count as 0; the largest component d, all bytes zero if
// d <= 1e-32 (Radiance's black threshold, compared in double); d = f * 2^e with f in [0.5, 1);
// mantissa_i = floor(c_i * 2^(8-e)), exponent byte e + 128. From d >= 2^127 (or +Inf) on, the
// exponent byte is 255 and mantissas saturate at 255: the project's definition (pixel_codec.hpp)
// where Radiance's byte would wrap to black.
// Decode: exponent byte 0 is black; otherwise (m + 0.5) * 2^(E-136), or m * 2^(E-136) without
// the offset, exact (nine significant bits) and rounded once to float.
#pragma once

#include <cfloat>
#include <cstdint>
#include <cstring>

namespace radiance::test {

static_assert(LDBL_MANT_DIG >= 64 && LDBL_MAX_EXP >= 16384,
              "the exact RGBE reference needs an 80-bit (or wider) long double");

// The bytes (channels mantissas, then the exponent) that encoding `in` must give.
void reference_encode(const float* in, int channels, uint8_t* out);
// The value a mantissa and exponent byte must decode to.
float reference_decode(uint8_t mantissa, uint8_t exponent, bool with_offset = true);

// A float's bits and back, for tests that build inputs or compare results bit for bit.
inline uint32_t float_bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

inline float bits_float(uint32_t u) {
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

}  // namespace radiance::test
