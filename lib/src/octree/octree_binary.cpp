// SPDX-License-Identifier: Apache-2.0
#include "octree_binary.hpp"

#include <cmath>

namespace radiance {

namespace {
constexpr double kMantissaScale = 2147483647.0;  // 0x7fffffff
}

void encode_octree_int(int64_t value, int size, uint8_t* out) {
    const auto bits = static_cast<uint64_t>(value);
    for (int i = 0; i < size; ++i) out[i] = static_cast<uint8_t>(bits >> (8 * (size - 1 - i)));
}

bool octree_int_fits(int64_t value, int size) {
    if (size >= 8) return true;
    const int64_t limit = int64_t(1) << (8 * size - 1);
    return value >= -limit && value < limit;
}

double decode_octree_real(const uint8_t bytes[kOctreeRealBytes]) {
    const int64_t mantissa = decode_octree_int(bytes, 4);
    if (mantissa == 0) return 0.0;
    // Radiance multiplies by the reciprocal rather than dividing; the two differ in the last bit
    // for some mantissas, so do exactly what it does.
    const double scaled =
        (static_cast<double>(mantissa) + (mantissa > 0 ? 0.5 : -0.5)) * (1.0 / kMantissaScale);
    return std::ldexp(scaled, static_cast<int>(decode_octree_int(bytes + 4, 1)));
}

bool encode_octree_real(double value, uint8_t out[kOctreeRealBytes]) {
    if (!std::isfinite(value)) return false;
    int exponent = 0;
    // The conversion truncates toward zero, as C's double-to-long conversion does.
    auto mantissa = static_cast<int64_t>(std::frexp(value, &exponent) * kMantissaScale);
    if (exponent > 127) {
        mantissa = mantissa > 0 ? 0x7fffffff : -0x7fffffff;
        exponent = 127;
    } else if (exponent < -128) {
        mantissa = 0;
        exponent = 0;
    }
    encode_octree_int(mantissa, 4, out);
    encode_octree_int(exponent, 1, out + 4);
    return true;
}

}  // namespace radiance
