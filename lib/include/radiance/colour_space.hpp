// Naming the colour space of a Radiance picture, as the project's OCIO config spells it.
//
// Implemented in lib/src/colour (radiance_colour), which also computes the matrices the config is
// generated from. The OpenImageIO plugin uses this to set oiio:ColorSpace.
#pragma once

#include <string>

#include "radiance/info_header.hpp"

namespace radiance {

// The OCIO colour space name for pixels with these chromaticities (rx ry gx gy bx by wx wy):
// Radiance's default RGB space for kStandardPrimaries (and their 4-digit rounding as written in
// headers), the CIE XYZ (E white) space for kXyzPrimaries, the standard linear Rec.709 name for
// Rec.709/D65, and for any other set a generated name that the config generator can also produce.
std::string colour_space_for_primaries(const Chromaticities& primaries);

}  // namespace radiance
