// SPDX-License-Identifier: Apache-2.0
#include "radiance/colour_matrix.hpp"

#include <cmath>

namespace radiance {

namespace {

// Bradford's sharpened cone response (Lam 1985, as published by Lindbloom and in CIECAM97s).
constexpr Matrix3 kBradfordCone{0.8951,  0.2664,  -0.1614,  //
                                -0.7502, 1.7135,  0.0367,   //
                                0.0389,  -0.0685, 1.0296};

std::optional<Vector3> white_xyz(WhitePoint w) {
    if (!(std::fabs(w.y) > 1e-12)) return std::nullopt;
    return Vector3{w.x / w.y, 1.0, (1 - w.x - w.y) / w.y};
}

}  // namespace

namespace matrix3 {

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
    Matrix3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    return r;
}

Vector3 apply(const Matrix3& m, const Vector3& v) {
    return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

std::optional<Matrix3> invert(const Matrix3& m) {
    // Cofactors, transposed into the adjugate.
    const Matrix3 adj{
        m[4] * m[8] - m[5] * m[7], m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
        m[5] * m[6] - m[3] * m[8], m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
        m[3] * m[7] - m[4] * m[6], m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3]};
    const double det = m[0] * adj[0] + m[1] * adj[3] + m[2] * adj[6];
    if (!(std::fabs(det) > 1e-12)) return std::nullopt;  // also rejects NaN
    Matrix3 r{};
    for (int i = 0; i < 9; ++i) r[i] = adj[i] / det;
    return r;
}

}  // namespace matrix3

WhitePoint white_of(const Chromaticities& c) { return {c[6], c[7]}; }

std::optional<Matrix3> rgb_to_xyz(const Chromaticities& p) {
    // Columns are the primaries as (x, y, z) with z = 1 - x - y; scaling each column so that the
    // three add up to the white gives the matrix. Using (x, y, z) rather than (x/y, 1, z/y) keeps
    // primaries with y = 0 (the "blue" of CIE XYZ data, at (0,0)) representable.
    const Matrix3 columns{p[0],
                          p[2],
                          p[4],  //
                          p[1],
                          p[3],
                          p[5],  //
                          1 - p[0] - p[1],
                          1 - p[2] - p[3],
                          1 - p[4] - p[5]};
    const auto inverse = matrix3::invert(columns);
    const auto white = white_xyz(white_of(p));
    if (!inverse || !white) return std::nullopt;
    const Vector3 scale = matrix3::apply(*inverse, *white);
    Matrix3 m = columns;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[3 * row + col] *= scale[col];
    return m;
}

std::optional<Matrix3> bradford_adaptation(WhitePoint from, WhitePoint to) {
    const auto from_xyz = white_xyz(from);
    const auto to_xyz = white_xyz(to);
    const auto cone_inverse = matrix3::invert(kBradfordCone);
    if (!from_xyz || !to_xyz || !cone_inverse) return std::nullopt;
    const Vector3 from_cone = matrix3::apply(kBradfordCone, *from_xyz);
    const Vector3 to_cone = matrix3::apply(kBradfordCone, *to_xyz);
    Matrix3 gain{};
    for (int i = 0; i < 3; ++i) {
        if (!(std::fabs(from_cone[i]) > 1e-12)) return std::nullopt;
        gain[4 * i] = to_cone[i] / from_cone[i];
    }
    return matrix3::multiply(*cone_inverse, matrix3::multiply(gain, kBradfordCone));
}

std::optional<Matrix3> rgb_to_xyz_d65(const Chromaticities& primaries) {
    const auto to_xyz = rgb_to_xyz(primaries);
    const auto adapt = bradford_adaptation(white_of(primaries), kWhiteD65);
    if (!to_xyz || !adapt) return std::nullopt;
    return matrix3::multiply(*adapt, *to_xyz);
}

std::optional<Matrix3> rgb_to_rgb(const Chromaticities& from, const Chromaticities& to) {
    const auto from_xyz = rgb_to_xyz_d65(from);
    const auto to_xyz = rgb_to_xyz_d65(to);
    if (!from_xyz || !to_xyz) return std::nullopt;
    const auto xyz_to = matrix3::invert(*to_xyz);
    if (!xyz_to) return std::nullopt;
    return matrix3::multiply(*xyz_to, *from_xyz);
}

}  // namespace radiance
