// SPDX-License-Identifier: Apache-2.0
// What pixel values mean: chromaticities by pixel format (spec A.2: PRIMARIES or the standard
// set; XYZE is CIE XYZ whatever PRIMARIES says), white luminance 179/EXPOSURE (RGB) and
// 1/EXPOSURE (XYZ), and the factors that undo EXPOSURE and COLORCORR, worked out by hand here.
#include <gtest/gtest.h>

#include <cfloat>

#include "radiance/pixel_values.hpp"

namespace radiance {
namespace {

const PixelFormat kRgb{ColourModel::Rgb, 3};
const PixelFormat kXyz{ColourModel::Xyz, 3};
const PixelFormat kSpectral5{ColourModel::Spectral, 5};

InfoHeader header_of(std::initializer_list<const char*> lines) {
    InfoHeader h;
    for (const char* line : lines) h.add_line(line);
    return h;
}

TEST(PixelValues, ChromaticitiesByFormat) {
    const Chromaticities standard{0.640, 0.330, 0.290, 0.600, 0.150, 0.060, 1.0 / 3, 1.0 / 3};
    const Chromaticities xyz{1, 0, 0, 1, 0, 0, 1.0 / 3, 1.0 / 3};
    const InfoHeader none;
    const InfoHeader p3 =
        header_of({"PRIMARIES= 0.680 0.320 0.265 0.690 0.150 0.060 0.3127 0.3290"});
    EXPECT_EQ(pixel_chromaticities(kRgb, none), standard);
    EXPECT_EQ(pixel_chromaticities(kRgb, p3),
              (Chromaticities{0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290}));
    EXPECT_EQ(pixel_chromaticities(kXyz, none), xyz);
    EXPECT_EQ(pixel_chromaticities(kXyz, p3), xyz);
    EXPECT_FALSE(pixel_chromaticities(kSpectral5, p3).has_value());
}

TEST(PixelValues, WhiteLuminanceAndItsInverse) {
    EXPECT_DOUBLE_EQ(*white_luminance(kRgb, 1), 179);
    EXPECT_DOUBLE_EQ(*white_luminance(kRgb, 2), 89.5);
    EXPECT_DOUBLE_EQ(*white_luminance(kXyz, 4), 0.25);
    EXPECT_FALSE(white_luminance(kSpectral5, 1).has_value());
    EXPECT_DOUBLE_EQ(*exposure_for_white_luminance(kRgb, 89.5), 2);
    EXPECT_DOUBLE_EQ(*exposure_for_white_luminance(kXyz, 0.25), 4);
    EXPECT_FALSE(exposure_for_white_luminance(kSpectral5, 1).has_value());
}

TEST(PixelValues, PhysicalUnitsUndoExposureAndColorcorr) {
    // EXPOSURE multiplies (2 x 4 = 8), COLORCORR multiplies per channel.
    const InfoHeader h = header_of({"EXPOSURE=2", "EXPOSURE=4", "COLORCORR= 1 2 4"});
    EXPECT_EQ(physical_units_factors(kRgb, h), (std::vector<float>{0.125f, 0.0625f, 0.03125f}));
    EXPECT_EQ(physical_units_factors(kXyz, h), (std::vector<float>{0.125f, 0.0625f, 0.03125f}));
    // Spectral bands: EXPOSURE only.
    EXPECT_EQ(physical_units_factors(kSpectral5, h), std::vector<float>(5, 0.125f));
    EXPECT_EQ(physical_units_factors(kRgb, InfoHeader()), std::vector<float>(3, 1.0f));
}

TEST(PixelValues, FactorsOfATinyExposureStopAtTheLargestFloat) {
    const InfoHeader h = header_of({"EXPOSURE=1e-30", "EXPOSURE=1e-30"});
    EXPECT_EQ(physical_units_factors(kRgb, h), std::vector<float>(3, FLT_MAX));
}

TEST(PixelValues, ScaleChannelsInterleaved) {
    float pixels[6] = {1, 1, 1, 8, 16, 32};
    scale_channels({0.5f, 0.25f, 2}, pixels, 2);
    EXPECT_EQ(std::vector<float>(pixels, pixels + 6),
              (std::vector<float>{0.5f, 0.25f, 2, 4, 4, 64}));
    float big[3] = {FLT_MAX, 0, 1e30f};
    scale_channels({4, FLT_MAX, 1e30f}, big, 1);
    EXPECT_EQ(std::vector<float>(big, big + 3), (std::vector<float>{FLT_MAX, 0, FLT_MAX}));
}

}  // namespace
}  // namespace radiance
