// SPDX-License-Identifier: Apache-2.0
// Radiance's portable integers and 5-byte reals, against the byte values in the format spec
// (B.3), which were checked against oconv's output.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "octree/octree_binary.hpp"

namespace radiance {
namespace {

using Real = std::array<uint8_t, 5>;

Real encode(double value) {
    Real out{};
    EXPECT_TRUE(encode_octree_real(value, out.data()));
    return out;
}

struct Example {
    double value;
    Real bytes;
};

const Example kSpecExamples[] = {
    {0.7, {0x59, 0x99, 0x99, 0x98, 0x00}},
    {0.1, {0x66, 0x66, 0x66, 0x65, 0xfd}},
    {100, {0x63, 0xff, 0xff, 0xff, 0x07}},
    {-1, {0xc0, 0x00, 0x00, 0x01, 0x01}},
    {3, {0x5f, 0xff, 0xff, 0xff, 0x02}},
    {0.5, {0x3f, 0xff, 0xff, 0xff, 0x00}},
    {1e300, {0x7f, 0xff, 0xff, 0xff, 0x7f}},
    {1e-300, {0x00, 0x00, 0x00, 0x00, 0x00}},
    {0.0, {0, 0, 0, 0, 0}},
    {-0.0, {0, 0, 0, 0, 0}},
    {-1e300, {0x80, 0x00, 0x00, 0x01, 0x7f}},
};

TEST(OctreeReal, EncodesLikeOconv) {
    for (const Example& e : kSpecExamples) EXPECT_EQ(encode(e.value), e.bytes) << e.value;
}

TEST(OctreeReal, DecodesToTheMiddleOfTheTruncationInterval) {
    // 0x59999998 = 1503238552: (M + 0.5) / 0x7fffffff, exponent 0.
    const Real seven{0x59, 0x99, 0x99, 0x98, 0x00};
    EXPECT_DOUBLE_EQ(decode_octree_real(seven.data()), 1503238552.5 / 2147483647.0);
    EXPECT_NEAR(decode_octree_real(seven.data()), 0.7, 1e-9);
    // Negative mantissas move the other way: -1 is c0000001 = -1073741823, exponent 1.
    const Real minus_one{0xc0, 0x00, 0x00, 0x01, 0x01};
    EXPECT_DOUBLE_EQ(decode_octree_real(minus_one.data()), -1073741823.5 / 2147483647.0 * 2);
    // A zero mantissa is zero whatever the exponent byte says.
    const Real zero{0, 0, 0, 0, 0x55};
    EXPECT_EQ(decode_octree_real(zero.data()), 0.0);
}

TEST(OctreeReal, EveryCanonicalEncodingSurvivesARoundTrip) {
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int64_t> mantissa(0x3fffffff, 0x7ffffffe);
    std::uniform_int_distribution<int> exponent(-128, 127);
    for (int i = 0; i < 200000; ++i) {
        const int64_t m = (i & 1) ? -mantissa(random) : mantissa(random);
        const int e = i < 8 ? (i < 4 ? -128 : 127) : exponent(random);
        Real bytes{};
        encode_octree_int(m, 4, bytes.data());
        encode_octree_int(e, 1, bytes.data() + 4);
        const double value = decode_octree_real(bytes.data());
        ASSERT_EQ(encode(value), bytes) << "mantissa " << m << " exponent " << e;
    }
}

// An independent reference for putflt: |v| = f * 2^e with f in [0.5, 1) (found by scaling in
// powers of two), M = floor(f * 0x7fffffff) computed exactly in 128-bit integers from f's 53-bit
// significand, then Radiance's overflow and underflow rules.
__extension__ typedef unsigned __int128 Wide;  // GCC and Clang's 128-bit integer

Real reference_encoding(double v) {
    Real out{};
    if (v == 0) return out;
    const bool negative = v < 0;
    double f = std::fabs(v);
    int e = 0;
    while (f >= 1) f /= 2, ++e;  // exact: halving a double loses nothing until it underflows
    while (f < 0.5) f *= 2, --e;
    int64_t m;
    if (e > 127) {
        m = 0x7fffffff, e = 127;
    } else if (e < -128) {
        return out;
    } else {
        const auto significand = static_cast<Wide>(std::ldexp(f, 53));  // exact
        m = static_cast<int64_t>((significand * 0x7fffffffu) >> 53);
    }
    encode_octree_int(negative ? -m : m, 4, out.data());
    encode_octree_int(e, 1, out.data() + 4);
    return out;
}

TEST(OctreeReal, EncodingIsExactTruncationForMillionsOfValues) {
    std::mt19937_64 random(11);
    std::uniform_int_distribution<uint64_t> bits;
    int checked = 0;
    for (int i = 0; i < 2000000; ++i) {
        double v;
        const uint64_t b = bits(random);
        std::memcpy(&v, &b, sizeof v);
        if (!std::isfinite(v)) continue;
        if (i & 1)
            v = std::ldexp(std::fmod(std::fabs(v), 1.0) + 0.5, static_cast<int>(b % 300) - 150);
        ASSERT_EQ(encode(v), reference_encoding(v)) << v;
        ++checked;
    }
    EXPECT_GT(checked, 1900000);
}

TEST(OctreeReal, RefusesNonFiniteValues) {
    Real out{};
    EXPECT_FALSE(encode_octree_real(std::nan(""), out.data()));
    EXPECT_FALSE(encode_octree_real(INFINITY, out.data()));
}

TEST(OctreeInt, BigEndianSignExtended) {
    const uint8_t all_ones[] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
    for (int size = 1; size <= 8; ++size) EXPECT_EQ(decode_octree_int(all_ones, size), -1) << size;
    const uint8_t magic[] = {0x01, 0x1f};
    EXPECT_EQ(decode_octree_int(magic, 2), 287);
    const uint8_t big[] = {0x7f, 0, 0, 0, 0, 0, 0, 1};
    EXPECT_EQ(decode_octree_int(big, 8), (int64_t(0x7f) << 56) + 1);
    uint8_t out[8];
    encode_octree_int(-2, 3, out);
    EXPECT_EQ(out[0], 0xff);
    EXPECT_EQ(out[1], 0xff);
    EXPECT_EQ(out[2], 0xfe);
    EXPECT_TRUE(octree_int_fits(32767, 2));
    EXPECT_FALSE(octree_int_fits(32768, 2));
    EXPECT_TRUE(octree_int_fits(-128, 1));
    EXPECT_FALSE(octree_int_fits(-129, 1));
}

}  // namespace
}  // namespace radiance
