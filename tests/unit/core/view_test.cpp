// SPDX-License-Identifier: Apache-2.0
// View options as Radiance scans and prints them (spec A.2, VIEW= row).
#include <gtest/gtest.h>

#include "radiance/view.hpp"

namespace radiance {
namespace {

TEST(View, DefaultIsRadiancesStandardView) {
    View v;
    EXPECT_EQ(v.to_options(),
              "-vtv -vp 0 0 0 -vd 0 1 0 -vu 0 0 1 -vh 45 -vv 45 -vo 0 -va 0 -vs 0 -vl 0");
}

TEST(View, ApplyOptionsInOrderSkippingOtherWords) {
    View v;
    int n =
        v.apply_options("rpict -vp 0 -6 1 -vd 0 1 0 -x 32 -vh 40 -vv 30 -ab 0 -vh 41 scene.oct");
    EXPECT_EQ(n, 5);
    EXPECT_EQ(v.position, (std::array<double, 3>{0, -6, 1}));
    EXPECT_DOUBLE_EQ(v.horizontal, 41);
    EXPECT_EQ(v.to_options(),
              "-vtv -vp 0 -6 1 -vd 0 1 0 -vu 0 0 1 -vh 41 -vv 30 -vo 0 -va 0 -vs 0 -vl 0");
}

TEST(View, AllOptionKinds) {
    View v;
    v.apply_options(
        "-vth -vp 1.5 2 3 -vd 0 0 -2 -vu 0 1 0 -vh 180 -vv 170 -vo 0.5 -va 9 -vs -0.1 -vl 0.2");
    EXPECT_EQ(v.type, 'h');
    EXPECT_EQ(v.direction, (std::array<double, 3>{0, 0, -2}));
    EXPECT_EQ(v.up, (std::array<double, 3>{0, 1, 0}));
    EXPECT_DOUBLE_EQ(v.fore, 0.5);
    EXPECT_DOUBLE_EQ(v.aft, 9);
    EXPECT_DOUBLE_EQ(v.shift, -0.1);
    EXPECT_DOUBLE_EQ(v.lift, 0.2);
    EXPECT_EQ(
        v.to_options(),
        "-vth -vp 1.5 2 3 -vd 0 0 -2 -vu 0 1 0 -vh 180 -vv 170 -vo 0.5 -va 9 -vs -0.1 -vl 0.2");
}

TEST(View, MalformedOptionsAreSkipped) {
    View v;
    v.apply_options("-vh abc -vv 20");
    EXPECT_DOUBLE_EQ(v.horizontal, 45);
    EXPECT_DOUBLE_EQ(v.vertical, 20);
}

TEST(View, ViewTypes) {
    for (char t : {'v', 'l', 'a', 'h', 's', 'c'}) EXPECT_TRUE(is_view_type(t)) << t;
    for (char t : {'x', 'V', '\0', ' '}) EXPECT_FALSE(is_view_type(t)) << t;
}

TEST(View, Equality) {
    View a, b;
    EXPECT_EQ(a, b);
    b.apply_options("-vs 0.5");
    EXPECT_NE(a, b);
}

}  // namespace
}  // namespace radiance
