// SPDX-License-Identifier: Apache-2.0
// What colours an image's RGB values mean, from the metadata OIIO gives a writer.
//
// A Radiance picture states its primaries in PRIMARIES (Radiance's standard ones when absent), so
// the writer has to know them: an EXR without chromaticities is Rec.709 by OpenEXR's definition,
// and writing it without PRIMARIES would change its colours in every Radiance program.
#pragma once

#include <OpenImageIO/imageio.h>

#include <optional>
#include <string>

#include "radiance/info_header.hpp"

namespace radiance_plugin {

struct ImageColour {
    enum class Source {
        Chromaticities,  // the chromaticities attribute
        ColourSpace,     // oiio:ColorSpace, resolved by the colour catalogue or the OCIO config
        OpenExrDefault,  // an image read from OpenEXR without chromaticities: Rec.709, D65
        Unknown,         // nothing says
    };
    Source source = Source::Unknown;
    std::optional<radiance::Chromaticities> chromaticities;  // set unless Unknown
    std::string why_unknown;                                 // for the warning, when Unknown
};

// In this order: `chromaticities` (float[8]) when it defines a colour space; else oiio:ColorSpace
// when the project's colour catalogue knows the name (names and aliases of its OCIO config,
// generated radiance_rgb_... names) or, with OpenColorIO, the active config ($OCIO, else the
// project's) resolves it (a role too) to a linear space; else Rec.709/D65 when the image was read
// from an OpenEXR file (it has OpenEXR's required screenWindow attributes); else Unknown.
ImageColour image_colour(const OIIO::ImageSpec& spec);

}  // namespace radiance_plugin
