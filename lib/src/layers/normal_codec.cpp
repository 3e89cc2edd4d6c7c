// SPDX-License-Identifier: Apache-2.0
// Radiance's direction code (dircode.c): signs in bits 0-2, which axes the two stored components
// are in bits 3-4, then two 13-bit components; the largest component is left out and recomputed
// from the unit length. The arithmetic is Radiance's, in its order.
#include <cmath>
#include <cstring>

#include "direction_codes.hpp"
#include "radiance/normal_map.hpp"

namespace radiance {
namespace {

constexpr double kScale = 11584.5;  // ((1 << 13) - .5) * sqrt(2)
constexpr uint32_t kXNeg = 01, kYNeg = 02, kZNeg = 04, kFirstIsX = 010, kSecondIsZ = 020;
constexpr int kFirstShift = 5, kSecondShift = 18;
constexpr uint32_t kMask = 0x1fff;

}  // namespace

int32_t encode_direction(const Vec3& v) {
    // Radiance converts each scaled component to int; beyond this it would overflow (and NaN has
    // no integer at all), so such vectors get the "no direction" code.
    for (double c : v)
        if (!(std::fabs(c) <= 2)) return 0;
    uint32_t dc = 0;
    uint32_t cd[3];
    for (int i = 0; i < 3; i++) {
        if (v[i] < 0.) {
            cd[i] = static_cast<uint32_t>(static_cast<int>(v[i] * -kScale + .5));
            dc |= kXNeg << i;
        } else {
            cd[i] = static_cast<uint32_t>(static_cast<int>(v[i] * kScale + .5));
        }
    }
    if (!(cd[0] | cd[1] | cd[2])) return 0;
    uint32_t cm;
    if (cd[0] <= cd[1]) {
        dc |= kFirstIsX | cd[0] << kFirstShift;
        cm = cd[1];
    } else {
        dc |= cd[1] << kFirstShift;
        cm = cd[0];
    }
    // Unmasked, as in Radiance: a component that rounds to 8192 spills into the next field.
    if (cd[2] <= cm) dc |= kSecondIsZ | cd[2] << kSecondShift;
    else dc |= cm << kSecondShift;
    if (!dc) dc = kFirstIsX;  // 0 stays reserved for "no direction"
    return static_cast<int32_t>(dc);
}

Vec3 decode_direction(int32_t code) {
    // Which components receive d1, d2 and the recomputed one, by the two axis bits.
    static const int axes[4][3] = {{1, 0, 2}, {0, 1, 2}, {1, 2, 0}, {0, 2, 1}};
    // Signs are applied by multiplying, as Radiance does (a zero component becomes -0).
    static const double sign[2] = {1., -1.};
    const uint32_t dc = static_cast<uint32_t>(code);
    if (!dc) return {0., 0., 0.};
    const int ndx = ((dc & kSecondIsZ) != 0) << 1 | ((dc & kFirstIsX) != 0);
    const double d1 = (dc >> kFirstShift & kMask) * (1. / kScale);
    const double d2 = (dc >> kSecondShift & kMask) * (1. / kScale);
    const double der = std::sqrt(1. - d1 * d1 - d2 * d2);
    Vec3 v;
    v[axes[ndx][0]] = d1;
    v[axes[ndx][1]] = d2;
    v[axes[ndx][2]] = der;
    v[0] *= sign[(dc & kXNeg) != 0];
    v[1] *= sign[(dc & kYNeg) != 0];
    v[2] *= sign[(dc & kZNeg) != 0];
    return v;
}

int32_t encode_normal(Vec3 v) {
    normalize(v);
    return encode_direction(v);
}

void detail::decode_direction_codes(const uint8_t* codes, int64_t count, float* out) {
    // The bits of a float, and back: the components are placed and signed by masks, as a branch
    // per code would be mispredicted wherever neighbouring normals face different ways.
    const auto bits = [](float f) {
        uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return u;
    };
    for (int64_t i = 0; i < count; ++i, codes += 4, out += 3) {
        const uint32_t dc = uint32_t(codes[0]) << 24 | uint32_t(codes[1]) << 16 |
                            uint32_t(codes[2]) << 8 | uint32_t(codes[3]);
        // decode_direction's arithmetic, in its order.
        const double d1 = (dc >> kFirstShift & kMask) * (1. / kScale);
        const double d2 = (dc >> kSecondShift & kMask) * (1. / kScale);
        const double der = std::sqrt(1. - d1 * d1 - d2 * d2);
        // Rounding to float commutes with the sign, and the sign's product with -1 only flips the
        // sign bit (the components are never NaN: d1 and d2 are below sqrt(1/2)), so the floats
        // are rounded first and signed after. Its axis table: d1 goes to x with bit 3, else to y;
        // with bit 4 d2 goes to z and der to the one of x and y d1 leaves, else der goes to z.
        const uint32_t a = bits(static_cast<float>(d1)), b = bits(static_cast<float>(d2)),
                       c = bits(static_cast<float>(der));
        const uint32_t first_x = 0u - (dc >> 3 & 1), second_z = 0u - (dc >> 4 & 1);
        const uint32_t other = (c & second_z) | (b & ~second_z);
        uint32_t v[3] = {(a & first_x) | (other & ~first_x), (other & first_x) | (a & ~first_x),
                         (b & second_z) | (c & ~second_z)};
        // Code 0 is no direction: +0 everywhere.
        const uint32_t some = 0u - uint32_t(dc != 0);
        for (int k = 0; k < 3; ++k) {
            v[k] = (v[k] ^ (dc >> k & 1) << 31) & some;
            std::memcpy(out + k, &v[k], sizeof(float));
        }
    }
}

}  // namespace radiance
