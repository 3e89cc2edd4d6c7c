// SPDX-License-Identifier: Apache-2.0
// Naming the colour space of a Radiance picture, as the project's OCIO config spells it.
//
// Part of radiance::colour, which also computes the matrices the config is generated from. The
// OpenImageIO plugin uses this to set oiio:ColorSpace.
#pragma once

#include <optional>
#include <string>

#include "radiance/info_header.hpp"

namespace radiance {

// The names the plugin tags pictures with; the shipped config (radiance.ocio) resolves each.
constexpr const char* kRadianceRgbSpace = "Radiance RGB";  // default PRIMARIES, E white
constexpr const char* kRadianceXyzSpace = "Radiance XYZ";  // XYZE: CIE XYZ, E white
// Linear Rec.709 / D65. "linear" is what OpenImageIO 2.4 calls it without a config (its builtin
// linear <-> sRGB / Rec709 conversions use it) and what 3.x takes as lin_rec709; the shipped config
// has it as an alias of "Linear Rec.709 (sRGB)", and `radiance-io ocio-config --base` adds it to a
// user's config when that config does not resolve it.
constexpr const char* kLinearRec709Tag = "linear";
// Prefix of the generated names for other PRIMARIES (see generated_colour_space_name).
constexpr const char* kGeneratedSpacePrefix = "radiance_rgb_";

// Two chromaticity sets name the same space when no coordinate differs by more than this. It
// accepts the 4-decimal rounding headers carry (rpict writes PRIMARIES with %.4f, so 1/3 becomes
// 0.3333, off by 3.3e-5) and stays far below the differences between real primary sets (Radiance's
// default and Rec.709 differ by 0.01 in green x).
constexpr double kPrimariesTolerance = 1e-4;

// The OCIO colour space name for pixels with these chromaticities (rx ry gx gy bx by wx wy):
// Radiance's default RGB space for kStandardPrimaries (and their 4-digit rounding as written in
// headers), the CIE XYZ (E white) space for kXyzPrimaries, the standard linear Rec.709 name for
// Rec.709/D65, "ACEScg" / "ACES2065-1" for AP1 / AP0, and for any other set a generated name that
// the config generator can also produce. Chromaticities that define no colour space (collinear
// primaries, a white with y = 0) still get their generated name, which the generator refuses.
std::string colour_space_for_primaries(const Chromaticities& primaries);

// "radiance_rgb_" followed by the eight coordinates, each printed with 6 decimals and trailing
// zeros dropped, joined by '_' (e.g. radiance_rgb_0.7_0.3_0.2_0.7_0.1_0.05_0.3127_0.329). Six
// decimals keep the matrix within about 1e-5 of the one from the unrounded coordinates.
std::string generated_colour_space_name(const Chromaticities& primaries);
// The chromaticities a generated name encodes; nullopt if `name` is not one, or not in the exact
// form generated_colour_space_name writes (so each colour space has one name).
std::optional<Chromaticities> parse_generated_colour_space_name(const std::string& name);

// True when every coordinate of a and b agrees within kPrimariesTolerance.
bool same_primaries(const Chromaticities& a, const Chromaticities& b);

}  // namespace radiance
