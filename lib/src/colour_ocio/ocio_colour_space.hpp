// SPDX-License-Identifier: Apache-2.0
// Turning the project's colour space definitions into OpenColorIO colour spaces (internal).
#pragma once

#include <OpenColorIO/OpenColorIO.h>

#include <optional>
#include <string>

#include "radiance/colour_catalog.hpp"
#include "radiance/status.hpp"

namespace radiance::ocio_detail {

namespace OCIO = OCIO_NAMESPACE;

// A scene-referred colour space of a config whose colorimetry is known, to which new spaces are
// attached: new -> anchor by a computed matrix, then anchor -> the config's reference by the
// anchor's own transform.
struct Anchor {
    std::string name;                           // its name in the config (for messages)
    OCIO::ConstTransformRcPtr to_reference;     // null when the anchor is the reference itself
    Matrix3 from_xyz_d65 = matrix3::kIdentity;  // CIE XYZ (D65 neutral) -> anchor RGB
};

// The anchor of the project's own config: its reference space, CIE XYZ with D65 neutral.
Anchor reference_anchor();
// An anchor in a user's config: its aces_interchange role, else a scene-referred CIE XYZ-D65
// (lin_ciexyzd65_scene), else linear Rec.709 (lin_rec709, lin_srgb, "Linear Rec.709 (sRGB)").
// Errors when the config has none of them.
Status find_anchor(const OCIO::Config& config, Anchor* out);

// The OCIO colour space for `definition`, attached to `anchor`, keeping only the aliases the
// config does not already resolve (OCIO refuses an alias that names another space).
OCIO::ColorSpaceRcPtr make_colour_space(const ColourSpaceDefinition& definition,
                                        const Anchor& anchor, const OCIO::Config& config);

// True when the config resolves the definition's name or one of its aliases.
bool config_resolves(const OCIO::Config& config, const ColourSpaceDefinition& definition);

// An editable copy of `config`, repairing what OCIO 2.1's createEditableCopy loses (the default
// view transform, OCIO issue #1885), which would otherwise silently change scene-to-display
// conversions.
OCIO::ConfigRcPtr editable_copy(const OCIO::ConstConfigRcPtr& config);

// Load a config file or URI; "" gives the project's own config.
Status load_config(const std::string& path_or_uri, OCIO::ConstConfigRcPtr* out);

// The project's own config (plugin/ocio/radiance.ocio is this, serialized).
OCIO::ConstConfigRcPtr make_radiance_config();

// Run `body`, turning an OpenColorIO exception into a failed Status that names `what`.
template <typename Body>
Status guard_ocio(const std::string& what, Body&& body) {
    try {
        return body();
    } catch (const OCIO::Exception& e) {
        return Status::failure(ErrorKind::InvalidArgument, what + ": OpenColorIO: " + e.what());
    }
}

}  // namespace radiance::ocio_detail
