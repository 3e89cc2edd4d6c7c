// SPDX-License-Identifier: Apache-2.0
// The float inputs of the numerical-stability tests: the special classes by name, the sampled
// subset of all 2^32 patterns, and the ways one pattern becomes a pixel.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace radiance::numeric {

inline float float_from_bits(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

inline uint32_t bits_from_float(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

struct NamedPattern {
    std::string name;
    uint32_t bits;
};

// Zeros, denormals, Inf, quiet and signalling NaNs with payloads, every power of two with its
// neighbours one ulp either side, the floats around 1e-32 and around 2^127, FLT_MAX; each also
// with the sign bit set.
std::vector<NamedPattern> special_patterns();

// Every `stride`-th bit pattern from 0 through 0xffffffff, the last one included.
std::vector<uint32_t> sampled_patterns(uint32_t stride);

// Pixels made from one value: all channels equal (a grey pixel), or the value in channel `slot`
// with the other channels taken from `others` (cycled).
void grey_pixel(float value, int channels, float* out);
void channel_pixel(float value, int slot, const std::vector<float>& others, int channels,
                   float* out);

// Companion values for channel_pixel: ordinary, tiny and huge neighbours.
const std::vector<std::vector<float>>& companion_sets();

}  // namespace radiance::numeric
