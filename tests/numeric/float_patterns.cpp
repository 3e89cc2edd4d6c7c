// SPDX-License-Identifier: Apache-2.0
#include "float_patterns.hpp"

#include <cfloat>
#include <cmath>

namespace radiance::numeric {

std::vector<NamedPattern> special_patterns() {
    std::vector<NamedPattern> p = {
        {"+0", 0x00000000u},
        {"smallest denormal", 0x00000001u},
        {"a denormal", 0x00123456u},
        {"largest denormal", 0x007fffffu},
        {"FLT_MIN", 0x00800000u},
        {"FLT_MAX", 0x7f7fffffu},
        {"+Inf", 0x7f800000u},
        {"quiet NaN", 0x7fc00000u},
        {"quiet NaN, payload 1", 0x7fc00001u},
        {"quiet NaN, payload all ones", 0x7fffffffu},
        {"signalling NaN, payload 1", 0x7f800001u},
        {"signalling NaN, payload 0x200000", 0x7fa00000u},
        {"signalling NaN, payload 0x3fffff", 0x7fbfffffu},
        {"1.0", 0x3f800000u},
        {"one ulp below 1.0", 0x3f7fffffu},
    };
    // Powers of two from 2^-149 to 2^127, with the floats one ulp below and above.
    for (int k = -149; k <= 127; ++k) {
        const float two_k = std::ldexp(1.0f, k);
        const uint32_t b = bits_from_float(two_k);
        p.push_back({"2^" + std::to_string(k), b});
        p.push_back({"one ulp below 2^" + std::to_string(k), b - 1});
        p.push_back({"one ulp above 2^" + std::to_string(k), b + 1});
    }
    // The black threshold: eight floats either side of 1e-32.
    const uint32_t near_threshold = bits_from_float(1e-32f);
    for (int d = -8; d <= 8; ++d)
        p.push_back(
            {"1e-32f " + std::to_string(d) + " ulp", near_threshold + static_cast<uint32_t>(d)});
    // Around 2^127, where Radiance's exponent byte would wrap to 0.
    const uint32_t two127 = bits_from_float(std::ldexp(1.0f, 127));
    for (int d = -4; d <= 4; ++d)
        p.push_back({"2^127 " + std::to_string(d) + " ulp", two127 + static_cast<uint32_t>(d)});
    const size_t positive = p.size();
    for (size_t i = 0; i < positive; ++i)
        p.push_back({"-(" + p[i].name + ")", p[i].bits ^ 0x80000000u});
    return p;
}

std::vector<uint32_t> sampled_patterns(uint32_t stride) {
    std::vector<uint32_t> out;
    for (uint64_t u = 0; u <= 0xffffffffull; u += stride) out.push_back(static_cast<uint32_t>(u));
    if (out.back() != 0xffffffffu) out.push_back(0xffffffffu);
    return out;
}

void grey_pixel(float value, int channels, float* out) {
    for (int i = 0; i < channels; ++i) out[i] = value;
}

void channel_pixel(float value, int slot, const std::vector<float>& others, int channels,
                   float* out) {
    size_t k = 0;
    for (int i = 0; i < channels; ++i) out[i] = i == slot ? value : others[k++ % others.size()];
}

const std::vector<std::vector<float>>& companion_sets() {
    static const std::vector<std::vector<float>> sets = {
        {1.0f, 0.25f},     // an ordinary colour
        {1e-30f, 3e-38f},  // tiny neighbours: the value usually dominates
        {1e30f, 1.5e38f},  // huge neighbours: the value usually vanishes
        {-1.0f, 0.0f},     // a negative neighbour and a zero
    };
    return sets;
}

}  // namespace radiance::numeric
