// SPDX-License-Identifier: Apache-2.0
// The colour spaces of the project's OCIO config, described independently of OpenColorIO.
//
// Every space except the reference is defined by chromaticities; its conversion to the reference
// (CIE XYZ, scene-referred, D65 neutral) is rgb_to_xyz_d65(): RGB to XYZ from the primaries and
// white, then a Bradford adaptation from that white to D65. Radiance's own spaces have the
// equal-energy white E, so they are adapted E -> D65 and Radiance's R = G = B stays neutral.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "radiance/colour_matrix.hpp"
#include "radiance/info_header.hpp"

namespace radiance {

// How a space's values relate to light.
enum class ColourEncoding {
    Linear,     // scene-linear values
    SrgbCurve,  // the IEC 61966-2-1 piecewise curve applied to scene-linear values
};

// One colour space of the config, as the generator writes it.
struct ColourSpaceDefinition {
    std::string name;                  // the OCIO colour space name
    std::vector<std::string> aliases;  // further names OCIO resolves to it
    std::string family;                // OCIO's family, for grouping in menus
    std::string description;           // one line for people
    // nullopt for the reference space itself (CIE XYZ with D65 neutral, identity transform).
    std::optional<Chromaticities> primaries;
    ColourEncoding encoding = ColourEncoding::Linear;
};

// Chromaticities of the standard spaces the config has (rx ry gx gy bx by wx wy).
constexpr Chromaticities kRec709Primaries{0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290};
constexpr Chromaticities kAp1Primaries{0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767};
constexpr Chromaticities kAp0Primaries{0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767};

// The spaces of the shipped config, reference first, in the order the config lists them.
const std::vector<ColourSpaceDefinition>& standard_colour_spaces();

// The standard space whose name or alias is `name` (compared without regard to case, as OCIO
// does); nullopt if none.
std::optional<ColourSpaceDefinition> find_standard_colour_space(const std::string& name);

// The definition behind colour_space_for_primaries(primaries): a standard space when the
// primaries match one (see colour_space.hpp for the tolerance), otherwise a generated space named
// by generated_colour_space_name(). nullopt when the chromaticities do not define a colour space.
std::optional<ColourSpaceDefinition> colour_space_definition_for(const Chromaticities& primaries);

// Any space the generator can make from a name: a standard name or alias, or a generated name;
// nullopt for any other name.
std::optional<ColourSpaceDefinition> colour_space_definition_named(const std::string& name);

// The chromaticities of a colour space known by any of `names` (a config's name for it and its
// aliases): those of the first name that is a standard or generated space, kXyzPrimaries for the
// CIE XYZ reference (X, Y, Z stored as R, G, B); nullopt when none of the names is known.
std::optional<Chromaticities> primaries_of_space_named(const std::vector<std::string>& names);

// A colour space that other configs (a user's, OpenColorIO's built-in ones) commonly have and
// whose colorimetry is known, so Radiance's spaces can be attached to it by a computed matrix.
struct AnchorSpace {
    const char* name;  // a role or colour space name, as configs spell it
    // Its primaries; nullopt for CIE XYZ with D65 neutral (the reference of rgb_to_xyz_d65).
    std::optional<Chromaticities> primaries;
};

// In order of preference: the aces_interchange role (ACES2065-1), a scene-referred CIE XYZ-D65,
// then linear Rec.709 under its usual names.
const std::vector<AnchorSpace>& anchor_spaces();

// The matrix from RGB of `primaries` to the anchor's RGB (both read relative colorimetric, whites
// adapted to D65 with Bradford); nullopt when the chromaticities define no colour space.
std::optional<Matrix3> matrix_to_anchor(const Chromaticities& primaries, const AnchorSpace& anchor);

}  // namespace radiance
