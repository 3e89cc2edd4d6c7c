// SPDX-License-Identifier: Apache-2.0
// Colour matrices computed from chromaticities: RGB to CIE XYZ, and Bradford white adaptation.
//
// Matrices are row-major and apply to column vectors (out = M * in), the convention of OCIO's
// MatrixTransform. For OpenImageIO's --ccmatrix / colormatrixtransform, which multiply row vectors,
// pass the transpose (or use --ccmatrix:transpose=1).
#pragma once

#include <array>
#include <optional>

#include "radiance/info_header.hpp"

namespace radiance {

using Matrix3 = std::array<double, 9>;  // row-major
using Vector3 = std::array<double, 3>;

// A white's CIE xy chromaticity.
struct WhitePoint {
    double x = 0, y = 0;
};

constexpr WhitePoint kWhiteE{1.0 / 3, 1.0 / 3};
constexpr WhitePoint kWhiteD65{0.3127, 0.3290};     // as Rec.709 / sRGB write it
constexpr WhitePoint kWhiteAces{0.32168, 0.33767};  // ACES "D60"

// 3x3 matrix arithmetic, in a namespace of its own so the short names stay unambiguous.
namespace matrix3 {

constexpr Matrix3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

// The product a * b (apply b first, then a).
Matrix3 multiply(const Matrix3& a, const Matrix3& b);
// m * v.
Vector3 apply(const Matrix3& m, const Vector3& v);
// The inverse of m; nullopt when m is singular (or nearly so: |det| below 1e-12).
std::optional<Matrix3> invert(const Matrix3& m);

}  // namespace matrix3

// The white of a chromaticity set (its last two numbers).
WhitePoint white_of(const Chromaticities& c);

// The matrix taking RGB in the space of `primaries` to CIE XYZ, scaled so that RGB (1,1,1) becomes
// the white point with Y = 1. No adaptation: this is what Radiance's ra_xyze applies.
// nullopt when the chromaticities do not define a colour space (a y of 0, collinear primaries).
std::optional<Matrix3> rgb_to_xyz(const Chromaticities& primaries);

// Bradford chromatic adaptation of CIE XYZ from one white to another (Y of white preserved).
// nullopt when a white has y = 0 or lies where the Bradford cone response is zero.
std::optional<Matrix3> bradford_adaptation(WhitePoint from, WhitePoint to);

// RGB of `primaries` to CIE XYZ with the picture's white adapted (Bradford) to D65, so that
// R = G = B maps to D65: the relative colorimetric reading the project's OCIO config uses.
std::optional<Matrix3> rgb_to_xyz_d65(const Chromaticities& primaries);

// RGB of `from` to RGB of `to`, both adapted to D65 with Bradford (relative colorimetric).
std::optional<Matrix3> rgb_to_rgb(const Chromaticities& from, const Chromaticities& to);

}  // namespace radiance
