// SPDX-License-Identifier: Apache-2.0
// Shared-exponent pixel arithmetic against the spec's worked values (A.5) and against the
// tests' RGBE reference (tests/support/rgbe_reference.hpp). The full 2^32 sweep is in tests/stress;
// this is the CI-sized part: every (mantissa, exponent) pair in every channel position, and a few
// million encoder inputs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "rgbe_reference.hpp"

namespace radiance {
namespace {

using test::bits_float;
using test::float_bits;
using test::reference_decode;
using test::reference_encode;

std::array<uint8_t, 4> encode3(float r, float g, float b) {
    const float in[3] = {r, g, b};
    std::array<uint8_t, 4> out{9, 9, 9, 9};
    encode_pixels(in, 1, 3, out.data());
    return out;
}

std::array<float, 3> decode3(uint8_t r, uint8_t g, uint8_t b, uint8_t e,
                             DecodeMode mode = DecodeMode::Radiance) {
    const uint8_t in[4] = {r, g, b, e};
    std::array<float, 3> out{-1, -1, -1};
    decode_pixels(in, 1, 3, out.data(), mode);
    return out;
}

using Bytes4 = std::array<uint8_t, 4>;

TEST(PixelEncode, SpecExamples) {
    EXPECT_EQ(encode3(1.0f, 0.5f, 0.25f), (Bytes4{128, 64, 32, 129}));
    EXPECT_EQ(encode3(0.99999994f, 0, 0), (Bytes4{255, 0, 0, 128}));
    EXPECT_EQ(encode3(1.0f, 0, 0), (Bytes4{128, 0, 0, 129}));
    EXPECT_EQ(encode3(2, 2, 2), (Bytes4{128, 128, 128, 130}));
    // Verified with pvalue -r: the smallest non-zero exponent is 22.
    EXPECT_EQ(encode3(1.00000002e-32f, 0.3e-32f, 0), (Bytes4{207, 62, 0, 22}));
    EXPECT_EQ(encode3(7.77e-33f, 0, 0), (Bytes4{0, 0, 0, 0}));
    EXPECT_EQ(encode3(std::nextafter(1e-32f, 0.0f), 0, 0), (Bytes4{0, 0, 0, 0}));
}

TEST(PixelEncode, TruncatesNotRounds) {
    // 1.0 - tiny still lands in the lower bin; 0.1 = 0.8 * 2^-3 -> trunc(0.1 * 2^11) = 204.
    EXPECT_EQ(encode3(0.1f, 0.05f, 0.01f), (Bytes4{204, 102, 20, 125}));
    EXPECT_EQ(encode3(1.0f, 0.99999994f, 0.0078125f), (Bytes4{128, 127, 1, 129}));
}

TEST(PixelEncode, UndefinedInputsAreDefined) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(encode3(nan, nan, nan), (Bytes4{0, 0, 0, 0}));
    EXPECT_EQ(encode3(-1, -2, -3), (Bytes4{0, 0, 0, 0}));
    EXPECT_EQ(encode3(-0.0f, 0, -0.0f), (Bytes4{0, 0, 0, 0}));
    EXPECT_EQ(encode3(-1, 1, 0.5f), (Bytes4{0, 128, 64, 129})) << "a negative component is 0";
    EXPECT_EQ(encode3(-inf, 1, 0), (Bytes4{0, 128, 0, 129}));
    // +Inf and >= 2^127 clamp to the largest representable value (Radiance wraps to black).
    EXPECT_EQ(encode3(inf, inf, inf), (Bytes4{255, 255, 255, 255}));
    EXPECT_EQ(encode3(std::ldexp(1.0f, 127), 0, 0), (Bytes4{255, 0, 0, 255}));
    EXPECT_EQ(encode3(3e38f, 3e38f, 3e38f), (Bytes4{255, 255, 255, 255}));
    EXPECT_EQ(encode3(std::numeric_limits<float>::max(), 0, 0), (Bytes4{255, 0, 0, 255}));
    // The largest float below 2^127 is in Radiance's domain: e = 127, E = 255, no clamp needed.
    EXPECT_EQ(encode3(std::nextafter(std::ldexp(1.0f, 127), 0.0f), 0, 0), (Bytes4{255, 0, 0, 255}));
    EXPECT_EQ(encode3(std::ldexp(1.0f, 126), 0, 0), (Bytes4{128, 0, 0, 255}));
}

TEST(PixelEncode, PowersOfTwoAndOneUlpBelow) {
    for (int k = -106; k <= 126; ++k) {
        const float p = std::ldexp(1.0f, k);
        EXPECT_EQ(encode3(p, 0, 0), (Bytes4{128, 0, 0, static_cast<uint8_t>(k + 129)})) << k;
        const float below = std::nextafter(p, 0.0f);
        if (static_cast<double>(below) > 1e-32) {
            EXPECT_EQ(encode3(0, below, 0), (Bytes4{0, 255, 0, static_cast<uint8_t>(k + 128)}))
                << k;
        }
    }
}

TEST(PixelDecode, SpecExamples) {
    EXPECT_EQ(decode3(128, 64, 32, 129),
              (std::array<float, 3>{1.00390625f, 0.50390625f, 0.25390625f}));
    EXPECT_EQ(decode3(128, 64, 32, 129, DecodeMode::NoOffset),
              (std::array<float, 3>{1, 0.5f, 0.25f}));
    EXPECT_EQ(decode3(255, 1, 0, 0), (std::array<float, 3>{0, 0, 0})) << "E = 0 is black";
    // Entry 1 of Radiance's exponent table is 2^-135, a float denormal.
    EXPECT_EQ(decode3(0, 0, 0, 1)[0], 2.2958874e-41f * 0.5f);
    EXPECT_EQ(decode3(255, 0, 0, 255)[0], 255.5f * std::ldexp(1.0f, 119));
}

TEST(PixelDecode, EveryCountAndStartGivesTheSameFloats) {
    // Pixels are decoded several at a time with the rest one by one: every count and start
    // position must give each pixel's own value.
    std::mt19937 rng(7);
    std::vector<uint8_t> bytes(4 * 64);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
    for (size_t start = 0; start < 9; ++start)
        for (size_t count = 0; start + count <= 64; ++count) {
            std::vector<float> out(3 * count + 1, -1.0f);
            decode_pixels(bytes.data() + 4 * start, count, 3, out.data());
            for (size_t i = 0; i < count; ++i)
                for (size_t c = 0; c < 3; ++c) {
                    const uint8_t* px = &bytes[4 * (start + i)];
                    ASSERT_EQ(float_bits(out[3 * i + c]),
                              float_bits(reference_decode(px[c], px[3])))
                        << "start " << start << " count " << count << " pixel " << i;
                }
            EXPECT_EQ(out[3 * count], -1.0f) << "nothing written past the last pixel";
        }
}

TEST(PixelDecode, EveryMantissaExponentPairInEveryChannelPosition) {
    // Channels decode independently, so this covers each channel value of all 2^32 patterns.
    for (DecodeMode mode : {DecodeMode::Radiance, DecodeMode::NoOffset}) {
        for (int position = 0; position < 3; ++position) {
            std::vector<uint8_t> bytes;
            for (int e = 0; e < 256; ++e)
                for (int m = 0; m < 256; ++m) {
                    uint8_t px[4] = {17, 200, 3, static_cast<uint8_t>(e)};
                    px[position] = static_cast<uint8_t>(m);
                    bytes.insert(bytes.end(), px, px + 4);
                }
            const size_t n = bytes.size() / 4;
            std::vector<float> fast(n * 3), ref(3);
            decode_pixels(bytes.data(), n, 3, fast.data(), mode);
            size_t bad = 0;
            for (size_t i = 0; i < n; ++i) {
                for (int c = 0; c < 3; ++c) {
                    const float want = reference_decode(bytes[4 * i + c], bytes[4 * i + 3],
                                                        mode == DecodeMode::Radiance);
                    if (float_bits(fast[3 * i + c]) != float_bits(want) && bad++ < 10)
                        ADD_FAILURE()
                            << "m=" << int(bytes[4 * i + c]) << " E=" << int(bytes[4 * i + 3])
                            << " got " << fast[3 * i + c] << " want " << want;
                }
                decode_pixel_reference(&bytes[4 * i], 3, ref.data(), mode);
                for (int c = 0; c < 3; ++c)
                    if (float_bits(ref[c]) != float_bits(fast[3 * i + c]) && bad++ < 10)
                        ADD_FAILURE() << "reference and fast decode differ at pixel " << i;
            }
            EXPECT_EQ(bad, 0u);
        }
    }
}

// The planar decoder (after new RLE) takes a different path for each caching mode, for the
// pixels before the output is aligned (64 bytes when streamed), the blocks of 8 or 16 pixels and
// the rest: every
// (mantissa, exponent) pair, in each channel plane, at every output alignment a float buffer can
// have and for short counts, against the independent formula.
TEST(PixelDecode, PlanesEveryPairEveryAlignmentBothCachings) {
    const size_t n = 65536;  // pixel i: mantissa i % 256, exponent i / 256, in one plane
    for (int plane = 0; plane < 3; ++plane) {
        std::vector<uint8_t> planes(4 * n);
        for (size_t i = 0; i < n; ++i) {
            planes[0 * n + i] = static_cast<uint8_t>(7 * i + 1);  // the other two vary too
            planes[1 * n + i] = static_cast<uint8_t>(i * 13 + 5);
            planes[2 * n + i] = static_cast<uint8_t>(i * 29 + 11);
            planes[plane * n + i] = static_cast<uint8_t>(i % 256);
            planes[3 * n + i] = static_cast<uint8_t>(i / 256);
        }
        for (OutputCaching caching : {OutputCaching::Cached, OutputCaching::Streamed}) {
            for (size_t shift = 0; shift < 16; ++shift) {
                for (size_t count :
                     {size_t(0), size_t(1), size_t(7), size_t(8), size_t(9), size_t(15), size_t(16),
                      size_t(17), size_t(23), size_t(31), size_t(47), size_t(67), n - shift}) {
                    std::vector<float> out(3 * n + 16, -1.0f);
                    float* dst = out.data() + shift;
                    decode_planes(planes.data() + shift, n, count, dst, DecodeMode::Radiance,
                                  caching);
                    size_t bad = 0;
                    for (size_t i = 0; i < count; ++i)
                        for (size_t c = 0; c < 3; ++c) {
                            const float want = reference_decode(planes[c * n + shift + i],
                                                                planes[3 * n + shift + i]);
                            if (float_bits(dst[3 * i + c]) != float_bits(want) && bad++ < 5)
                                ADD_FAILURE()
                                    << "plane " << plane << " shift " << shift << " count " << count
                                    << " pixel " << i << " channel " << c << ": got "
                                    << dst[3 * i + c] << " want " << want;
                        }
                    EXPECT_EQ(bad, 0u);
                    EXPECT_EQ(dst[3 * count], -1.0f) << "wrote past " << count << " pixels";
                }
            }
        }
    }
}

TEST(PixelDecode, SpectralChannelsShareTheExponent) {
    for (int n = kMinSpectralChannels; n <= kMaxSpectralChannels; ++n) {
        std::vector<uint8_t> px(static_cast<size_t>(n) + 1);
        for (int i = 0; i < n; ++i) px[i] = static_cast<uint8_t>(7 * i + 100);
        px[n] = 135;
        std::vector<float> out(n);
        decode_pixels(px.data(), 1, n, out.data());
        for (int i = 0; i < n; ++i)
            EXPECT_EQ(out[i], reference_decode(px[i], 135)) << n << " " << i;
    }
    // The spectral6.hdr emitter pixel: c8 c8 c8 64 14 14 87 -> 100.25 in the first bands.
    const uint8_t emitter[7] = {0xc8, 0xc8, 0xc8, 0x64, 0x14, 0x14, 0x87};
    float out[6];
    decode_pixels(emitter, 1, 6, out);
    EXPECT_EQ(out[0], 100.25f);
    EXPECT_EQ(out[3], 50.25f);
    EXPECT_EQ(out[5], 10.25f);
}

// Adversarial floats: powers of two, one ulp either side, the 1e-32 edge, the 2^127 edge,
// denormals, NaN/Inf, negatives, zeros.
std::vector<float> adversarial_values() {
    std::vector<float> v = {0.0f,
                            -0.0f,
                            1e-32f,
                            std::nextafter(1e-32f, 0.0f),
                            std::nextafter(1e-32f, 1.0f),
                            7.77e-33f,
                            1e-45f,
                            1.17549435e-38f,
                            std::numeric_limits<float>::quiet_NaN(),
                            -std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::max(),
                            1.698e38f,
                            1.7e38f};
    for (int k = -149; k <= 127; ++k) {
        const float p = std::ldexp(1.0f, k);
        v.push_back(p);
        v.push_back(std::nextafter(p, 0.0f));
        v.push_back(std::nextafter(p, std::numeric_limits<float>::infinity()));
        v.push_back(-p);
        v.push_back(p * 1.5f);
    }
    return v;
}

void expect_encoder_matches(const std::vector<float>& values, int channels, size_t* checked) {
    const size_t n = values.size() / static_cast<size_t>(channels);
    std::vector<uint8_t> fast(n * (channels + 1)), ref(channels + 1), slow(channels + 1);
    encode_pixels(values.data(), n, channels, fast.data());
    size_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
        const float* px = &values[i * channels];
        reference_encode(px, channels, slow.data());
        encode_pixel_reference(px, channels, ref.data());
        for (int c = 0; c <= channels; ++c) {
            const uint8_t got = fast[i * (channels + 1) + c];
            if ((got != slow[c] || ref[c] != slow[c]) && bad++ < 10) {
                std::string in;
                for (int k = 0; k < channels; ++k) in += std::to_string(px[k]) + " ";
                ADD_FAILURE() << "pixel (" << in << ") byte " << c << ": fast " << int(got)
                              << ", reference " << int(ref[c]) << ", independent " << int(slow[c]);
            }
        }
    }
    if (channels == 3) {
        // The planar encoder, which the writer feeds to run-length encoding, gives the same bytes
        // (whole 8-pixel blocks and the rest, as n leaves them).
        std::vector<uint8_t> planes(4 * n);
        encode_pixels_to_planes(values.data(), n, planes.data(), n);
        for (size_t i = 0; i < n; ++i)
            for (size_t c = 0; c < 4; ++c)
                if (planes[c * n + i] != fast[i * 4 + c] && bad++ < 10)
                    ADD_FAILURE() << "planar encoder differs at pixel " << i << " byte " << c;
    }
    EXPECT_EQ(bad, 0u);
    *checked += n;
}

TEST(PixelEncode, AdversarialValuesInEveryChannelPosition) {
    const std::vector<float> adv = adversarial_values();
    std::vector<float> values;
    for (float a : adv)
        for (float b : {0.0f, 1.0f, 0.5f, 1e-30f, std::numeric_limits<float>::quiet_NaN()})
            for (int pos = 0; pos < 3; ++pos) {
                float px[3] = {b, b * 0.75f, b * 0.25f};
                px[pos] = a;
                values.insert(values.end(), px, px + 3);
            }
    size_t checked = 0;
    expect_encoder_matches(values, 3, &checked);
    EXPECT_GT(checked, 1000u);
}

TEST(PixelEncode, RandomBitPatternsAndMagnitudes) {
    std::mt19937_64 rng(20261213);
    std::vector<float> values;
    const size_t pixels = 1 << 20;
    values.reserve(pixels * 3);
    for (size_t i = 0; i < pixels; ++i) {
        if (i % 2 == 0) {
            // Any bit pattern at all: NaNs, infinities, denormals, negatives.
            for (int c = 0; c < 3; ++c) values.push_back(bits_float(static_cast<uint32_t>(rng())));
        } else {
            // Mixed magnitudes around a common scale, the way real pixels look.
            std::uniform_real_distribution<float> unit(0.0f, 1.0f);
            const int scale = static_cast<int>(rng() % 260) - 130;
            for (int c = 0; c < 3; ++c)
                values.push_back(std::ldexp(unit(rng), scale - static_cast<int>(rng() % 12)));
        }
    }
    size_t checked = 0;
    expect_encoder_matches(values, 3, &checked);
    EXPECT_EQ(checked, pixels);
}

TEST(PixelEncode, SpectralSameRuleOverNChannels) {
    std::mt19937 rng(7);
    size_t checked = 0;
    for (int n = kMinSpectralChannels; n <= kMaxSpectralChannels; ++n) {
        std::vector<float> values;
        for (int i = 0; i < 2000 * n; ++i) {
            std::uniform_real_distribution<float> unit(-0.2f, 1.0f);
            values.push_back(std::ldexp(unit(rng), static_cast<int>(rng() % 200) - 100));
        }
        const std::vector<float> adv = adversarial_values();
        for (size_t i = 0; i + n <= adv.size(); i += n)
            values.insert(values.end(), &adv[i], &adv[i] + n);
        values.resize(values.size() / n * n);
        expect_encoder_matches(values, n, &checked);
    }
    EXPECT_GT(checked, 40000u);
}

TEST(PixelCodec, RoundTripErrorIsWithinHalfABin) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 100000; ++i) {
        // Above the 1e-32 floor, below 2^127: where encoding is defined by Radiance.
        const float x = std::ldexp(unit(rng) + 1e-3f, static_cast<int>(rng() % 190) - 90);
        const float in[3] = {x, x, x};
        uint8_t b[4];
        float out[3];
        encode_pixels(in, 1, 3, b);
        decode_pixels(b, 1, 3, out);
        ASSERT_LE(std::fabs(out[0] - x), x * (0.5 / 128) * 1.0001) << x;
    }
}

TEST(PixelFormat, NamesAndFromHeader) {
    PixelFormat rgb;
    EXPECT_STREQ(rgb.format_name(), "32-bit_rle_rgbe");
    EXPECT_EQ(rgb.bytes_per_pixel(), 4);
    EXPECT_STREQ((PixelFormat{ColourModel::Xyz, 3}).format_name(), "32-bit_rle_xyze");
    EXPECT_STREQ((PixelFormat{ColourModel::Spectral, 6}).format_name(), "Radiance_spectra");

    auto format_of = [](std::vector<std::string> lines, PixelFormat* f) {
        InfoHeader h;
        for (auto& l : lines) {
            if (l.rfind("FORMAT=", 0) == 0) h.set_format(l.substr(7));
            else h.add_line(l);
        }
        return pixel_format_from_header(h, f);
    };
    PixelFormat f;
    ASSERT_TRUE(format_of({}, &f).ok());
    EXPECT_EQ(f, (PixelFormat{ColourModel::Rgb, 3})) << "missing FORMAT means RGBE";
    ASSERT_TRUE(format_of({"FORMAT="}, &f).ok()) << "pvalue reads an empty FORMAT as RGBE";
    EXPECT_EQ(f, (PixelFormat{ColourModel::Rgb, 3}));
    ASSERT_TRUE(format_of({"FORMAT=32-bit_rle_xyze"}, &f).ok());
    EXPECT_EQ(f, (PixelFormat{ColourModel::Xyz, 3}));
    ASSERT_TRUE(format_of({"NCOMP=3", "FORMAT=32-bit_rle_rgbe"}, &f).ok());
    EXPECT_EQ(f, (PixelFormat{ColourModel::Rgb, 3})) << "NCOMP=3 in an RGBE file is harmless";
    ASSERT_TRUE(format_of({"NCOMP=12", "FORMAT=Radiance_spectra"}, &f).ok());
    EXPECT_EQ(f, (PixelFormat{ColourModel::Spectral, 12}));
    ASSERT_TRUE(format_of({"NCOMP=4", "FORMAT=Radiance_rle_spectra"}, &f).ok());
    EXPECT_EQ(f, (PixelFormat{ColourModel::Spectral, 4})) << "the 2023 alias";
    ASSERT_TRUE(format_of({"NCOMP=24", "FORMAT=Radiance_spectra"}, &f).ok());

    for (auto bad : std::vector<std::vector<std::string>>{{"FORMAT=Radiance_octree"},
                                                          {"FORMAT=ascii"},
                                                          {"FORMAT=float"},
                                                          {"NCOMP=3", "FORMAT=Radiance_spectra"},
                                                          {"NCOMP=25", "FORMAT=Radiance_spectra"},
                                                          {"FORMAT=Radiance_spectra"},
                                                          {"NCOMP=0", "FORMAT=Radiance_spectra"}}) {
        Status s = format_of(bad, &f);
        EXPECT_FALSE(s.ok()) << bad.back();
        if (!s.ok()) {
            EXPECT_EQ(s.error().kind, ErrorKind::BadFormat) << bad.back();
        }
    }
}

}  // namespace
}  // namespace radiance
