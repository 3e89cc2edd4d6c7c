// SPDX-License-Identifier: Apache-2.0
// Which colour space name a picture's chromaticities get.
#include <gtest/gtest.h>

#include "radiance/colour_catalog.hpp"
#include "radiance/colour_space.hpp"

namespace radiance {
namespace {

TEST(ColourSpaceName, RadianceDefaultPrimaries) {
    EXPECT_EQ(colour_space_for_primaries(kStandardPrimaries), "Radiance RGB");
    // As rpict writes them with %.4f.
    EXPECT_EQ(colour_space_for_primaries(
                  {0.6400, 0.3300, 0.2900, 0.6000, 0.1500, 0.0600, 0.3333, 0.3333}),
              "Radiance RGB");
}

TEST(ColourSpaceName, XyzPrimaries) {
    EXPECT_EQ(colour_space_for_primaries(kXyzPrimaries), "Radiance XYZ");
    EXPECT_EQ(colour_space_for_primaries({1, 0, 0, 1, 0, 0, 0.3333, 0.3333}), "Radiance XYZ");
}

TEST(ColourSpaceName, Rec709GetsTheNameOiio24Knows) {
    EXPECT_EQ(colour_space_for_primaries({0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290}),
              "linear");
}

TEST(ColourSpaceName, AcesPrimaries) {
    EXPECT_EQ(
        colour_space_for_primaries({0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767}),
        "ACEScg");
    EXPECT_EQ(
        colour_space_for_primaries({0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767}),
        "ACES2065-1");
}

TEST(ColourSpaceName, OtherPrimariesGetAGeneratedName) {
    // Display P3 (D65).
    EXPECT_EQ(
        colour_space_for_primaries({0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290}),
        "radiance_rgb_0.68_0.32_0.265_0.69_0.15_0.06_0.3127_0.329");
    // Radiance primaries with a D65 white are not Radiance RGB.
    EXPECT_EQ(colour_space_for_primaries({0.64, 0.33, 0.29, 0.60, 0.15, 0.06, 0.3127, 0.3290}),
              "radiance_rgb_0.64_0.33_0.29_0.6_0.15_0.06_0.3127_0.329");
    // Negative coordinates and 1/3 keep six decimals.
    EXPECT_EQ(colour_space_for_primaries({0.7, 0.3, 0.1, 0.8, 0.1, -0.02, 1.0 / 3, 1.0 / 3}),
              "radiance_rgb_0.7_0.3_0.1_0.8_0.1_-0.02_0.333333_0.333333");
}

TEST(ColourSpaceName, DegenerateChromaticitiesKeepAGeneratedName) {
    const Chromaticities collinear{0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.3127, 0.329};
    EXPECT_EQ(colour_space_for_primaries(collinear),
              "radiance_rgb_0.1_0.1_0.2_0.2_0.3_0.3_0.3127_0.329");
    EXPECT_FALSE(colour_space_definition_for(collinear).has_value());
}

TEST(ColourSpaceName, JustOutsideTheTolerance) {
    Chromaticities p = kStandardPrimaries;
    p[2] += 2e-4;
    EXPECT_EQ(colour_space_for_primaries(p),
              "radiance_rgb_0.64_0.33_0.2902_0.6_0.15_0.06_0.333333_0.333333");
    p = kStandardPrimaries;
    p[2] += 0.9e-4;
    EXPECT_EQ(colour_space_for_primaries(p), "Radiance RGB");
}

TEST(ColourSpaceName, GeneratedNamesParseBack) {
    const auto parsed = parse_generated_colour_space_name(
        "radiance_rgb_0.7_0.3_0.1_0.8_0.1_-0.02_0.333333_0.333333");
    ASSERT_TRUE(parsed.has_value());
    const Chromaticities expected{0.7, 0.3, 0.1, 0.8, 0.1, -0.02, 0.333333, 0.333333};
    for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ((*parsed)[i], expected[i]);

    EXPECT_FALSE(parse_generated_colour_space_name("radiance_rgb_0.7_0.3").has_value());
    EXPECT_FALSE(
        parse_generated_colour_space_name("radiance_rgb_0.7_0.3_0.1_0.8_0.1_0.02_0.3_0.3_1")
            .has_value());
    EXPECT_FALSE(parse_generated_colour_space_name("radiance_rgb_a_0.3_0.1_0.8_0.1_0.02_0.3_0.3")
                     .has_value());
    EXPECT_FALSE(parse_generated_colour_space_name("ACEScg").has_value());
    // Only the canonical spelling: no padding zeros, spaces or other number syntax.
    EXPECT_FALSE(
        parse_generated_colour_space_name("radiance_rgb_0.70_0.3_0.1_0.8_0.1_-0.02_0.3_0.3")
            .has_value());
    EXPECT_FALSE(
        parse_generated_colour_space_name("radiance_rgb_ 0.7_0.3_0.1_0.8_0.1_-0.02_0.3_0.3")
            .has_value());
    EXPECT_FALSE(
        parse_generated_colour_space_name("radiance_rgb_7e-1_0.3_0.1_0.8_0.1_-0.02_0.3_0.3")
            .has_value());
    EXPECT_TRUE(parse_generated_colour_space_name("radiance_rgb_0.7_0.3_0.1_0.8_0.1_-0.02_0.3_0.3")
                    .has_value());
    EXPECT_FALSE(parse_generated_colour_space_name("radiance_rgb_nan_0.3_0.1_0.8_0.1_0.02_0.3_0.3")
                     .has_value());
}

TEST(ColourSpaceDefinitions, NamesResolveLikeOcio) {
    ASSERT_TRUE(colour_space_definition_named("LINEAR").has_value());
    EXPECT_EQ(colour_space_definition_named("LINEAR")->name, "Linear Rec.709 (sRGB)");
    EXPECT_EQ(colour_space_definition_named("radiance_rgb")->name, "Radiance RGB");
    EXPECT_EQ(colour_space_definition_named("lin_ciexyzd65_scene")->name,
              "CIE XYZ-D65 - Scene-referred");
    const auto generated =
        colour_space_definition_named("radiance_rgb_0.68_0.32_0.265_0.69_0.15_0.06_0.3127_0.329");
    ASSERT_TRUE(generated.has_value());
    ASSERT_TRUE(generated->primaries.has_value());
    EXPECT_DOUBLE_EQ((*generated->primaries)[3], 0.69);
    EXPECT_FALSE(colour_space_definition_named("no such space").has_value());
    // A generated name whose primaries define no colour space.
    EXPECT_FALSE(
        colour_space_definition_named("radiance_rgb_0.1_0.1_0.2_0.2_0.3_0.3_0.3_0.3").has_value());
}

TEST(ColourSpaceDefinitions, StandardNamesAreUnique) {
    std::vector<std::string> names;
    for (const auto& space : standard_colour_spaces()) {
        names.push_back(space.name);
        names.insert(names.end(), space.aliases.begin(), space.aliases.end());
    }
    for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
}

TEST(ColourSpaceDefinitions, PrimariesOfANamedSpace) {
    // A config's canonical name first, then its aliases, as OCIO's ACES configs spell them.
    const auto ap1 = primaries_of_space_named({"ACES - ACEScg", "lin_ap1_scene"});
    ASSERT_TRUE(ap1.has_value());
    EXPECT_TRUE(same_primaries(*ap1, kAp1Primaries));
    const auto xyz = primaries_of_space_named({"CIE XYZ-D65 - Scene-referred"});
    ASSERT_TRUE(xyz.has_value());
    EXPECT_TRUE(same_primaries(*xyz, kXyzPrimaries));
    EXPECT_FALSE(primaries_of_space_named({"sRGB Encoded Rec.709 (sRGB)", "srgb_display"}));
    EXPECT_FALSE(primaries_of_space_named({}));
}

TEST(AnchorSpaces, AcesInterchangeFirst) {
    ASSERT_FALSE(anchor_spaces().empty());
    EXPECT_STREQ(anchor_spaces().front().name, "aces_interchange");
}

TEST(AnchorSpaces, MatricesFromThePictureToTheAnchor) {
    // Radiance RGB -> ACES2065-1 and -> linear Rec.709 (Bradford, white to D65), as computed
    // independently in ../shared/spec/colour-notes.md, section 3.
    const Matrix3 to_ap0{0.5154822198, 0.3147218282, 0.169795952,  0.1110675186, 0.7954666242,
                         0.0934658571, 0.0243690177, 0.1238867529, 0.8517442293};
    const Matrix3 to_rec709{1.1644749390,  -0.1565466170, -0.0079283220, 0.0075987688, 0.9930151959,
                            -0.0006139647, 0.0035539147,  0.0182169224,  0.9782291629};
    const Matrix3 to_xyz_d65{0.4835773649, 0.2938161028, 0.1730624593, 0.2533037602, 0.6782005705,
                             0.0684956694, 0.0267940977, 0.1326518238, 0.9296118293};
    for (const AnchorSpace& anchor : anchor_spaces()) {
        const auto m = matrix_to_anchor(kStandardPrimaries, anchor);
        ASSERT_TRUE(m.has_value()) << anchor.name;
        const Matrix3& expected = !anchor.primaries                                  ? to_xyz_d65
                                  : same_primaries(*anchor.primaries, kAp0Primaries) ? to_ap0
                                                                                     : to_rec709;
        for (int i = 0; i < 9; ++i) EXPECT_NEAR((*m)[i], expected[i], 2e-9) << anchor.name << i;
    }
    EXPECT_FALSE(matrix_to_anchor({0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.3, 0.3}, anchor_spaces()[0]));
}

}  // namespace
}  // namespace radiance
