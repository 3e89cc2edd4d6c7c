// SPDX-License-Identifier: Apache-2.0
// Radiance's colour spaces in OpenColorIO: generating configs and converting pixels.
//
// The library radiance::colour_ocio, the only part that uses OpenColorIO (this header does not
// include OpenColorIO's).
//
// Every colour space is made from a ColourSpaceDefinition (colour_catalog.hpp): a matrix computed
// from chromaticities (RGB -> CIE XYZ, Bradford adaptation of the white to D65), plus the sRGB
// curve for the one encoded space. In a user's config the space is attached to one the config
// already has and whose colorimetry is known (its aces_interchange role, a scene-referred CIE
// XYZ-D65 or a linear Rec.709 space), so conversions between Radiance's spaces and the user's are
// exact.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radiance/colour_catalog.hpp"
#include "radiance/status.hpp"

namespace radiance {

// What generate_ocio_config makes.
struct OcioConfigRequest {
    // "" for the project's own config (radiance.ocio, installed in share/radiance-oiio/ocio/);
    // otherwise a config file
    // to extend, or an ocio:// URI when the OpenColorIO in use has built-in configs (2.2+).
    std::string base;
    // Further colour spaces to add, by name: generated names (colour_space_for_primaries of a
    // picture's PRIMARIES) or standard ones. Names the config already resolves are left alone.
    std::vector<std::string> extra_spaces;
};

// The config as YAML text, loadable by OpenColorIO 2.1 and later.
// With a base, every space of standard_colour_spaces() the base does not resolve (by name or
// alias) is added, and "linear" becomes an alias of the base's linear Rec.709 space when it does
// not resolve. Errors: base unreadable, no space to attach to, a name that is not a colour space.
Status generate_ocio_config(const OcioConfigRequest& request, std::string* yaml);

// The names an OCIO config has for the colour space `name` resolves to (a name, alias or role):
// the space's own name, then its aliases. Empty when the config cannot be read, lacks the name or
// calls the space data. config: a file; "" means $OCIO when set, else the project's own config.
std::vector<std::string> config_colour_space_names(const std::string& config,
                                                   const std::string& name);

// Converts float RGB pixels from a picture's chromaticities to a named colour space of a config,
// through an OpenColorIO processor. For the plugin's open-time conversion hint.
//
// Typical use (the plugin, at open time):
//   std::unique_ptr<PixelConverter> converter;
//   Status s = PixelConverter::create("", picture_primaries, "ACEScg", &converter);
//   ... for each decoded scanline: converter->apply(floats, width, nchannels);
//   spec["oiio:ColorSpace"] = converter->target_name();
//   if (converter->target_primaries()) spec["chromaticities"] = *converter->target_primaries();
//   else erase "chromaticities".
class PixelConverter {
public:
    // config: an OCIO config file or URI; "" means $OCIO when set, else the project's own config
    // (built in memory, identical to the installed share/radiance-oiio/ocio/radiance.ocio).
    // from: the picture's chromaticities (kStandardPrimaries when the header has no PRIMARIES,
    // kXyzPrimaries for XYZE). When the config does not have the picture's space
    // (colour_space_for_primaries), it is added to a private copy of the config, not to the file.
    // to: any colour space name (or alias, or role) the config resolves.
    // Errors: config unreadable, `to` unknown, chromaticities that define no colour space.
    static Status create(const std::string& config, const Chromaticities& from,
                         const std::string& to, std::unique_ptr<PixelConverter>* out);

    // Convert in place `pixel_count` pixels of `channels` floats each (channels >= 3); the first
    // three channels are R, G, B, the rest are left as they are. Thread-safe; one matrix product
    // per pixel (OCIO's CPU processor).
    void apply(float* pixels, int64_t pixel_count, int channels) const;

    // The target's name as the config spells it (aliases resolved), for oiio:ColorSpace.
    const std::string& target_name() const { return target_name_; }
    // The target's chromaticities when it is one of the project's spaces or a generated one
    // (kXyzPrimaries for both XYZ spaces); nullopt when unknown, and then the picture's
    // chromaticities attribute should be dropped, not kept stale.
    const std::optional<Chromaticities>& target_primaries() const { return target_primaries_; }

    ~PixelConverter();

private:
    struct Processor;
    PixelConverter() = default;
    std::shared_ptr<const Processor> processor_;
    std::string target_name_;
    std::optional<Chromaticities> target_primaries_;
};

}  // namespace radiance
