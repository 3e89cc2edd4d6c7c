// SPDX-License-Identifier: Apache-2.0
// The vector kernels (SSE2, AVX2) give the bytes of the portable code, which is what every other
// processor (aarch64) runs: each pixel conversion and scanline routine that has kernels runs on
// the same inputs at every level this machine has, and its output is compared byte for byte with
// the portable level's. Inputs cover the kernels' block edges (lengths and alignments around 4, 8,
// 16, 32 and 64), special floats and the byte patterns the scanline kernels look for.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "picture/scanline_markers.hpp"
#include "picture/simd_dispatch.hpp"
#include "radiance/byte_io.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

using Bytes = std::vector<uint8_t>;

// The limit for one scope, restored however the scope ends.
class ScopedSimdLimit {
public:
    explicit ScopedSimdLimit(SimdLevel limit) : before_(set_simd_limit(limit)) {}
    ~ScopedSimdLimit() { set_simd_limit(before_); }
    ScopedSimdLimit(const ScopedSimdLimit&) = delete;
    ScopedSimdLimit& operator=(const ScopedSimdLimit&) = delete;

private:
    SimdLevel before_;
};

TEST(SimdLevels, LimitLowersWhatTheKernelsUse) {
    const SimdLevel best = simd_best();
    {
        ScopedSimdLimit portable(SimdLevel::Portable);
        EXPECT_FALSE(use_sse2());
        EXPECT_FALSE(use_avx2());
    }
    // Back at the machine's best; a limit above it changes nothing.
    EXPECT_EQ(set_simd_limit(SimdLevel::Avx2), best);
    EXPECT_EQ(use_sse2(), static_cast<int>(best) >= static_cast<int>(SimdLevel::Sse2));
    EXPECT_EQ(use_avx2(), best == SimdLevel::Avx2);
}

// The byte comparisons need vector kernels to compare: x86-64 builds have SSE2 at least (and AVX2
// outside sanitizer builds); elsewhere only the portable code exists, and they are not built.
#if RADIANCE_SSE2_KERNELS

std::vector<SimdLevel> vector_levels() {
    std::vector<SimdLevel> levels;
    for (SimdLevel l : {SimdLevel::Sse2, SimdLevel::Avx2})
        if (static_cast<int>(l) <= static_cast<int>(simd_best())) levels.push_back(l);
    return levels;
}

const char* name(SimdLevel l) {
    return l == SimdLevel::Avx2 ? "AVX2" : l == SimdLevel::Sse2 ? "SSE2" : "portable";
}

// run() at the portable level and at each vector level, the outputs compared.
void expect_same_bytes(const std::function<Bytes()>& run, const std::string& what) {
    Bytes want;
    {
        ScopedSimdLimit portable(SimdLevel::Portable);
        want = run();
    }
    for (SimdLevel level : vector_levels()) {
        ScopedSimdLimit limit(level);
        const Bytes got = run();
        ASSERT_EQ(got.size(), want.size()) << what << ", " << name(level);
        size_t first = 0;
        while (first < got.size() && got[first] == want[first]) ++first;
        EXPECT_EQ(first, got.size())
            << what << ", " << name(level) << ": first difference at byte " << first;
    }
}

template <class T>
Bytes bytes_of(const std::vector<T>& v) {
    Bytes out(v.size() * sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), v.data(), out.size());
    return out;
}

// Lengths at and around the kernels' block sizes, and some longer ones.
const std::vector<size_t> kCounts = {0,  1,  2,   3,   4,   5,   7,   8,   9,   15,   16,
                                     17, 23, 24,  25,  31,  32,  33,  47,  48,  63,   64,
                                     65, 95, 127, 128, 129, 200, 255, 256, 257, 1000, 4099};

float float_of_bits(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// Floats an encoder must treat alike on every path: every sign and exponent, NaNs, infinities,
// denormals, zeros of both signs, and neighbours of Radiance's black limit, of the exponent's
// wrap at 2^127 and of powers of two.
std::vector<float> hostile_floats(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    const float specials[] = {0.0f,
                              -0.0f,
                              std::numeric_limits<float>::quiet_NaN(),
                              -std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(),
                              FLT_MAX,
                              FLT_MIN,
                              std::numeric_limits<float>::denorm_min(),
                              static_cast<float>(1e-32),
                              std::nextafter(static_cast<float>(1e-32), 0.0f),
                              std::nextafter(static_cast<float>(1e-32), 1.0f),
                              std::ldexp(1.0f, 127),
                              std::nextafter(std::ldexp(1.0f, 127), 0.0f),
                              std::ldexp(1.0f, 126),
                              1.0f,
                              std::nextafter(1.0f, 0.0f),
                              255.0f / 256,
                              0.5f};
    std::vector<float> v(n);
    for (float& f : v) {
        switch (rng() % 4) {
            case 0: f = specials[rng() % (sizeof specials / sizeof specials[0])]; break;
            case 1: f = float_of_bits(static_cast<uint32_t>(rng())); break;  // any bit pattern
            default:  // the ordinary range of pictures, where most pixels live
                f = std::ldexp(static_cast<float>(rng() % 100000) / 100000.0f,
                               static_cast<int>(rng() % 40) - 20);
        }
    }
    return v;
}

class SimdSameBytes : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_FALSE(vector_levels().empty()) << "no vector level to compare"; }
};

TEST_F(SimdSameBytes, EncodePixels) {
    for (size_t count : kCounts) {
        // One float past a 16-byte boundary as well as on it: the kernels load unaligned.
        for (size_t skew : {0, 1}) {
            const std::vector<float> in =
                hostile_floats(3 * count + skew, static_cast<uint32_t>(7 + count));
            const float* first = in.data() + skew;
            const std::string what =
                std::to_string(count) + " pixels, skew " + std::to_string(skew);
            expect_same_bytes(
                [&] {
                    Bytes out(4 * count);
                    encode_pixels(first, count, 3, out.data());
                    return out;
                },
                "encode_pixels, " + what);
            expect_same_bytes(
                [&] {
                    const size_t stride = count + 5;
                    Bytes planes(4 * stride, 0xee);
                    encode_pixels_to_planes(first, count, planes.data(), stride);
                    return planes;
                },
                "encode_pixels_to_planes, " + what);
        }
    }
}

// Pictures' black areas: floats that all encode to black (zeros of both signs, NaNs, negatives,
// denormals and tiny values up to Radiance's black limit), with here and there one just above the
// limit or far above it, so that some blocks of pixels are wholly black and others hold one lit
// value at any place.
TEST_F(SimdSameBytes, EncodeNearBlackPixels) {
    const float limit = static_cast<float>(1e-32);
    const float dark[] = {0.0f,
                          -0.0f,
                          std::numeric_limits<float>::quiet_NaN(),
                          -std::numeric_limits<float>::quiet_NaN(),
                          -std::numeric_limits<float>::infinity(),
                          -FLT_MAX,
                          -1.0f,
                          std::numeric_limits<float>::denorm_min(),
                          FLT_MIN,
                          std::nextafter(limit, 0.0f),
                          limit};
    const float lit[] = {std::nextafter(limit, 1.0f),
                         std::nextafter(std::nextafter(limit, 1.0f), 1.0f),
                         1.0f,
                         std::numeric_limits<float>::infinity(),
                         FLT_MAX,
                         std::ldexp(1.0f, 127)};
    std::mt19937 rng(29);
    for (size_t count : kCounts) {
        for (unsigned spacing : {7u, 64u, 1000u}) {
            std::vector<float> in(3 * count);
            for (float& f : in)
                f = rng() % spacing == 0 ? lit[rng() % (sizeof lit / sizeof lit[0])]
                                         : dark[rng() % (sizeof dark / sizeof dark[0])];
            const std::string what =
                std::to_string(count) + " pixels, lit 1 in " + std::to_string(spacing);
            expect_same_bytes(
                [&] {
                    const size_t stride = count + 5;
                    Bytes planes(4 * stride, 0xee);
                    encode_pixels_to_planes(in.data(), count, planes.data(), stride);
                    return planes;
                },
                "encode_pixels_to_planes, " + what);
            expect_same_bytes(
                [&] {
                    Bytes out(4 * count);
                    encode_pixels(in.data(), count, 3, out.data());
                    return out;
                },
                "encode_pixels, " + what);
        }
    }
}

TEST_F(SimdSameBytes, DecodePixelsAndPlanes) {
    std::mt19937 rng(11);
    for (size_t count : kCounts) {
        // Exponent bytes 0, 1 and 2 take the kernels' special cases (black, denormal, normal).
        auto exponent = [&] { return static_cast<uint8_t>(rng() % 2 ? rng() : rng() % 3); };
        Bytes pixels(4 * count);
        for (size_t k = 0; k < pixels.size(); ++k)
            pixels[k] = k % 4 == 3 ? exponent() : static_cast<uint8_t>(rng());
        const size_t stride = count + 3;  // planes off the vectors' alignment
        Bytes planes(4 * stride);
        for (size_t k = 0; k < planes.size(); ++k)
            planes[k] = k >= 3 * stride ? exponent() : static_cast<uint8_t>(rng());
        for (DecodeMode mode : {DecodeMode::Radiance, DecodeMode::NoOffset}) {
            const std::string what =
                std::to_string(count) + " pixels, " +
                (mode == DecodeMode::Radiance ? "Radiance offset" : "no offset");
            expect_same_bytes(
                [&] {
                    std::vector<float> out(3 * count, -1.0f);
                    decode_pixels(pixels.data(), count, 3, out.data(), mode);
                    return bytes_of(out);
                },
                "decode_pixels, " + what);
            // Streamed output starts where it reaches a 64-byte line; the skews put the start
            // at every float of a line.
            for (OutputCaching caching : {OutputCaching::Cached, OutputCaching::Streamed}) {
                const bool streamed = caching == OutputCaching::Streamed;
                for (size_t skew = 0; skew < 16; skew += streamed ? 1 : 5) {
                    expect_same_bytes(
                        [&] {
                            std::vector<float> buffer(16 + 16 + 3 * count, -1.0f);
                            float* line = buffer.data();
                            while (reinterpret_cast<uintptr_t>(line) % 64) ++line;
                            const std::vector<float>::iterator out =
                                buffer.begin() + (line - buffer.data()) +
                                static_cast<std::ptrdiff_t>(skew);
                            decode_planes(planes.data(), stride, count, &*out, mode, caching);
                            return bytes_of(std::vector<float>(
                                out, out + static_cast<std::ptrdiff_t>(3 * count)));
                        },
                        "decode_planes, " + what + ", skew " + std::to_string(skew) +
                            (streamed ? ", streamed" : ", cached"));
                }
            }
        }
    }
}

// Scanline pixels with runs: values from a small alphabet, so that runs of every length and
// equal neighbours across the kernels' block edges are common.
Bytes pixels_with_runs(size_t length, std::mt19937& rng) {
    Bytes px(4 * length);
    size_t k = 0;
    while (k < px.size()) {
        const uint8_t value = static_cast<uint8_t>(rng() % 5);
        const size_t run = rng() % 3 == 0 ? 1 + rng() % 140 : 1;
        for (size_t i = 0; i < run && k < px.size(); ++i, ++k)
            px[k] = rng() % 8 == 0 ? static_cast<uint8_t>(rng()) : value;
    }
    return px;
}

TEST_F(SimdSameBytes, EncodeScanlines) {
    std::mt19937 rng(13);
    for (size_t length : kCounts) {
        if (length == 0) continue;
        for (int trial = 0; trial < 3; ++trial) {
            const Bytes px = pixels_with_runs(length, rng);
            const std::string what =
                std::to_string(length) + " pixels, trial " + std::to_string(trial);
            expect_same_bytes(
                [&] {
                    Bytes out;
                    encode_scanline4(px.data(), static_cast<int>(length), 8, &out);
                    return out;
                },
                "encode_scanline4, " + what);
            expect_same_bytes(
                [&] {
                    Bytes out;
                    encode_rle_component(px.data(), static_cast<int>(length), 4, &out);
                    encode_rle_component(px.data(), static_cast<int>(px.size()), 1, &out);
                    return out;
                },
                "encode_rle_component, " + what);
        }
    }
}

// Flat and old-RLE scanlines: bytes equal to 1 are common, so that partial run markers (1, 1, x
// and 1, x, 1) fall everywhere in the eight-pixel blocks, and so do real markers (1, 1, 1, n).
TEST_F(SimdSameBytes, DecodeOldAndFlatScanlines) {
    std::mt19937 rng(17);
    for (size_t length : kCounts) {
        if (length < 2) continue;
        for (int trial = 0; trial < 4; ++trial) {
            Bytes record(4 * length);
            // Each of the first three bytes is 1 two times in five: one pixel in sixteen is a
            // marker, mostly of a short count, so the record spans many blocks.
            for (size_t k = 0; k < record.size(); ++k)
                record[k] = static_cast<uint8_t>(k % 4 == 3      ? rng() % 3
                                                 : rng() % 5 < 2 ? 1
                                                                 : 2 + rng() % 3);
            record[0] = record[1] = record[2] = record[3] = 9;  // a literal first pixel
            if (trial > 0) {  // trial 0 stays flat but for the partial markers
                for (int m = 0; m < trial * 3; ++m) {
                    const size_t at = 4 * (1 + rng() % (length - 1));
                    record[at] = record[at + 1] = record[at + 2] = 1;
                    record[at + 3] = static_cast<uint8_t>(1 + rng() % 4);
                }
            } else {
                for (size_t at = 4; at < record.size(); at += 4)
                    if (record[at] == 1 && record[at + 1] == 1 && record[at + 2] == 1)
                        record[at] = 0;
            }
            const std::string what =
                std::to_string(length) + " pixels, trial " + std::to_string(trial);
            expect_same_bytes(
                [&] {
                    auto src = memory_source(record.data(), record.size(), "scan");
                    ByteCursor cursor(*src, 0);
                    Bytes out(4 * length, 0xee);
                    ScanlineEncoding encoding{};
                    const Status s =
                        decode_scanline4(cursor, static_cast<int>(length), out.data(), &encoding);
                    // The outcome with the pixels: status, encoding and where the parse ended.
                    const std::string summary = (s.ok() ? std::string("ok") : s.describe()) + " " +
                                                std::to_string(static_cast<int>(encoding)) + " " +
                                                std::to_string(cursor.offset());
                    out.insert(out.end(), summary.begin(), summary.end());
                    return out;
                },
                "decode_scanline4, " + what);
        }
    }
}

TEST_F(SimdSameBytes, FindMarkers) {
    std::mt19937 rng(19);
    const ScanlineMarker marker = new_rle_marker(512);
    for (size_t size : kCounts) {
        for (int trial = 0; trial < 4; ++trial) {
            Bytes d(size);
            for (auto& b : d) b = static_cast<uint8_t>(rng() % 3 ? rng() % 3 : 2);
            for (int k = 0; k < 5 && size >= 4; ++k) {
                const size_t at = rng() % (size - 3);
                std::memcpy(d.data() + at, marker.bytes, 4);
            }
            const size_t from = rng() % (size + 1);
            const size_t to = from + rng() % (size + 70);
            expect_same_bytes(
                [&] {
                    std::vector<int64_t> found;
                    const bool within =
                        find_markers(d.data(), d.size(), from, to, marker, d.size(), &found);
                    found.push_back(within);
                    return bytes_of(found);
                },
                "find_markers, " + std::to_string(size) + " bytes, trial " + std::to_string(trial));
        }
    }
}

#endif  // RADIANCE_SSE2_KERNELS

}  // namespace
}  // namespace radiance
