// SPDX-License-Identifier: Apache-2.0
// Encoded normal maps: direction codes worked out by hand from the format spec's bit layout, the
// writer's layout, and what the reader refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "layer_test_util.hpp"
#include "radiance/normal_map.hpp"

namespace radiance {
namespace {

using test::be;
using test::source_of;
using test::text_of;

constexpr uint32_t kXNeg = 1, kYNeg = 2, kZNeg = 4, kFirstIsX = 8, kSecondIsZ = 16;

TEST(DirectionCode, AxesFromTheSpec) {
    // +x: cd = (11585, 0, 0); d1 = cd[1] = 0 and, as cd[2] <= cd[0], d2 = cd[2] with F2Z.
    EXPECT_EQ(encode_direction({1, 0, 0}), int32_t(kSecondIsZ));
    // +y: cd[0] <= cd[1], so F1X with d1 = cd[0] = 0; cd[2] <= cd[1]: F2Z.
    EXPECT_EQ(encode_direction({0, 1, 0}), int32_t(kFirstIsX | kSecondIsZ));
    // +z: F1X (0 <= 0), d1 = 0, cm = 0 < cd[2], so d2 = cm = 0: the code would be F1X alone.
    EXPECT_EQ(encode_direction({0, 0, 1}), int32_t(kFirstIsX));
    EXPECT_EQ(encode_direction({0, 0, -1}), int32_t(kFirstIsX | kZNeg));
    EXPECT_EQ(encode_direction({-1, 0, 0}), int32_t(kSecondIsZ | kXNeg));
    EXPECT_EQ(encode_direction({0, -1, 0}), int32_t(kFirstIsX | kSecondIsZ | kYNeg));
    EXPECT_EQ(encode_direction({0, 0, 0}), 0);
    EXPECT_EQ(encode_direction({NAN, 0, 1}), 0);
}

TEST(DirectionCode, ComponentsFromTheSpec) {
    // (0.6, 0, 0.8): cd = (6951, 0, 9268) (x * 11584.5 + 0.5, truncated); cd[0] > cd[1], so
    // d1 = cd[1] = 0, cm = 6951; cd[2] > cm, so d2 = cm = 6951 and z is the recomputed one.
    EXPECT_EQ(encode_direction({0.6, 0, 0.8}), int32_t(6951u << 18));
    const Vec3 v = decode_direction(int32_t(6951u << 18));
    EXPECT_EQ(v[1], 0.0);
    EXPECT_EQ(v[0], 6951 * (1 / 11584.5));
    EXPECT_EQ(v[2], std::sqrt(1 - v[0] * v[0]));
}

TEST(DirectionCode, DecodeOfTheAxes) {
    EXPECT_EQ(decode_direction(0), (Vec3{0, 0, 0}));
    EXPECT_EQ(decode_direction(int32_t(kSecondIsZ)), (Vec3{1, 0, 0}));
    EXPECT_EQ(decode_direction(int32_t(kFirstIsX | kSecondIsZ | kYNeg)), (Vec3{0, -1, 0}));
    EXPECT_EQ(decode_direction(int32_t(kFirstIsX | kZNeg)), (Vec3{0, 0, -1}));
}

TEST(DirectionCode, AccuracyOfRandomDirections) {
    // Radiance documents a mean error of 0.0022 degrees and a maximum of 0.0058.
    std::mt19937_64 random(7);
    std::normal_distribution<double> normal;
    double worst = 0, sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        Vec3 v{normal(random), normal(random), normal(random)};
        normalize(v);
        const Vec3 back = decode_direction(encode_normal(v));
        const double dot = v[0] * back[0] + v[1] * back[1] + v[2] * back[2];
        const double degrees = std::acos(std::min(1.0, dot)) * 180 / 3.14159265358979;
        worst = std::max(worst, degrees);
        sum += degrees;
    }
    EXPECT_LT(worst, 0.0059);
    EXPECT_LT(sum / n, 0.0025);
}

TEST(DirectionCode, EncodeNormalizesFirst) {
    EXPECT_EQ(encode_normal({0, 0, 5}), encode_direction({0, 0, 1}));
    EXPECT_EQ(encode_normal({3, 0, 4}), encode_direction({0.6, 0, 0.8}));
    EXPECT_EQ(encode_normal({0, 0, 0}), 0);
}

std::string normal_file(const std::string& lines, const std::vector<uint32_t>& codes) {
    std::string out = "#?RADIANCE\n" + lines + "FORMAT=32-bit_encoded_normal\n\n-Y 1 +X " +
                      std::to_string(codes.size()) + "\n";
    for (uint32_t c : codes) out += be(c, 4);
    return out;
}

TEST(NormalMapReader, DecodesCodes) {
    const std::vector<uint32_t> codes{0, kSecondIsZ, kFirstIsX | kZNeg, 6951u << 18};
    std::unique_ptr<NormalMapReader> r;
    ASSERT_TRUE(NormalMapReader::open(source_of(normal_file("NCOMP=3\n", codes)), {}, &r).ok());
    float n[12];
    ASSERT_TRUE(r->read_normals(0, 1, n).ok());
    for (size_t i = 0; i < codes.size(); ++i) {
        const Vec3 v = decode_direction(int32_t(codes[i]));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(n[3 * i + k], static_cast<float>(v[k]));
    }
    int32_t back[4];
    ASSERT_TRUE(r->read_codes(0, 1, back).ok());
    EXPECT_EQ(back[3], int32_t(6951u << 18));
}

// The reader decodes in bulk, not through decode_direction(): its floats must be those of
// decode_direction() for every component of each field, bit for bit. Every first component with
// every sign and axis pattern, against second components at the ends and middle of their range
// and at random; bit 31 (unused) at random.
TEST(NormalMapReader, NormalsAreDecodeDirectionBitForBit) {
    std::vector<uint32_t> codes;
    std::mt19937 random(3);
    for (uint32_t d1 = 0; d1 < 8192; ++d1)
        for (uint32_t d2 : {0u, 1u, 5792u, 5793u, 8190u, 8191u, uint32_t(random() % 8192)})
            for (uint32_t low = 0; low < 32; low += 1 + d1 % 3)
                codes.push_back(low | d1 << 5 | d2 << 18 |
                                static_cast<uint32_t>(random() & 1u) << 31);
    codes.resize(codes.size() / 256 * 256);
    const int width = 256, height = static_cast<int>(codes.size() / 256);
    std::string file = "#?RADIANCE\nFORMAT=32-bit_encoded_normal\n\n-Y " + std::to_string(height) +
                       " +X " + std::to_string(width) + "\n";
    for (uint32_t c : codes) file += be(c, 4);
    std::unique_ptr<NormalMapReader> r;
    ASSERT_TRUE(NormalMapReader::open(source_of(file), {}, &r).ok());
    std::vector<float> got(codes.size() * 3);
    ASSERT_TRUE(r->read_normals(0, height, got.data()).ok());
    size_t differing = 0;
    for (size_t i = 0; i < codes.size(); ++i) {
        const Vec3 v = decode_direction(int32_t(codes[i]));
        for (int k = 0; k < 3; ++k) {
            const float want = static_cast<float>(v[k]);
            if (std::memcmp(&want, &got[3 * i + k], sizeof want) != 0 && differing++ < 5)
                ADD_FAILURE() << "code " << std::hex << codes[i] << " component " << k;
        }
    }
    EXPECT_EQ(differing, 0u);
}

TEST(NormalMapReader, Refusals) {
    std::unique_ptr<NormalMapReader> r;
    Status s = NormalMapReader::open(source_of(normal_file("NCOMP=1\n", {0}), "n.nrm"), {}, &r);
    EXPECT_EQ(s.error().kind, ErrorKind::BadFormat);
    EXPECT_EQ(s.error().source, "n.nrm");
    const std::string depth = "#?RADIANCE\nFORMAT=16-bit_encoded_depth\n\n-Y 1 +X 1\n\1\2";
    EXPECT_EQ(NormalMapReader::open(source_of(depth), {}, &r).error().kind, ErrorKind::BadFormat);
    std::string short_file = normal_file("", {1, 2});
    short_file.pop_back();
    s = NormalMapReader::open(source_of(short_file), {}, &r);
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated);
    EXPECT_EQ(s.error().offset, int64_t(short_file.size()) - 7);
}

TEST(NormalMapWriter, WritesWhatRcodeNormWrites) {
    InfoHeader h;
    h.add_line("rtrace -on");
    h.add_line("NCOLS=4");
    h.add_line("BigEndian=0");
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.nrm");
    std::unique_ptr<NormalMapWriter> w;
    ASSERT_TRUE(
        NormalMapWriter::open(sink.get(), h, Resolution{kStandardOrientation, 2, 1}, {}, &w).ok());
    const float normals[6] = {0, 0, 2, -3, 0, 4};
    ASSERT_TRUE(w->write_normals(1, normals).ok());
    ASSERT_TRUE(w->finish().ok());
    // 11 + 11 + 28 bytes of text end at 50; two more for the newlines make 52: no padding.
    const std::string head =
        "#?RADIANCE\nrtrace -on\nFORMAT=32-bit_encoded_normal\n\n-Y        1 +X        2\n";
    ASSERT_EQ(text_of(bytes).substr(0, head.size()), head);
    EXPECT_EQ(text_of(bytes).substr(head.size()),
              be(uint32_t(encode_direction({0, 0, 1})), 4) +
                  be(uint32_t(encode_direction({-0.6, 0, 0.8})), 4));
    // One line more of three bytes ("ab\n") and the FORMAT line is padded by one space.
    h.add_line("ab");
    bytes.clear();
    ASSERT_TRUE(
        NormalMapWriter::open(sink.get(), h, Resolution{kStandardOrientation, 2, 1}, {}, &w).ok());
    EXPECT_NE(text_of(bytes).find("FORMAT=32-bit_encoded_normal \n\n"), std::string::npos);
}

}  // namespace
}  // namespace radiance
