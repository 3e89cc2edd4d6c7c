// SPDX-License-Identifier: Apache-2.0
// The known header variables and Radiance's rules for repeated lines (spec A.2, "Variables"):
// EXPOSURE, COLORCORR and PIXASPECT multiply, VIEW options accumulate (stored rpict/rvu command
// lines included), the others take their last value.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "header_test_util.hpp"

namespace radiance {
namespace {

using test::header_of;

TEST(HeaderVariables, DefaultsWhenAbsent) {
    InfoHeader h = header_of("#?RADIANCE\n\n");
    EXPECT_DOUBLE_EQ(h.exposure(), 1.0);
    EXPECT_FALSE(h.has_exposure());
    EXPECT_EQ(h.colorcorr(), (std::array<double, 3>{1, 1, 1}));
    EXPECT_FALSE(h.has_colorcorr());
    EXPECT_DOUBLE_EQ(h.pixaspect(), 1.0);
    EXPECT_FALSE(h.has_pixaspect());
    EXPECT_FALSE(h.primaries().has_value());
    EXPECT_FALSE(h.has_view());
    EXPECT_EQ(h.view(), View());
    EXPECT_FALSE(h.software().has_value());
    EXPECT_FALSE(h.capdate().has_value());
    EXPECT_FALSE(h.gmt().has_value());
    EXPECT_FALSE(h.latlong().has_value());
    EXPECT_FALSE(h.frame().has_value());
    EXPECT_FALSE(h.ncomp().has_value());
    EXPECT_FALSE(h.wavelength_splits().has_value());
    EXPECT_FALSE(h.nrows().has_value());
    EXPECT_FALSE(h.ncols().has_value());
    EXPECT_FALSE(h.big_endian().has_value());
}

TEST(HeaderVariables, MatrixSizeAndByteOrder) {
    // As rmtxop and rcode_depth read them: atoi for the sizes, '1' first for big-endian.
    InfoHeader h = header_of("#?RADIANCE\nNROWS=2\nNCOLS= 3x\nBigEndian=1\n\n");
    EXPECT_EQ(h.nrows(), std::optional<int>(2));
    EXPECT_EQ(h.ncols(), std::optional<int>(3));
    EXPECT_EQ(h.big_endian(), std::optional<bool>(true));
    EXPECT_EQ(header_of("#?RADIANCE\nBigEndian=0\n\n").big_endian(), std::optional<bool>(false));
    EXPECT_EQ(header_of("#?RADIANCE\nBigEndian= 10\n\n").big_endian(), std::optional<bool>(true));
    EXPECT_EQ(header_of("#?RADIANCE\nBigEndian=yes\n\n").big_endian(), std::optional<bool>(false));
    InfoHeader bad = header_of("#?RADIANCE\nNROWS=many\nNCOLS=-4\n\n");
    EXPECT_FALSE(bad.nrows().has_value());
    EXPECT_EQ(bad.ncols(), std::optional<int>(-4));  // the readers judge the value
    EXPECT_EQ(bad.warnings().size(), 1u);
}

TEST(HeaderVariables, ExposureIsTheProductOfAllLines) {
    // Earth128.pic in the real corpus has three EXPOSURE lines; pfilt twice wrote two.
    InfoHeader h =
        header_of("#?RADIANCE\nEXPOSURE=1.7825e+00\npfilt\nEXPOSURE=2.4992e-01\nEXPOSURE= 4\n\n");
    EXPECT_TRUE(h.has_exposure());
    EXPECT_NEAR(h.exposure(), 1.7825 * 0.24992 * 4, 1e-12);
}

TEST(HeaderVariables, ColorcorrIsThePerChannelProduct) {
    InfoHeader h =
        header_of("#?RADIANCE\nCOLORCORR= 1.622440 0.811220 0.405610\nCOLORCORR= 2 4 0.5\n\n");
    EXPECT_TRUE(h.has_colorcorr());
    EXPECT_NEAR(h.colorcorr()[0], 1.622440 * 2, 1e-12);
    EXPECT_NEAR(h.colorcorr()[1], 0.811220 * 4, 1e-12);
    EXPECT_NEAR(h.colorcorr()[2], 0.405610 * 0.5, 1e-12);
}

TEST(HeaderVariables, PixaspectIsTheProduct) {
    InfoHeader h = header_of("#?RADIANCE\nPIXASPECT=0.5\nPIXASPECT=1.333333\n\n");
    EXPECT_TRUE(h.has_pixaspect());
    EXPECT_NEAR(h.pixaspect(), 0.5 * 1.333333, 1e-12);
}

TEST(HeaderVariables, PrimariesLastWins) {
    InfoHeader h = header_of(
        "#?RADIANCE\n"
        "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.3333 0.3333\n"
        "PRIMARIES= 0.6400 0.3300 0.3000 0.6000 0.1500 0.0600 0.3127 0.3290\n\n");
    ASSERT_TRUE(h.primaries().has_value());
    const Chromaticities want{0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290};
    for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ((*h.primaries())[i], want[i]) << i;
}

TEST(HeaderVariables, ViewLinesAccumulate) {
    InfoHeader h = header_of(
        "#?RADIANCE\n"
        "VIEW= -vtv -vp 0 -6 1 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30 -vo 0 -va 0 -vs 0 -vl 0\n"
        "VIEW= -vh 50 -vs 0.25\n"
        "VIEW= -vta\n\n");
    EXPECT_TRUE(h.has_view());
    const View& v = h.view();
    EXPECT_EQ(v.type, 'a');
    EXPECT_EQ(v.position, (std::array<double, 3>{0, -6, 1}));
    EXPECT_DOUBLE_EQ(v.horizontal, 50);
    EXPECT_DOUBLE_EQ(v.vertical, 30);
    EXPECT_DOUBLE_EQ(v.shift, 0.25);
}

TEST(HeaderVariables, ViewLineSkipsItsFirstWordAsRadianceDoes) {
    // Radiance scans a view line from its second word on, so "VIEW=-vh 33" loses the -vh
    // (checked with rpict -vf, which then reports -vh 45 -vv 44).
    InfoHeader h = header_of("#?RADIANCE\nVIEW=-vh 33 -vv 44\n\n");
    EXPECT_DOUBLE_EQ(h.view().horizontal, 45);
    EXPECT_DOUBLE_EQ(h.view().vertical, 44);
    InfoHeader tab = header_of("#?RADIANCE\nVIEW=\t-vh 12\n\n");
    EXPECT_DOUBLE_EQ(tab.view().horizontal, 12);
}

TEST(HeaderVariables, RenderingCommandLinesContributeViewOptions) {
    // render.hdr's history: the rpict line carries the view, later VIEW= lines refine it.
    InfoHeader h = header_of(
        "#?RADIANCE\noconv scene.rad\n"
        "rpict -vp 0 -6 1 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30 -x 32 -y 24 -ab 0\n\n");
    EXPECT_EQ(h.view().position, (std::array<double, 3>{0, -6, 1}));
    EXPECT_DOUBLE_EQ(h.view().horizontal, 40);
    EXPECT_DOUBLE_EQ(h.view().vertical, 30);

    InfoHeader h2 = header_of(
        "#?RADIANCE\n/usr/local/bin/rvu -vtl -vh 12\nrpiece -vv 7\npinterp -vp 1 2 3\n"
        "VIEW= -vh 13\nrview -vl 0.5\n\n");
    EXPECT_EQ(h2.view().type, 'l');
    EXPECT_DOUBLE_EQ(h2.view().horizontal, 13);
    EXPECT_DOUBLE_EQ(h2.view().vertical, 7);
    EXPECT_EQ(h2.view().position, (std::array<double, 3>{1, 2, 3}));
    EXPECT_DOUBLE_EQ(h2.view().lift, 0.5);
}

TEST(HeaderVariables, OtherCommandLinesAreNotViews) {
    InfoHeader h = header_of("#?RADIANCE\noconv -vh 10 scene.rad\nmyrpict -vh 11\n\n");
    EXPECT_DOUBLE_EQ(h.view().horizontal, 45);
    EXPECT_EQ(h.history().size(), 2u);
}

TEST(HeaderVariables, LastValueVariables) {
    InfoHeader h = header_of(
        "#?RADIANCE\n"
        "SOFTWARE= RADIANCE 5.4\nSOFTWARE= RADIANCE 6.0a\n"
        "CAPDATE= 2020:01:02 03:04:05\nCAPDATE= 2026:12:13 23:02:39\n"
        "GMT= 2026:12:13 22:02:39\n"
        "LATLONG= 37.896408 -122.259972\n"
        "FRAME=3\nFRAME=12\n"
        "NCOMP=3\nNCOMP=6\n"
        "WAVELENGTH_SPLITS= 830 588 480 360\n\n");
    ASSERT_TRUE(h.software().has_value());
    EXPECT_EQ(*h.software(), "RADIANCE 6.0a");
    ASSERT_TRUE(h.capdate().has_value());
    EXPECT_EQ(*h.capdate(), (CalendarTime{2026, 12, 13, 23, 2, 39}));
    ASSERT_TRUE(h.gmt().has_value());
    EXPECT_EQ(h.gmt()->to_string(), "2026:12:13 22:02:39");
    ASSERT_TRUE(h.latlong().has_value());
    EXPECT_DOUBLE_EQ(h.latlong()->latitude, 37.896408);
    EXPECT_DOUBLE_EQ(h.latlong()->longitude, -122.259972);
    EXPECT_EQ(h.frame(), std::optional<int>(12));
    EXPECT_EQ(h.ncomp(), std::optional<int>(6));
    ASSERT_TRUE(h.wavelength_splits().has_value());
    EXPECT_EQ(*h.wavelength_splits(), (std::array<double, 4>{830, 588, 480, 360}));
    EXPECT_TRUE(h.history().empty());
}

TEST(HeaderVariables, IncompletePrimariesOrSplitsDoNotCount) {
    // Both need every number to parse.
    InfoHeader h =
        header_of("#?RADIANCE\nPRIMARIES= 0.64 0.33 0.29\nWAVELENGTH_SPLITS= 780 588\n\n");
    EXPECT_FALSE(h.primaries().has_value());
    EXPECT_FALSE(h.wavelength_splits().has_value());
}

// Photoshop writes "PRIMARIES=0 0 0 0 0 0 0 0" for unspecified primaries (three_blouberg_sunrise
// of the real corpus); such a picture must read exactly like one without the line, with a warning.
TEST(HeaderVariables, DegeneratePrimariesCountAsAbsent) {
    const char* degenerate[] = {
        "PRIMARIES=0 0 0 0 0 0 0 0",                                         // Photoshop
        "PRIMARIES= 0.1 0.1 0.2 0.2 0.3 0.3 0.3333 0.3333",                  // on one line
        "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.3333 0",     // white y = 0
        "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.465 0.465",  // white on R-G
        "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 nan 0.3333",   // not finite
        "PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.3333 inf",   // not finite
    };
    for (const char* line : degenerate) {
        // After a valid line too: the last line is the one that counts, and it says "unknown".
        InfoHeader h = header_of(std::string("#?RADIANCE\n") +
                                 "PRIMARIES= 0.6400 0.3300 0.3000 0.6000 0.1500 0.0600 0.3127 "
                                 "0.3290\n" +
                                 line + "\n\n");
        EXPECT_FALSE(h.primaries().has_value()) << line;
        ASSERT_EQ(h.warnings().size(), 1u) << line;
        EXPECT_NE(h.warnings()[0].find("PRIMARIES="), std::string::npos) << h.warnings()[0];
        EXPECT_NE(h.warnings()[0].find("ignored"), std::string::npos) << h.warnings()[0];
        EXPECT_EQ(h.lines().size(), 2u) << "the lines stay in the header: " << line;
    }
    EXPECT_NE(
        header_of("#?RADIANCE\nPRIMARIES=0 0 0 0 0 0 0 0\n\n").warnings()[0].find("Photoshop"),
        std::string::npos);
}

TEST(HeaderVariables, PrimariesOfRealSpacesAreKept) {
    const Chromaticities spaces[] = {
        kStandardPrimaries,
        kXyzPrimaries,                                                 // blue at (0, 0)
        {0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290},          // Rec. 709
        {0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3101, 0.3162},          // ra_tiff's illuminant C
        {0.7347, 0.2653, 0, 1, 0.0001, -0.077, 0.32168, 0.33767},      // ACES AP0 (blue y < 0)
        {0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767},  // ACES AP1
    };
    for (const Chromaticities& c : spaces) EXPECT_FALSE(degenerate_chromaticities(c)) << c[0];
}

TEST(HeaderVariables, ZeroExposureCountsAsAbsent) {
    // FreeImage and Photoshop write EXPOSURE=0; dividing by it would make every pixel infinite.
    InfoHeader h = header_of("#?RADIANCE\nEXPOSURE=0\nEXPOSURE= 0.000000e+00\n\n");
    EXPECT_FALSE(h.has_exposure());
    EXPECT_EQ(h.exposure(), 1.0);
    EXPECT_EQ(h.warnings().size(), 2u);
    EXPECT_EQ(h.lines().size(), 2u);
}

TEST(HeaderVariables, AddLineDerivesAndRemoveVariableResets) {
    InfoHeader h;
    h.add_line("EXPOSURE=2");
    h.add_line("history");
    h.add_line("EXPOSURE=3");
    EXPECT_DOUBLE_EQ(h.exposure(), 6.0);
    h.remove_variable("EXPOSURE");
    EXPECT_DOUBLE_EQ(h.exposure(), 1.0);
    EXPECT_FALSE(h.has_exposure());
    EXPECT_EQ(h.lines(), std::vector<std::string>{"history"});
}

TEST(HeaderVariables, LineOffsetsFollowTheLines) {
    // "#?RADIANCE\n" is 11 bytes, "first\n" 6, "REFDEPTH=2/m\n" 13, "FORMAT=x\n" 9.
    InfoHeader h = header_of("#?RADIANCE\nfirst\nREFDEPTH=2/m\nFORMAT=x\nNCOMP=1\nlast\n\n");
    EXPECT_EQ(h.variable_offset("REFDEPTH"), 17);
    EXPECT_EQ(h.variable_offset("NCOMP"), 39);
    EXPECT_EQ(h.variable_offset("NROWS"), -1);
    EXPECT_EQ(h.format_offset(), 30);
    h.remove_variable("REFDEPTH");
    EXPECT_EQ(h.lines(), (std::vector<std::string>{"first", "NCOMP=1", "last"}));
    EXPECT_EQ(h.line_offset(0), 11);
    EXPECT_EQ(h.line_offset(1), 39);
    EXPECT_EQ(h.variable_offset("NCOMP"), 39);
    h.add_line("NCOMP=3");  // a line not read from a file has no offset
    EXPECT_EQ(h.variable_offset("NCOMP"), -1);
}

TEST(CalendarTime, ParseAndPrint) {
    auto t = CalendarTime::parse("2026:12:13 23:02:39");
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(*t, (CalendarTime{2026, 12, 13, 23, 2, 39}));
    EXPECT_EQ((CalendarTime{2001, 2, 3, 4, 5, 6}).to_string(), "2001:02:03 04:05:06");
    EXPECT_FALSE(CalendarTime::parse("yesterday").has_value());
}

}  // namespace
}  // namespace radiance
