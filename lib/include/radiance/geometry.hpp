// SPDX-License-Identifier: Apache-2.0
// Radiance's vector and view-ray arithmetic, done in double precision with the operations in
// Radiance's own order, so that directions and world points computed here equal those of
// Radiance's programs (rcode_norm, rcode_depth -p) bit for bit.
#pragma once

#include <array>

#include "radiance/status.hpp"
#include "radiance/view.hpp"

namespace radiance {

using Vec3 = std::array<double, 3>;

// Scale v to unit length the way Radiance's normalize() does (a first-order step instead of a
// square root when |v|^2 is within 1e-6 of 1) and return its former length; a zero vector stays
// zero and returns 0.
double normalize(Vec3& v);

// a x b.
Vec3 cross(const Vec3& a, const Vec3& b);

// The rays of a view, as Radiance's setview() prepares them and viewray() traces them.
class ViewRays {
public:
    // Check and prepare `view`. Fails (InvalidArgument) with Radiance's own message for a view it
    // refuses: zero or parallel direction and up vectors, sizes out of range for the view type,
    // bad clipping planes, an unknown type.
    static Status prepare(const View& view, ViewRays* out);

    // The ray through image location (x, y), both in [0, 1] from the lower left of the image.
    // False (origin and direction untouched) where the location lies outside the view, as in the
    // corners of a fisheye.
    bool ray(double x, double y, Vec3* origin, Vec3* direction) const;

    const View& view() const { return view_; }

private:
    View view_;
    Vec3 direction_{};  // unit view direction
    Vec3 horizontal_{}, vertical_{};
    double hn2_ = 0, vn2_ = 0;
};

}  // namespace radiance
