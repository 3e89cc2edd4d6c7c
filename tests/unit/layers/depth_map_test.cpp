// SPDX-License-Identifier: Apache-2.0
// Encoded depth maps: the codec's values worked out by hand from the format spec, the layout of
// what the writer writes, and what the reader refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "layer_test_util.hpp"
#include "radiance/depth_map.hpp"

namespace radiance {
namespace {

using test::be;
using test::source_of;
using test::text_of;

TEST(DepthCodec, CodesFromTheSpec) {
    EXPECT_EQ(depth_to_code(0, 1), -32768);
    EXPECT_EQ(depth_to_code(-5, 1), -32768);
    EXPECT_EQ(depth_to_code(NAN, 1), -32768);
    // (int)(32767 * 0.5 - 32768.999) = (int)(-16385.499)
    EXPECT_EQ(depth_to_code(0.5, 1), -16385);
    EXPECT_EQ(depth_to_code(1, 1), -1);  // (int)(-1.999)
    // beyond the reference: (int)(32768.001 - 32768 / 2) - 1
    EXPECT_EQ(depth_to_code(2, 1), 16383);
    EXPECT_EQ(depth_to_code(5, 2.5), 16383);
    EXPECT_EQ(depth_to_code(INFINITY, 1), 32767);
    EXPECT_EQ(depth_to_code(1e300, 1), 32767);
}

TEST(DepthCodec, DepthsFromTheSpec) {
    EXPECT_EQ(code_to_depth(-32768, 1), 0);
    EXPECT_EQ(code_to_depth(32767, 1), kInfiniteDepth);
    EXPECT_EQ(code_to_depth(-16385, 1), 1 * (32768.5 - 16385) * (1. / 32767.));
    EXPECT_EQ(code_to_depth(-1, 2.5), 2.5 * 32768. / 32767.5);
    EXPECT_EQ(code_to_depth(16383, 1), 32768. / (32766.5 - 16383));
}

TEST(DepthCodec, EveryCodeDecodesToADepthThatEncodesBack) {
    // Radiance's decode lands inside each code's interval, so encoding it gives the code again.
    for (double ref : {1.0, 2.5, 0.125, 3.7})
        for (int c = -32768; c < 32768; ++c)
            ASSERT_EQ(depth_to_code(code_to_depth(c, ref), ref), c) << "ref " << ref;
}

TEST(DepthCodec, ReferenceDepthIsTheLeadingNumber) {
    double d = 0;
    ASSERT_TRUE(parse_reference_depth("2.5/m", &d).ok());
    EXPECT_EQ(d, 2.5);
    ASSERT_TRUE(parse_reference_depth("1/meter", &d).ok());
    EXPECT_EQ(d, 1);
    ASSERT_TRUE(parse_reference_depth(" 7", &d).ok());
    EXPECT_EQ(d, 7);
    for (const char* bad : {"meter", "0/m", "-1/m", "", "inf", "nan"})
        EXPECT_EQ(parse_reference_depth(bad, &d).error().kind, ErrorKind::BadHeader) << bad;
}

// A 3x2 map with the given header lines and codes.
std::string depth_file(const std::string& lines, const std::vector<int>& codes,
                       const std::string& resolution = "-Y 2 +X 3\n") {
    std::string out = "#?RADIANCE\n" + lines + "FORMAT=16-bit_encoded_depth\n\n" + resolution;
    for (int c : codes) out += be(static_cast<uint16_t>(c), 2);
    return out;
}

TEST(DepthMapReader, DecodesCodesAndKeepsTheHeader) {
    const std::vector<int> codes{-32768, -16385, -1, 16383, 32767, 0};
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(
        DepthMapReader::open(source_of(depth_file("oconv x\nREFDEPTH=2.5/m  \n", codes)), {}, &r)
            .ok());
    EXPECT_EQ(r->reference_depth_text(), "2.5/m");
    EXPECT_TRUE(r->has_reference_depth());
    EXPECT_EQ(r->reference_depth(), 2.5);
    EXPECT_TRUE(r->has_resolution_line());
    EXPECT_EQ(r->resolution(), (Resolution{kStandardOrientation, 3, 2}));
    EXPECT_EQ(r->header().lines()[0], "oconv x");
    std::vector<int16_t> got(6);
    ASSERT_TRUE(r->read_codes(0, 2, got.data()).ok());
    for (size_t i = 0; i < codes.size(); ++i) EXPECT_EQ(got[i], codes[i]);
    std::vector<float> depths(6);
    ASSERT_TRUE(r->read_depths(0, 2, depths.data()).ok());
    for (size_t i = 0; i < codes.size(); ++i)
        EXPECT_EQ(depths[i], static_cast<float>(code_to_depth(codes[i], 2.5))) << i;
    // Any range, in any order.
    float second_row[3];
    ASSERT_TRUE(r->read_depths(1, 2, second_row).ok());
    EXPECT_EQ(std::memcmp(second_row, depths.data() + 3, sizeof second_row), 0);
    EXPECT_EQ(r->read_depths(1, 3, depths.data()).error().kind, ErrorKind::InvalidArgument);
}

TEST(DepthMapReader, WithoutReferenceDepthRadiancesDefaultOfOne) {
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(DepthMapReader::open(source_of(depth_file("", {0, 0, 0, 0, 0, 0})), {}, &r).ok());
    EXPECT_FALSE(r->has_reference_depth());
    EXPECT_EQ(r->reference_depth_text(), "1");
    EXPECT_EQ(r->reference_depth(), 1);
}

TEST(DepthMapReader, SizeFromNrowsAndNcolsWithoutResolutionLine) {
    // rcode_depth -Ho output with NROWS/NCOLS added afterwards: the codes follow the header.
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(DepthMapReader::open(
                    source_of(depth_file("NROWS=2\nNCOLS=3\n", {1, 2, 3, 4, 5, 6}, "")), {}, &r)
                    .ok());
    EXPECT_FALSE(r->has_resolution_line());
    EXPECT_EQ(r->resolution(), (Resolution{kStandardOrientation, 3, 2}));
    int16_t codes[6];
    ASSERT_TRUE(r->read_codes(0, 2, codes).ok());
    EXPECT_EQ(codes[5], 6);
}

TEST(DepthMapReader, WorldPositionsFromTheView) {
    // A parallel view 3 wide and 2 high looking along +y: pixel centres sit on a grid in x and z.
    const std::string view = "VIEW= -vtl -vp 0 0 0 -vd 0 1 0 -vu 0 0 1 -vh 3 -vv 2\n";
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(
        DepthMapReader::open(
            source_of(depth_file(view + "REFDEPTH=1\n", {-1, -1, -1, -1, 32767, -32768})), {}, &r)
            .ok());
    ASSERT_TRUE(r->world_position_status().ok());
    float p[18];
    ASSERT_TRUE(r->read_world_positions(0, 2, p).ok());
    const float d = static_cast<float>(code_to_depth(-1, 1));
    // Top row first: z = +0.5; x = -1, 0, 1.
    EXPECT_EQ(p[0], -1.0f);
    EXPECT_EQ(p[1], d);
    EXPECT_EQ(p[2], 0.5f);
    EXPECT_EQ(p[6], 1.0f);
    EXPECT_EQ(p[11], -0.5f);
    // Infinite depth gives the view point; zero depth the pixel's own origin.
    EXPECT_EQ(p[12], 0.0f);
    EXPECT_EQ(p[13], 0.0f);
    EXPECT_EQ(p[14], 0.0f);
    EXPECT_EQ(p[15], 1.0f);
    EXPECT_EQ(p[16], 0.0f);
}

TEST(DepthMapReader, WorldPositionsNeedAUsableView) {
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(DepthMapReader::open(source_of(depth_file("", {0, 0, 0, 0, 0, 0})), {}, &r).ok());
    float p[18];
    Status s = r->read_world_positions(0, 2, p);
    EXPECT_EQ(s.error().kind, ErrorKind::Unsupported);
    EXPECT_EQ(s.error().source, "map");
    ASSERT_TRUE(
        DepthMapReader::open(source_of(depth_file("VIEW= -vh 300\n", {0, 0, 0, 0, 0, 0})), {}, &r)
            .ok());
    EXPECT_NE(r->world_position_status().error().message.find("illegal horizontal view size"),
              std::string::npos);
    ASSERT_TRUE(DepthMapReader::open(
                    source_of(depth_file("VIEW= -vh 30\nSAMP360=1\n", {0, 0, 0, 0, 0, 0})), {}, &r)
                    .ok());
    EXPECT_FALSE(r->world_position_status().ok());
}

TEST(DepthMapReader, RefusesWhatRadianceRefusesNamingTheByte) {
    struct Case {
        std::string file;
        ErrorKind kind;
        int64_t offset;
    };
    const std::vector<int> six{0, 0, 0, 0, 0, 0};
    const std::string other = "#?RADIANCE\nFORMAT=32-bit_encoded_normal\n\n-Y 2 +X 3\n";
    for (const Case& c : {
             Case{other, ErrorKind::BadFormat, 11},
             Case{depth_file("NCOMP=3\n", six), ErrorKind::BadFormat, 11},
             Case{depth_file("REFDEPTH=0/m\n", six), ErrorKind::BadHeader, 11},
             Case{depth_file("", {0, 0, 0, 0, 0}), ErrorKind::Truncated, 50},
             Case{depth_file("", six, "-Y 2 +X\n"), ErrorKind::BadResolution, 40},
             Case{depth_file("", six, "-Y 200000 +X 200000\n"), ErrorKind::TooLarge, 40},
             Case{"#?RADIANCE\nFORMAT=16-bit_encoded_depth\n", ErrorKind::Truncated, 39},
         }) {
        std::unique_ptr<DepthMapReader> r;
        Status s = DepthMapReader::open(source_of(c.file, "bad.dpt"), {}, &r);
        ASSERT_FALSE(s.ok()) << c.file;
        EXPECT_EQ(s.error().kind, c.kind) << s.describe();
        EXPECT_EQ(s.error().source, "bad.dpt");
        if (c.offset >= 0) {
            EXPECT_EQ(s.error().offset, c.offset) << s.describe();
        }
    }
    // The limits are the pictures': fewer pixels allowed, the same file refused.
    LayerReaderOptions small;
    small.limits.max_image_bytes = 5 * 4;
    std::unique_ptr<DepthMapReader> r;
    EXPECT_EQ(DepthMapReader::open(source_of(depth_file("", six)), small, &r).error().kind,
              ErrorKind::TooLarge);
}

TEST(DepthMapWriter, WritesWhatRcodeDepthWrites) {
    InfoHeader h;
    h.add_line("oconv scene.rad");
    h.add_line("NCOMP=1");
    h.add_line("REFDEPTH=9/m");
    h.add_line("rcode_depth -d 2.5/m -ff");
    h.set_format("float");
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.dpt");
    std::unique_ptr<DepthMapWriter> w;
    ASSERT_TRUE(
        DepthMapWriter::open(sink.get(), h, "2.5/m", Resolution{kStandardOrientation, 3, 2}, {}, &w)
            .ok());
    const float depths[6] = {0, 1.25f, 2.5f, 5, INFINITY, -1};
    ASSERT_TRUE(w->write_depths(1, depths).ok());
    EXPECT_EQ(w->finish().error().kind, ErrorKind::InvalidArgument);  // one scanline short
    ASSERT_TRUE(w->write_depths(1, depths + 3).ok());
    EXPECT_EQ(w->write_depths(1, depths).error().kind, ErrorKind::InvalidArgument);
    ASSERT_TRUE(w->finish().ok());
    // The header loses NCOMP, the old REFDEPTH and FORMAT; REFDEPTH comes last (FORMAT needs no
    // padding here: the codes start at an even offset already).
    const std::string head =
        "#?RADIANCE\noconv scene.rad\nrcode_depth -d 2.5/m -ff\nREFDEPTH=2.5/m\n"
        "FORMAT=16-bit_encoded_depth\n\n-Y        2 +X        3\n";
    ASSERT_EQ(text_of(bytes).substr(0, head.size()), head);
    EXPECT_EQ(head.size() % 2, 0u);
    std::string codes;
    for (float d : depths) codes += be(static_cast<uint16_t>(depth_to_code(d, 2.5)), 2);
    EXPECT_EQ(text_of(bytes).substr(head.size()), codes);
}

TEST(DepthMapWriter, RefusesABadReferenceDepth) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.dpt");
    std::unique_ptr<DepthMapWriter> w;
    EXPECT_EQ(DepthMapWriter::open(sink.get(), InfoHeader(), "m", Resolution{4, 1, 1}, {}, &w)
                  .error()
                  .kind,
              ErrorKind::BadHeader);
    EXPECT_EQ(
        DepthMapWriter::open(sink.get(), InfoHeader(), "1\nEXPOSURE=2", Resolution{4, 1, 1}, {}, &w)
            .error()
            .kind,
        ErrorKind::InvalidArgument);
}

TEST(DepthMap, WrittenMapsReadBack) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "round.dpt");
    std::unique_ptr<DepthMapWriter> w;
    const Resolution res{kYMajor, 40, 3};  // "+Y 3 +X 40": an orientation kept as written
    ASSERT_TRUE(DepthMapWriter::open(sink.get(), InfoHeader(), "1", res, {}, &w).ok());
    std::vector<float> depths(120);
    for (size_t i = 0; i < depths.size(); ++i) depths[i] = 0.01f * float(i * i);
    ASSERT_TRUE(w->write_depths(3, depths.data()).ok());
    ASSERT_TRUE(w->finish().ok());
    std::unique_ptr<DepthMapReader> r;
    ASSERT_TRUE(DepthMapReader::open(source_of(text_of(bytes)), {}, &r).ok());
    EXPECT_EQ(r->resolution(), res);
    std::vector<float> back(120);
    ASSERT_TRUE(r->read_depths(0, 3, back.data()).ok());
    for (size_t i = 0; i < depths.size(); ++i)
        EXPECT_EQ(back[i], static_cast<float>(code_to_depth(depth_to_code(depths[i], 1), 1)));
}

}  // namespace
}  // namespace radiance
