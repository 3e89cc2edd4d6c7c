// SPDX-License-Identifier: Apache-2.0
// The generator's matrices against the ones published in ../shared/spec/colour-notes.md section 3
// (computed there by separate code, and checked against OCIO's own ACES matrices).
#include <gtest/gtest.h>

#include <limits>

#include "radiance/colour_catalog.hpp"
#include "radiance/colour_matrix.hpp"

namespace radiance {
namespace {

void expect_matrix(const std::optional<Matrix3>& actual, const Matrix3& expected,
                   double tolerance = 1e-9) {
    ASSERT_TRUE(actual.has_value());
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR((*actual)[i], expected[i], tolerance) << "element " << i / 3 << "," << i % 3;
}

TEST(ColourMatrix, RadianceRgbToXyz) {
    expect_matrix(rgb_to_xyz(kStandardPrimaries), {0.5141446208, 0.3238844797, 0.1619708995,  //
                                                   0.2651058201, 0.6701058201, 0.0647883598,  //
                                                   0.0241005291, 0.1228527337, 0.8530467372});
}

TEST(ColourMatrix, XyzToRadianceRgb) {
    expect_matrix(matrix3::invert(*rgb_to_xyz(kStandardPrimaries)),
                  {2.565312843, -1.166849616, -0.398463227,  //
                   -1.022108172, 1.978286617, 0.043821555,   //
                   0.074724377, -0.251939567, 1.177215190});
}

TEST(ColourMatrix, BradfordEToD65) {
    expect_matrix(bradford_adaptation(kWhiteE, kWhiteD65),
                  {0.9531473694, -0.0266108795, 0.0239194371,  //
                   -0.0382726600, 1.0288509474, 0.0094217126,  //
                   0.0026153950, -0.0030473569, 1.0894897127});
}

TEST(ColourMatrix, RadianceRgbToXyzD65) {
    expect_matrix(rgb_to_xyz_d65(kStandardPrimaries), {0.4835773649, 0.2938161028, 0.1730624593,  //
                                                       0.2533037602, 0.6782005705, 0.0684956694,  //
                                                       0.0267940977, 0.1326518238, 0.9296118293});
}

TEST(ColourMatrix, RadianceRgbToRec709Bradford) {
    expect_matrix(rgb_to_rgb(kStandardPrimaries, kRec709Primaries),
                  {1.1644749390, -0.1565466170, -0.0079283220,  //
                   0.0075987688, 0.9930151959, -0.0006139647,   //
                   0.0035539147, 0.0182169224, 0.9782291629});
}

TEST(ColourMatrix, RadianceRgbToRec709Absolute) {
    expect_matrix(matrix3::multiply(*matrix3::invert(*rgb_to_xyz(kRec709Primaries)),
                                    *rgb_to_xyz(kStandardPrimaries)),
                  {1.2467412506, -0.0417652466, 0,  //
                   0, 0.9482789226, 0,              //
                   0, 0.0111834121, 0.8974412230});
}

TEST(ColourMatrix, XyzeToRec709) {
    expect_matrix(rgb_to_rgb(kXyzPrimaries, kRec709Primaries),
                  {3.146657654, -1.666463755, -0.480193900,  //
                   -0.995521606, 1.955756734, 0.039764872,   //
                   0.063594803, -0.214563222, 1.150968419});
    // XYZ to Rec.709 without adaptation: the standard matrix.
    expect_matrix(matrix3::invert(*rgb_to_xyz(kRec709Primaries)),
                  {3.240969942, -1.537383178, -0.498610760,  //
                   -0.969243636, 1.875967502, 0.041555057,   //
                   0.055630080, -0.203976959, 1.056971514});
}

TEST(ColourMatrix, RadianceRgbToAces) {
    expect_matrix(rgb_to_rgb(kStandardPrimaries, kAp0Primaries),
                  {0.5154822198, 0.3147218282, 0.169795952,   //
                   0.1110675186, 0.7954666242, 0.0934658571,  //
                   0.0243690177, 0.1238867529, 0.8517442293});
    expect_matrix(rgb_to_rgb(kStandardPrimaries, kAp1Primaries),
                  {0.7166849007, 0.2420364271, 0.0412786722,  //
                   0.0887498006, 0.8992097983, 0.0120404011,  //
                   0.0279301837, 0.1214224939, 0.8506473224});
}

TEST(ColourMatrix, XyzPrimariesGiveIdentity) {
    // The EXR convention for XYZ data: primaries (1,0) (0,1) (0,0), white E.
    expect_matrix(rgb_to_xyz(kXyzPrimaries), matrix3::kIdentity, 1e-15);
}

TEST(ColourMatrix, DegenerateChromaticitiesAreRefused) {
    // Collinear primaries.
    EXPECT_FALSE(rgb_to_xyz({0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.3127, 0.329}).has_value());
    // White with y = 0.
    EXPECT_FALSE(rgb_to_xyz({0.64, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3, 0}).has_value());
    EXPECT_FALSE(bradford_adaptation({0.3, 0}, kWhiteD65).has_value());
    EXPECT_FALSE(matrix3::invert({1, 2, 3, 2, 4, 6, 0, 0, 1}).has_value());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(rgb_to_xyz({nan, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3127, 0.329}).has_value());
}

}  // namespace
}  // namespace radiance
