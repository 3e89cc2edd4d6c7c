// SPDX-License-Identifier: Apache-2.0
#include "image_colour.hpp"

#include <algorithm>
#include <cstring>

#include "radiance/colour_catalog.hpp"
#ifdef RADIANCE_HAVE_OCIO
#include "colour_conversion.hpp"
#endif

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::Chromaticities;

std::optional<Chromaticities> chromaticities_attribute(const ImageSpec& spec) {
    const OIIO::ParamValue* p = spec.find_attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8));
    if (!p) return std::nullopt;
    float values[8];
    std::memcpy(values, p->data(), sizeof values);
    Chromaticities c;
    std::copy(values, values + 8, c.begin());
    return c;
}

// The primaries of a named colour space; the XYZ set for CIE XYZ (the catalogue's reference).
std::optional<Chromaticities> named_space(const std::string& name) {
    std::optional<Chromaticities> c = radiance::primaries_of_space_named({name});
#ifdef RADIANCE_HAVE_OCIO
    // A role, or a config's own name for a space the catalogue knows under an alias.
    if (!c) c = radiance::primaries_of_space_named(active_config_names(name));
#endif
    // A generated name can spell degenerate primaries (radiance_rgb_0_0_0_0_0_0_0_0).
    if (c && radiance::degenerate_chromaticities(*c)) return std::nullopt;
    return c;
}

}  // namespace

ImageColour image_colour(const ImageSpec& spec) {
    ImageColour colour;
    std::string why;
    if (const auto c = chromaticities_attribute(spec)) {
        const auto degenerate = radiance::degenerate_chromaticities(*c);
        if (!degenerate) {
            colour.source = ImageColour::Source::Chromaticities;
            colour.chromaticities = c;
            return colour;
        }
        why = "its chromaticities define no colour space (" + *degenerate + ")";
    }
    const std::string name = spec.get_string_attribute("oiio:ColorSpace");
    if (!name.empty()) {
        if (const auto c = named_space(name)) {
            colour.source = ImageColour::Source::ColourSpace;
            colour.chromaticities = c;
            return colour;
        }
        why += std::string(why.empty() ? "" : "; ") + "its oiio:ColorSpace \"" + name +
               "\" is not a linear colour space of the colour catalogue or the OCIO config";
    }
    // OIIO's OpenEXR reader always sets OpenEXR's required header attributes.
    if (spec.find_attribute("screenWindowWidth") && spec.find_attribute("screenWindowCenter")) {
        colour.source = ImageColour::Source::OpenExrDefault;
        colour.chromaticities = radiance::kRec709Primaries;
        return colour;
    }
    colour.why_unknown = why.empty() ? "it has no chromaticities and no oiio:ColorSpace" : why;
    return colour;
}

}  // namespace radiance_plugin
