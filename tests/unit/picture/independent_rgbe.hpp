// SPDX-License-Identifier: Apache-2.0
// An independent statement of Radiance's shared-exponent arithmetic (spec A.5), written from the
// spec for the tests alone: slow and plain, sharing nothing with the library's code.
//
// Decode: E = 0 is black; otherwise (m + 0.5) * 2^(E-136), evaluated exactly in double and then
// rounded once to float (the spec shows Radiance's float table gives the same bits).
// Encode: from the float bits with integer shifts (no frexp): the largest component d, zero if
// d <= 1e-32; exponent e with d = f * 2^e, f in [0.5, 1); mantissa_i = trunc(c_i * 2^(8-e));
// E = e + 128. NaN, negatives and -0 count as 0; d >= 2^127 or +Inf clamps to E = 255 with
// mantissas saturated at 255 (the project's definition where Radiance wraps to black).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace radiance::test {

inline float independent_decode(uint8_t mantissa, uint8_t exponent, bool offset = true) {
    if (exponent == 0) return 0.0f;
    const double m = offset ? mantissa + 0.5 : mantissa;
    return static_cast<float>(std::ldexp(m, exponent - 136));
}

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

// A component as the encoder sees it: NaN, negatives and -0 become +0 (bits 0).
inline uint32_t usable_bits(float c) {
    const uint32_t u = float_bits(c);
    if (u & 0x80000000u) return 0;                                      // negative or -0
    if ((u & 0x7f800000u) == 0x7f800000u && (u & 0x7fffffu)) return 0;  // NaN
    return u;
}

// value = significand * 2^(power), exactly, for a non-negative finite float (or inf).
inline void split_float(uint32_t u, uint64_t* significand, int* power) {
    const int biased = static_cast<int>((u >> 23) & 0xff);
    const uint64_t frac = u & 0x7fffffu;
    if (biased == 0) {
        *significand = frac;
        *power = -149;
    } else {
        *significand = frac | 0x800000u;
        *power = biased - 150;
    }
}

// trunc(value * 2^shift) for value = significand * 2^power, capped at cap.
inline unsigned scaled_truncation(uint64_t significand, int power, int shift, unsigned cap) {
    const int p = power + shift;
    if (significand == 0) return 0;
    if (p >= 0) {
        if (p > 16) return cap;
        const uint64_t v = significand << p;
        return v > cap ? cap : static_cast<unsigned>(v);
    }
    if (-p >= 64) return 0;
    const uint64_t v = significand >> (-p);
    return v > cap ? cap : static_cast<unsigned>(v);
}

inline void independent_encode(const float* in, int channels, uint8_t* out) {
    uint32_t max_bits = 0;
    for (int i = 0; i < channels; ++i) {
        const uint32_t u = usable_bits(in[i]);
        if (u > max_bits) max_bits = u;  // non-negative floats order like their bits
    }
    const float d = bits_float(max_bits);
    if (!(static_cast<double>(d) > 1e-32)) {
        std::memset(out, 0, static_cast<size_t>(channels) + 1);
        return;
    }
    // d is normal here (1e-32 is far above the denormals): d = 1.f * 2^(biased-127)
    // = (0.5..1) * 2^(biased-126).
    int e = static_cast<int>((max_bits >> 23) & 0xff) - 126;
    if (e >= 128) e = 127;  // >= 2^127 or +Inf: clamp to the largest exponent, mantissas saturate
    for (int i = 0; i < channels; ++i) {
        const uint32_t u = usable_bits(in[i]);
        if ((u & 0x7f800000u) == 0x7f800000u) {  // +Inf
            out[i] = 255;
            continue;
        }
        uint64_t sig;
        int power;
        split_float(u, &sig, &power);
        out[i] = static_cast<uint8_t>(scaled_truncation(sig, power, 8 - e, 255));
    }
    out[channels] = static_cast<uint8_t>(e + 128);
}

}  // namespace radiance::test
