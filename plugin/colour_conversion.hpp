// SPDX-License-Identifier: Apache-2.0
// The radiance:colorspace read hint: converting a picture's RGB or XYZ pixels to a colour space of
// an OpenColorIO config, at read time.
//
// Two implementations, one per build, behind this one interface:
//   colour_conversion_linked.cpp  OpenImageIO 2.4: the library's PixelConverter, with the
//        OpenColorIO the library links (Debian's 2.1, which OIIO 2.4 itself uses too).
//   colour_conversion_host.cpp    OpenImageIO 3.x: OIIO's own ColorConfig, so the conversion uses
//        the OpenColorIO inside the host's libOpenImageIO (2.4 or 2.5, with the built-in ocio://
//        configs) and the plugin links no OpenColorIO of its own.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radiance/info_header.hpp"
#include "radiance/status.hpp"

namespace radiance_plugin {

class ColourConversion {
public:
    virtual ~ColourConversion() = default;
    // Convert in place `pixel_count` pixels of `channels` floats (channels >= 3): the first three
    // are R, G, B (or X, Y, Z), the rest are left alone. Safe to call from several threads.
    virtual void apply(float* pixels, int64_t pixel_count, int channels) const = 0;
    // The target's name as the config spells it (aliases and roles resolved), for oiio:ColorSpace.
    const std::string& target_name() const { return target_name_; }
    // The target's chromaticities when the project knows them (see primaries_of_space_named);
    // nullopt otherwise, and then the picture's chromaticities attribute is dropped, not left
    // stale.
    const std::optional<radiance::Chromaticities>& target_primaries() const {
        return target_primaries_;
    }

protected:
    std::string target_name_;
    std::optional<radiance::Chromaticities> target_primaries_;
};

// config: an OCIO config file or ocio:// URI; "" means $OCIO when set, else the project's own
// config (plugin/ocio/radiance.ocio). from: the picture's chromaticities. to: a colour space name,
// alias or role of that config. Errors name the config and what is missing.
radiance::Status make_colour_conversion(const std::string& config,
                                        const radiance::Chromaticities& from, const std::string& to,
                                        std::unique_ptr<const ColourConversion>* out);

// The names the active config ($OCIO when set, else the project's) has for the colour space
// `name` resolves to (a name, alias or role): its own name, then its aliases; empty when the config
// lacks it or calls it data. The same OpenColorIO as make_colour_conversion's answers.
std::vector<std::string> active_config_names(const std::string& name);

}  // namespace radiance_plugin
