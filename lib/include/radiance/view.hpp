// SPDX-License-Identifier: Apache-2.0
// Radiance view parameters (-vt -vp -vd -vu -vh -vv -vo -va -vs -vl) as found in VIEW= header lines
// and in the command lines of the rendering programs.
#pragma once

#include <array>
#include <string>

namespace radiance {

// One view, with Radiance's defaults until options change them.
struct View {
    // 'v' perspective, 'l' parallel, 'a' angular fisheye, 'h' hemispherical, 's' planispheric,
    // 'c' cylindrical panorama. Defaults are Radiance's standard view.
    char type = 'v';
    std::array<double, 3> position{0, 0, 0};   // -vp
    std::array<double, 3> direction{0, 1, 0};  // -vd (its length is the focal distance)
    std::array<double, 3> up{0, 0, 1};         // -vu
    double horizontal = 45;                    // -vh, degrees (or world units for 'l')
    double vertical = 45;                      // -vv
    double shift = 0;                          // -vs
    double lift = 0;                           // -vl
    double fore = 0;                           // -vo, fore clipping distance
    double aft = 0;                            // -va, aft clipping distance

    // Apply every view option found in a line of words, in order, the way Radiance scans VIEW=
    // values and rendering command lines: words that are not view options are skipped. Returns the
    // number of options applied. Malformed options (missing or non-numeric values) are skipped.
    int apply_options(const std::string& words);

    // The options as Radiance writes them after "VIEW= ":
    // "-vtv -vp 0 -6 1 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30 -vo 0 -va 0 -vs 0 -vl 0".
    std::string to_options() const;

    // Every field equal (exact comparison of the numbers).
    bool operator==(const View& other) const;
    bool operator!=(const View& other) const { return !(*this == other); }
};

// True if the view type letter is one Radiance knows.
bool is_view_type(char type);

}  // namespace radiance
