// SPDX-License-Identifier: Apache-2.0
// Reading the information header: id lines, line endings, long lines and where the header ends
// (spec A.2, "Reading (getheader)" and "Identification line").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "header_test_util.hpp"

namespace radiance {
namespace {

using test::header_of;
using test::parse_header_text;

const std::string kRes = "-Y 2 +X 3\n";

TEST(HeaderParse, RadianceIdLinesAndFormat) {
    const std::string text = "#?RADIANCE\noconv scene.rad\nFORMAT=32-bit_rle_rgbe\n\n" + kRes;
    InfoHeader h;
    int64_t end = -1;
    ASSERT_TRUE(parse_header_text(text, &h, &end).ok());
    EXPECT_EQ(h.id_line(), "#?RADIANCE");
    EXPECT_EQ(h.lines(), std::vector<std::string>{"oconv scene.rad"});
    EXPECT_TRUE(h.has_format());
    EXPECT_EQ(h.format(), "32-bit_rle_rgbe");
    EXPECT_EQ(end, static_cast<int64_t>(text.size() - kRes.size()));
}

TEST(HeaderParse, RgbeAndOtherIds) {
    EXPECT_EQ(header_of("#?RGBE\n\n").id_line(), "#?RGBE");
    InfoHeader other = header_of("#?SOME_PROGRAM extra words\nFOO=1\n\n");
    EXPECT_EQ(other.id_line().substr(0, 14), "#?SOME_PROGRAM");
    EXPECT_EQ(other.lines(), std::vector<std::string>{"FOO=1"});
}

TEST(HeaderParse, NoIdLineKeepsTheFirstLineAsHistory) {
    // Radiance before 1994 wrote no id line; pine.hdr in the real corpus starts with "oconv ...".
    InfoHeader h = header_of("oconv pine.rad\nEXPOSURE=2\n\n");
    EXPECT_EQ(h.id_line(), "");
    ASSERT_EQ(h.lines().size(), 2u);
    EXPECT_EQ(h.lines()[0], "oconv pine.rad");
    EXPECT_DOUBLE_EQ(h.exposure(), 2.0);
    EXPECT_FALSE(h.has_format());
    EXPECT_EQ(h.format(), "");
    EXPECT_FALSE(h.warnings().empty()) << "a missing id line is worth a warning";
}

TEST(HeaderParse, CrlfLinesAndCrlfEmptyLine) {
    const std::string text =
        "#?RADIANCE\r\nEXPOSURE=2\r\nFORMAT=32-bit_rle_rgbe\r\n\r\n-Y 2 +X 3\r\n";
    InfoHeader h;
    int64_t end = -1;
    ASSERT_TRUE(parse_header_text(text, &h, &end).ok());
    EXPECT_EQ(h.id_line().substr(0, 10), "#?RADIANCE");
    EXPECT_DOUBLE_EQ(h.exposure(), 2.0);
    EXPECT_EQ(h.format(), "32-bit_rle_rgbe") << "trailing whitespace (\\r) is stripped";
    ASSERT_EQ(h.lines().size(), 1u);
    EXPECT_EQ(h.lines()[0], "EXPOSURE=2\r") << "lines are verbatim, the \\r kept";
    EXPECT_EQ(end, static_cast<int64_t>(text.find("-Y")));
}

TEST(HeaderParse, TabsAreKeptVerbatim) {
    InfoHeader h = header_of("#?RADIANCE\nshingle.pic:\n\tpfilt -x /2 -y /2\n\n");
    ASSERT_EQ(h.lines().size(), 2u);
    EXPECT_EQ(h.lines()[1], "\tpfilt -x /2 -y /2");
}

TEST(HeaderParse, LinesOfAnyLengthStayWhole) {
    // Radiance's getheader reads 2047-byte pieces; the line as a whole must survive.
    for (size_t len : {127u, 128u, 2045u, 2046u, 2047u, 2048u, 5000u, 100000u}) {
        std::string line(len, 'a');
        line[0] = 'x';
        line[len - 1] = 'z';
        InfoHeader h = header_of("#?RADIANCE\n" + line + "\nEXPOSURE=3\n\n");
        ASSERT_EQ(h.lines().size(), 2u) << len;
        EXPECT_EQ(h.lines()[0], line) << len;
        EXPECT_DOUBLE_EQ(h.exposure(), 3.0) << len;
    }
}

TEST(HeaderParse, LongLineFollowedByNewlineAtPieceBoundaryDoesNotEndTheHeader) {
    // A leftover piece starting with '\n' must not be taken for the empty line.
    std::string line(2046, 'b');
    InfoHeader h;
    int64_t end = -1;
    const std::string text = "#?RADIANCE\n" + line + "\nLAST=1\n\n" + kRes;
    ASSERT_TRUE(parse_header_text(text, &h, &end).ok());
    ASSERT_EQ(h.lines().size(), 2u);
    EXPECT_EQ(h.lines()[1], "LAST=1");
    EXPECT_EQ(end, static_cast<int64_t>(text.size() - kRes.size()));
}

TEST(HeaderParse, EmptyHeaderRightAfterId) {
    int64_t end = -1;
    InfoHeader h;
    ASSERT_TRUE(parse_header_text("#?RADIANCE\n\n" + kRes, &h, &end).ok());
    EXPECT_TRUE(h.lines().empty());
    EXPECT_EQ(end, 12);
}

TEST(HeaderParse, StartsAtTheGivenOffset) {
    const std::string first = "#?RADIANCE\nFRAME=1\n\n";
    const std::string text = "garbage" + first;
    auto src = memory_source(text.data(), text.size(), "frames");
    InfoHeader h;
    int64_t end = -1;
    ASSERT_TRUE(read_info_header(*src, 7, &h, &end).ok());
    ASSERT_TRUE(h.frame().has_value());
    EXPECT_EQ(*h.frame(), 1);
    EXPECT_EQ(end, static_cast<int64_t>(text.size()));
}

TEST(HeaderParse, NonPrintableFirstByteIsNotRadiance) {
    InfoHeader h;
    Status s = parse_header_text(std::string("\x89PNG\r\n\x1a\n\n", 9), &h);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::BadHeader);
    EXPECT_NE(s.describe().find("header.hdr"), std::string::npos) << s.describe();
}

TEST(HeaderParse, EmptyInputIsAnError) {
    InfoHeader h;
    EXPECT_FALSE(parse_header_text("", &h).ok());
}

TEST(HeaderParse, MissingEmptyLineIsTruncated) {
    InfoHeader h;
    Status s = parse_header_text("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n-Y 2 +X 3", &h);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated);
    EXPECT_NE(s.describe().find("header.hdr"), std::string::npos) << s.describe();
    EXPECT_GE(s.error().offset, 0);
}

TEST(HeaderParse, OversizedHeaderIsRefused) {
    HeaderLimits limits;
    limits.max_bytes = 1000;
    std::string text = "#?RADIANCE\n";
    while (text.size() < 5000) text += "a history line that goes on\n";
    text += "\n";
    InfoHeader h;
    Status s = parse_header_text(text, &h, nullptr, limits);
    ASSERT_FALSE(s.ok());
    // A header within the limit still parses with the same limits.
    EXPECT_TRUE(parse_header_text("#?RADIANCE\nA=1\n\n", &h, nullptr, limits).ok());
}

TEST(HeaderParse, EndlessLineIsRefusedNotBuffered) {
    HeaderLimits limits;
    limits.max_bytes = 4096;
    std::string text = "#?RADIANCE\n" + std::string(100000, 'q');
    InfoHeader h;
    EXPECT_FALSE(parse_header_text(text, &h, nullptr, limits).ok());
}

TEST(HeaderParse, FormatLinesAreHeldApartAndTheLastWins) {
    // pfilt leaves the input's FORMAT mid-header (pfilt_exposure.hdr); checkheader keeps the last.
    InfoHeader h = header_of(
        "#?RADIANCE\nFORMAT=32-bit_rle_xyze\npfilt -1 -e 2\nFORMAT=32-bit_rle_rgbe   \n\n");
    EXPECT_EQ(h.format(), "32-bit_rle_rgbe");
    EXPECT_EQ(h.lines(), std::vector<std::string>{"pfilt -1 -e 2"});
    EXPECT_EQ(h.history(), std::vector<std::string>{"pfilt -1 -e 2"});
}

TEST(HeaderParse, FormatValueSkipsLeadingSpaces) {
    EXPECT_EQ(header_of("#?RADIANCE\nFORMAT=  Radiance_spectra\n\n").format(), "Radiance_spectra");
}

TEST(HeaderParse, UnknownLinesVerbatimAndInOrder) {
    const std::vector<std::string> history = {
        "oconv scene.rad", "GAMMA=2.2", "SAMP360=5", "  indented comment", "# Rust HDR encoder",
        "EXPOSURE =3",  // a space before '=' is not the EXPOSURE variable
        "exposure=4",   // variable names are case-sensitive
    };
    std::string text = "#?RADIANCE\n";
    for (size_t i = 0; i < history.size(); ++i) {
        text += history[i] + "\n";
        if (i == 2) text += "EXPOSURE=2\n";
    }
    text += "\n";
    InfoHeader h = header_of(text);
    EXPECT_EQ(h.history(), history);
    EXPECT_EQ(h.lines().size(), history.size() + 1);
    EXPECT_EQ(h.lines()[3], "EXPOSURE=2");
    EXPECT_DOUBLE_EQ(h.exposure(), 2.0);
}

}  // namespace
}  // namespace radiance
