// SPDX-License-Identifier: Apache-2.0
#include "rgbe_reference.hpp"

#include <cmath>

namespace radiance::test {
namespace {

long double usable(float x) {
    if (std::isnan(x) || std::signbit(x) || x == 0) return 0;
    return x;
}

}  // namespace

void reference_encode(const float* in, int channels, uint8_t* out) {
    long double max = 0;
    for (int i = 0; i < channels; ++i) max = std::fmax(max, usable(in[i]));
    std::memset(out, 0, static_cast<size_t>(channels) + 1);
    if (static_cast<double>(max) <= 1e-32) return;  // Radiance's black threshold, in double
    int e = 127;  // from 2^127 (and +Inf) on: the largest exponent, mantissas saturated
    if (max < std::ldexp(1.0L, 127)) std::frexp(max, &e);  // max = f * 2^e, f in [0.5, 1)
    for (int i = 0; i < channels; ++i) {
        const long double v = usable(in[i]);
        const long double m = std::isinf(v) ? 255 : std::floor(std::ldexp(v, 8 - e));
        out[i] = static_cast<uint8_t>(m > 255 ? 255 : m);
    }
    out[channels] = static_cast<uint8_t>(e + 128);
}

float reference_decode(uint8_t mantissa, uint8_t exponent, bool with_offset) {
    if (exponent == 0) return 0;
    const long double m = mantissa + (with_offset ? 0.5L : 0.0L);
    return static_cast<float>(std::ldexp(m, exponent - 136));  // exact: 9 significant bits
}

}  // namespace radiance::test
