// SPDX-License-Identifier: Apache-2.0
// Writing headers the way Radiance's programs do (spec A.2 "Written as" column, and the rpict
// header shown under "Header as written by real tools").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "header_test_util.hpp"

namespace radiance {
namespace {

std::string only_line(const InfoHeader& h) {
    EXPECT_EQ(h.lines().size(), 1u);
    return h.lines().empty() ? std::string() : h.lines().back();
}

TEST(HeaderWrite, VariablesInRadiancesPrintfLayouts) {
    {
        InfoHeader h;
        h.add_exposure(5.5866e-03);
        EXPECT_EQ(only_line(h), "EXPOSURE=5.5866e-03");
        EXPECT_NEAR(h.exposure(), 5.5866e-03, 1e-15);
    }
    {
        InfoHeader h;
        h.add_colorcorr({1.622440, 0.811220, 0.405610});
        EXPECT_EQ(only_line(h), "COLORCORR= 1.622440 0.811220 0.405610");
    }
    {
        InfoHeader h;
        h.add_pixaspect(4.0 / 3.0);
        EXPECT_EQ(only_line(h), "PIXASPECT=1.333333");
    }
    {
        InfoHeader h;
        h.add_primaries(kStandardPrimaries);
        EXPECT_EQ(only_line(h),
                  "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.3333 0.3333");
    }
    {
        InfoHeader h;
        View v;
        v.position = {0, -6, 1};
        v.horizontal = 40;
        v.vertical = 30;
        h.add_view(v);
        EXPECT_EQ(
            only_line(h),
            "VIEW= -vtv -vp 0 -6 1 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30 -vo 0 -va 0 -vs 0 -vl 0");
        EXPECT_TRUE(h.has_view());
    }
    {
        InfoHeader h;
        h.add_software("RADIANCE 6.0a");
        EXPECT_EQ(only_line(h), "SOFTWARE= RADIANCE 6.0a");
    }
    {
        InfoHeader h;
        h.add_capdate({2026, 12, 13, 23, 2, 39});
        EXPECT_EQ(only_line(h), "CAPDATE= 2026:12:13 23:02:39");
    }
    {
        InfoHeader h;
        h.add_gmt({2026, 1, 2, 3, 4, 5});
        EXPECT_EQ(only_line(h), "GMT= 2026:01:02 03:04:05");
    }
    {
        InfoHeader h;
        h.add_latlong({37.896408, -122.259972});
        EXPECT_EQ(only_line(h), "LATLONG= 37.896408 -122.259972");
    }
    {
        InfoHeader h;
        h.add_frame(7);
        EXPECT_EQ(only_line(h), "FRAME=7");
    }
    {
        InfoHeader h;
        h.add_ncomp(6);
        EXPECT_EQ(only_line(h), "NCOMP=6");
    }
    {
        InfoHeader h;
        h.add_wavelength_splits({780, 588, 480, 380});
        EXPECT_EQ(only_line(h), "WAVELENGTH_SPLITS= 780 588 480 380");
    }
}

TEST(HeaderWrite, SerializeLayout) {
    InfoHeader h;
    h.add_line("oconv scene.rad");
    h.add_exposure(2);
    h.set_format("32-bit_rle_rgbe");
    EXPECT_EQ(h.serialize(),
              "#?RADIANCE\noconv scene.rad\nEXPOSURE=2.0000e+00\nFORMAT=32-bit_rle_rgbe\n\n");
}

TEST(HeaderWrite, FormatLinePaddingAlignsTheData) {
    // Radiance's fputformat(): the data after the empty line starts at a multiple of the element
    // size. "#?RADIANCE\n" is 11 bytes, "FORMAT=" 7 more.
    InfoHeader h;
    h.set_format("float");  // 23 bytes of text and 2 newlines: 25, padded to 28
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nFORMAT=float   \n\n");
    h.set_format("double");  // 26 padded to 32
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nFORMAT=double      \n\n");
    h.set_format("16-bit_encoded_depth");  // 40: even already
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nFORMAT=16-bit_encoded_depth\n\n");
    h.add_line("x");  // 42
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nx\nFORMAT=16-bit_encoded_depth\n\n");
    h.set_format("32-bit_encoded_normal");  // 43 padded to 44
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nx\nFORMAT=32-bit_encoded_normal \n\n");
    // Pictures, ascii and 8- and 24-bit indices are never padded.
    for (const char* format : {"32-bit_rle_rgbe", "32-bit_rle_xyze", "Radiance_spectra", "ascii",
                               "8-bit_indexed_name", "24-bit_indexed_name"}) {
        h.set_format(format);
        EXPECT_EQ(h.serialize(), std::string("#?RADIANCE\nx\nFORMAT=") + format + "\n\n");
    }
    // The position counts from where the header starts in its file.
    h.set_format("double");
    EXPECT_EQ(format_line_padding("double", 13), 1);
    EXPECT_EQ(h.serialize(4), "#?RADIANCE\nx\nFORMAT=double\n\n");
    // The reader takes the padding off again.
    EXPECT_EQ(test::header_of("#?RADIANCE\nFORMAT=float   \n\n").format(), "float");
}

TEST(HeaderWrite, MatrixSizeAndByteOrderLines) {
    InfoHeader h;
    h.add_nrows(2);
    h.add_ncols(3);
    h.add_big_endian(false);
    EXPECT_EQ(h.serialize(), "#?RADIANCE\nNROWS=2\nNCOLS=3\nBigEndian=0\n\n");
    EXPECT_EQ(h.nrows(), std::optional<int>(2));
    EXPECT_EQ(h.big_endian(), std::optional<bool>(false));
}

TEST(ParseNumber, ReadsAsStrtodInTheCLocale) {
    auto parse = [](const std::string& text, double* value, size_t* used) {
        const char* stop = nullptr;
        const bool ok = parse_number(text.data(), text.data() + text.size(), value, &stop);
        *used = static_cast<size_t>(stop - text.data());
        return ok;
    };
    double v = 0;
    size_t used = 0;
    ASSERT_TRUE(parse("  2.5/meter", &v, &used));
    EXPECT_EQ(v, 2.5);
    EXPECT_EQ(used, 5u);
    ASSERT_TRUE(parse("\t+1e-3 7", &v, &used));
    EXPECT_EQ(v, 1e-3);
    EXPECT_EQ(used, 6u);
    ASSERT_TRUE(parse("-0x1p3", &v, &used));
    EXPECT_EQ(v, -8);
    ASSERT_TRUE(parse("1e999", &v, &used));
    EXPECT_EQ(v, HUGE_VAL);
    ASSERT_TRUE(parse("inf", &v, &used));
    EXPECT_TRUE(std::isinf(v));
    EXPECT_FALSE(parse("meter", &v, &used));
    EXPECT_EQ(used, 0u);
    EXPECT_FALSE(parse("   ", &v, &used));
    EXPECT_FALSE(parse(std::string(600, '1'), &v, &used));
    // The end bound is respected: no NUL is needed after the text.
    const char digits[] = {'4', '2', '7'};
    const char* stop = nullptr;
    ASSERT_TRUE(parse_number(digits, digits + 2, &v, &stop));
    EXPECT_EQ(v, 42);
}

TEST(HeaderWrite, SerializeWithoutFormat) {
    InfoHeader h;
    h.add_line("a");
    EXPECT_EQ(h.serialize(), "#?RADIANCE\na\n\n");
}

TEST(HeaderWrite, ParsedHeadersSerializeWithTheirIdAndFormatLast) {
    // The FORMAT line in mid-header (as pfilt leaves it) moves to the end; the identification line
    // the file had (#?RGBE from Walter's rgbe.c) is kept, so a round trip gives back its program.
    InfoHeader h =
        test::header_of("#?RGBE\nFORMAT=32-bit_rle_rgbe\npfilt -e 2\nEXPOSURE=2.0000e+00\n\n");
    EXPECT_EQ(h.serialize(), "#?RGBE\npfilt -e 2\nEXPOSURE=2.0000e+00\nFORMAT=32-bit_rle_rgbe\n\n");
}

TEST(HeaderWrite, SerializeReparsesToTheSameValues) {
    InfoHeader h;
    h.add_line("rpict -vp 1 2 3 -vh 20 scene.oct");
    h.add_exposure(0.25);
    h.add_colorcorr({1.5, 1, 0.5});
    h.add_pixaspect(2);
    h.add_primaries(kXyzPrimaries);
    h.add_ncomp(8);
    h.set_format("Radiance_spectra");
    const std::string text = h.serialize();
    InfoHeader again = test::header_of(text);
    EXPECT_EQ(again.serialize(), text);
    EXPECT_DOUBLE_EQ(again.exposure(), 0.25);
    EXPECT_EQ(again.view().position, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(again.ncomp(), std::optional<int>(8));
    EXPECT_EQ(again.format(), "Radiance_spectra");
}

TEST(FormatNumber, BehavesLikePrintf) {
    EXPECT_EQ(format_number("%.4e", 0.0055866), "5.5866e-03");
    EXPECT_EQ(format_number("%f", 1.0 / 3.0), "0.333333");
    EXPECT_EQ(format_number("%g", 780), "780");
    EXPECT_EQ(format_number("%.7g", -6), "-6");
}

}  // namespace
}  // namespace radiance
