// SPDX-License-Identifier: Apache-2.0
// OpenColorIO conversions from the generated configs, against matrices published elsewhere:
// colour-notes.md section 3 (Radiance's spaces) and the usual Display P3 -> sRGB matrix.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "radiance/colour_ocio.hpp"
#include "radiance/colour_space.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

const std::string kAcesConfig = test::shared_path("ocio/cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio");

bool have_aces_config() { return std::ifstream(kAcesConfig).good(); }

// Convert the unit vectors and read the matrix back (column j = image of e_j).
Matrix3 converted_matrix(const PixelConverter& converter) {
    float pixels[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    converter.apply(pixels, 3, 3);
    Matrix3 m{};
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) m[3 * i + j] = pixels[3 * j + i];
    return m;
}

void expect_matrix(const Matrix3& actual, const Matrix3& expected, double tolerance = 2e-6) {
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << "element " << i / 3 << "," << i % 3;
}

std::unique_ptr<PixelConverter> make(const std::string& config, const Chromaticities& from,
                                     const std::string& to) {
    std::unique_ptr<PixelConverter> converter;
    Status s = PixelConverter::create(config, from, to, &converter);
    EXPECT_TRUE(s.ok()) << s.describe();
    return converter;
}

const Matrix3 kRadianceToRec709{1.1644749390, -0.1565466170, -0.0079283220,
                                0.0075987688, 0.9930151959,  -0.0006139647,
                                0.0035539147, 0.0182169224,  0.9782291629};
const Matrix3 kRadianceToAcescg{0.7166849007, 0.2420364271, 0.0412786722,
                                0.0887498006, 0.8992097983, 0.0120404011,
                                0.0279301837, 0.1214224939, 0.8506473224};

TEST(PixelConverter, OwnConfigRadianceRgbToRec709) {
    auto converter = make("", kStandardPrimaries, "lin_rec709");
    ASSERT_TRUE(converter);
    expect_matrix(converted_matrix(*converter), kRadianceToRec709);
    EXPECT_EQ(converter->target_name(), "Linear Rec.709 (sRGB)");
    ASSERT_TRUE(converter->target_primaries().has_value());
    EXPECT_TRUE(same_primaries(*converter->target_primaries(), kRec709Primaries));
}

TEST(PixelConverter, OwnConfigXyzeToRec709) {
    auto converter = make("", kXyzPrimaries, "linear");
    ASSERT_TRUE(converter);
    expect_matrix(converted_matrix(*converter),
                  {3.146657654, -1.666463755, -0.480193900, -0.995521606, 1.955756734, 0.039764872,
                   0.063594803, -0.214563222, 1.150968419});
}

TEST(PixelConverter, PrimariesMissingFromTheConfigAreAddedPrivately) {
    // Display P3 (D65) to linear sRGB: no adaptation, the usual published matrix.
    auto converter = make("", {0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290},
                          "Linear Rec.709 (sRGB)");
    ASSERT_TRUE(converter);
    expect_matrix(converted_matrix(*converter),
                  {1.2249401, -0.2249404, 0.0000001, -0.0420569, 1.0420571, 0.0000000, -0.0196376,
                   -0.0786361, 1.0982735},
                  2e-6);
}

TEST(PixelConverter, ExtraChannelsAreLeftAlone) {
    auto converter = make("", kStandardPrimaries, "ACEScg");
    ASSERT_TRUE(converter);
    float pixels[8] = {1, 0, 0, 0.25f, 0, 1, 0, 0.5f};
    converter->apply(pixels, 2, 4);
    EXPECT_FLOAT_EQ(pixels[3], 0.25f);
    EXPECT_FLOAT_EQ(pixels[7], 0.5f);
    EXPECT_NEAR(pixels[0], kRadianceToAcescg[0], 2e-6);
    EXPECT_NEAR(pixels[5], kRadianceToAcescg[4], 2e-6);
}

TEST(PixelConverter, Errors) {
    std::unique_ptr<PixelConverter> converter;
    Status s = PixelConverter::create("", kStandardPrimaries, "no such space", &converter);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.describe().find("no such space"), std::string::npos);
    s = PixelConverter::create("/nonexistent/config.ocio", kStandardPrimaries, "ACEScg",
                               &converter);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.describe().find("/nonexistent/config.ocio"), std::string::npos);
    s = PixelConverter::create("", {0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.3, 0.3}, "ACEScg", &converter);
    EXPECT_FALSE(s.ok());
    EXPECT_FALSE(converter);
}

TEST(OcioConfig, ExtendedAcesConfigConvertsExactly) {
    RADIANCE_REQUIRE_REFERENCE(have_aces_config(), kAcesConfig);
    OcioConfigRequest request;
    request.base = kAcesConfig;
    std::string yaml;
    Status s = generate_ocio_config(request, &yaml);
    ASSERT_TRUE(s.ok()) << s.describe();
    const std::string path = ::testing::TempDir() + "radiance_aces_extended.ocio";
    std::ofstream(path) << yaml;

    auto to_acescg = make(path, kStandardPrimaries, "ACEScg");
    ASSERT_TRUE(to_acescg);
    expect_matrix(converted_matrix(*to_acescg), kRadianceToAcescg);
    EXPECT_EQ(to_acescg->target_name(), "ACEScg");

    // A scene-to-display conversion goes through default_view_transform (Un-tone-mapped), which
    // OCIO 2.1.2's createEditableCopy drops; with it lost, white would come out tone-mapped
    // (0.593, 0.624, 0.680) instead of D65 (colour-notes 2.4).
    auto to_display_xyz = make(path, kRec709Primaries, "CIE-XYZ-D65");
    ASSERT_TRUE(to_display_xyz);
    float white[3] = {1, 1, 1};
    to_display_xyz->apply(white, 1, 3);
    EXPECT_NEAR(white[0], 0.950456, 2e-6);
    EXPECT_NEAR(white[1], 1.0, 2e-6);
    EXPECT_NEAR(white[2], 1.089058, 2e-6);
    EXPECT_FALSE(to_display_xyz->target_primaries().has_value());
}

TEST(OcioConfig, PlainAcesConfigGetsRadianceSpacesPrivately) {
    RADIANCE_REQUIRE_REFERENCE(have_aces_config(), kAcesConfig);
    auto converter = make(kAcesConfig, kStandardPrimaries, "lin_rec709");
    ASSERT_TRUE(converter);
    expect_matrix(converted_matrix(*converter), kRadianceToRec709);
}

TEST(OcioConfig, UnknownNamesAreRefused) {
    OcioConfigRequest request;
    request.extra_spaces = {"radiance_rgb_0.7_0.3_0.2_0.7_0.1_0.05_0.3127_0.329", "nonsense"};
    std::string yaml;
    Status s = generate_ocio_config(request, &yaml);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.describe().find("nonsense"), std::string::npos);
}

TEST(OcioConfig, GeneratedSpacesAreAdded) {
    OcioConfigRequest request;
    request.extra_spaces = {"radiance_rgb_0.7_0.3_0.2_0.7_0.1_0.05_0.3127_0.329"};
    std::string yaml;
    Status s = generate_ocio_config(request, &yaml);
    ASSERT_TRUE(s.ok()) << s.describe();
    EXPECT_NE(yaml.find("name: radiance_rgb_0.7_0.3_0.2_0.7_0.1_0.05_0.3127_0.329"),
              std::string::npos);
    EXPECT_EQ(yaml.rfind("ocio_profile_version: 2.1", 0), 0u);
}

}  // namespace
}  // namespace radiance
