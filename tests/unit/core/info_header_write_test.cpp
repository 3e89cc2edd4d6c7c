// SPDX-License-Identifier: Apache-2.0
// Writing headers the way Radiance's programs do (spec A.2 "Written as" column, and the rpict
// header shown under "Header as written by real tools").
#include <gtest/gtest.h>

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

TEST(HeaderWrite, SerializeWithoutFormat) {
    InfoHeader h;
    h.add_line("a");
    EXPECT_EQ(h.serialize(), "#?RADIANCE\na\n\n");
}

TEST(HeaderWrite, ParsedHeadersSerializeWithRadianceIdAndFormatLast) {
    // The FORMAT line in mid-header (as pfilt leaves it) moves to the end; other ids become
    // #?RADIANCE, as every Radiance writer does.
    InfoHeader h =
        test::header_of("#?RGBE\nFORMAT=32-bit_rle_rgbe\npfilt -e 2\nEXPOSURE=2.0000e+00\n\n");
    EXPECT_EQ(h.serialize(),
              "#?RADIANCE\npfilt -e 2\nEXPOSURE=2.0000e+00\nFORMAT=32-bit_rle_rgbe\n\n");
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
