// SPDX-License-Identifier: Apache-2.0
// Radiance's vector and view-ray arithmetic (image.c setview/viewray, fvect.c normalize), against
// expectations worked out by hand from the view definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "radiance/geometry.hpp"

namespace radiance {
namespace {

constexpr double kPi = 3.14159265358979323846;

View view_of(const std::string& options) {
    View v;
    v.apply_options(options);
    return v;
}

TEST(Geometry, NormalizeUsesRadiancesFirstOrderStepNearUnitLength) {
    Vec3 v{3, 0, 4};
    EXPECT_EQ(normalize(v), 5);
    EXPECT_EQ(v, (Vec3{3 * (1 / 5.0), 0, 4 * (1 / 5.0)}));  // times the inverse, as Radiance
    // |v|^2 = 1 + 1e-7 is within 1e-6 of 1: length (1 + d) / 2 and scale 2 - that, not sqrt.
    Vec3 u{std::sqrt(1 + 1e-7), 0, 0};
    const double d = u[0] * u[0];
    EXPECT_EQ(normalize(u), 0.5 + 0.5 * d);
    EXPECT_EQ(u[0], std::sqrt(1 + 1e-7) * (2.0 - (0.5 + 0.5 * d)));
    Vec3 zero{0, 0, 0};
    EXPECT_EQ(normalize(zero), 0);
    EXPECT_EQ(zero, (Vec3{0, 0, 0}));
}

TEST(Geometry, Cross) {
    EXPECT_EQ(cross({1, 0, 0}, {0, 1, 0}), (Vec3{0, 0, 1}));
    EXPECT_EQ(cross({0, 1, 0}, {0, 0, 1}), (Vec3{1, 0, 0}));
}

TEST(ViewRays, PerspectiveCentreAndCorner) {
    ViewRays rays;
    ASSERT_TRUE(ViewRays::prepare(view_of("-vtv -vp 1 2 3 -vd 0 2 0 -vh 90 -vv 90"), &rays).ok());
    Vec3 o, d;
    ASSERT_TRUE(rays.ray(0.5, 0.5, &o, &d));
    EXPECT_EQ(o, (Vec3{1, 2, 3}));
    EXPECT_EQ(d, (Vec3{0, 1, 0}));
    // -vh 90: the right edge is 45 degrees off axis; right is view direction x up = +x.
    ASSERT_TRUE(rays.ray(1.0, 0.5, &o, &d));
    EXPECT_NEAR(d[0], std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(d[1], std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(d[2], 0, 1e-15);
    ASSERT_TRUE(rays.ray(0.5, 1.0, &o, &d));  // top edge: up is +z
    EXPECT_NEAR(d[2], std::sqrt(0.5), 1e-15);
}

TEST(ViewRays, ShiftLiftAndForeClipping) {
    ViewRays rays;
    ASSERT_TRUE(
        ViewRays::prepare(view_of("-vtv -vd 0 1 0 -vh 90 -vv 90 -vs 0.5 -vo 2"), &rays).ok());
    Vec3 o, d;
    // Shifted by half a view: the centre of the image looks along the old right edge.
    ASSERT_TRUE(rays.ray(0.5, 0.5, &o, &d));
    EXPECT_NEAR(d[0], std::sqrt(0.5), 1e-15);
    // The origin moves to the fore clipping plane along the unnormalized direction (1, 1, 0).
    EXPECT_NEAR(o[0], 2, 1e-15);
    EXPECT_NEAR(o[1], 2, 1e-15);
}

TEST(ViewRays, ParallelViewMovesTheOrigin) {
    ViewRays rays;
    ASSERT_TRUE(ViewRays::prepare(view_of("-vtl -vp 0 0 0 -vd 0 1 0 -vh 4 -vv 2"), &rays).ok());
    Vec3 o, d;
    ASSERT_TRUE(rays.ray(1.0, 0.0, &o, &d));
    EXPECT_EQ(d, (Vec3{0, 1, 0}));
    EXPECT_EQ(o, (Vec3{2, 0, -1}));
}

TEST(ViewRays, FisheyesRefuseTheCorners) {
    // An angular fisheye's circle is its full 360 degrees; a hemispherical one's is 180.
    for (const char* options : {"-vta -vh 360 -vv 360", "-vth -vh 180 -vv 180"}) {
        ViewRays rays;
        ASSERT_TRUE(ViewRays::prepare(view_of(options), &rays).ok()) << options;
        Vec3 o{7, 7, 7}, d{7, 7, 7};
        EXPECT_FALSE(rays.ray(0.0, 0.0, &o, &d)) << options;
        EXPECT_EQ(o, (Vec3{7, 7, 7}));
        ASSERT_TRUE(rays.ray(0.5, 0.5, &o, &d)) << options;
        EXPECT_EQ(d, (Vec3{0, 1, 0})) << options;
    }
    // Angular fisheye: the edge of a 180-degree circle is 90 degrees off axis.
    ViewRays rays;
    ASSERT_TRUE(ViewRays::prepare(view_of("-vta -vh 180 -vv 180"), &rays).ok());
    Vec3 o, d;
    ASSERT_TRUE(rays.ray(1.0, 0.5, &o, &d));
    EXPECT_NEAR(d[0], 1, 1e-15);
    EXPECT_NEAR(d[1], std::cos(kPi / 2), 1e-15);
}

TEST(ViewRays, CylindricalPanoramaTurnsByAngle) {
    ViewRays rays;
    ASSERT_TRUE(ViewRays::prepare(view_of("-vtc -vh 180 -vv 90"), &rays).ok());
    Vec3 o, d;
    ASSERT_TRUE(rays.ray(1.0, 0.5, &o, &d));  // 90 degrees to the right
    EXPECT_NEAR(d[0], 1, 1e-15);
    EXPECT_NEAR(d[1], 0, 1e-15);
}

TEST(ViewRays, RefusesWhatRadianceRefuses) {
    struct Case {
        const char* options;
        const char* message;
    };
    for (const Case& c : {
             Case{"-vd 0 0 0", "zero view direction"},
             Case{"-vu 0 0 0", "zero view up vector"},
             Case{"-vd 0 0 1", "view up parallel to view direction"},
             Case{"-vh 0", "illegal horizontal view size"},
             Case{"-vtv -vv 180", "illegal vertical view size"},
             Case{"-vth -vh 181", "illegal horizontal view size"},
             Case{"-vo 2 -va 1", "illegal fore/aft clipping plane"},
         }) {
        ViewRays rays;
        Status s = ViewRays::prepare(view_of(c.options), &rays);
        EXPECT_FALSE(s.ok()) << c.options;
        EXPECT_EQ(s.error().message, c.message) << c.options;
    }
    View v;
    v.type = 'x';
    ViewRays rays;
    EXPECT_EQ(ViewRays::prepare(v, &rays).error().message, "unknown view type");
}

}  // namespace
}  // namespace radiance
