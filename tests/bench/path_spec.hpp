// SPDX-License-Identifier: Apache-2.0
// Which implementation a measurement goes through: "lib" (the core library, Radiance's +0.5
// decode), "lib-no-offset" (the core library decoding as rgbe.c does), or "oiio:<format>" (an
// OpenImageIO reader or writer by format name, e.g. oiio:radiance for the plugin).
#pragma once

#include <string>

#include "oiio_paths.hpp"
#include "options.hpp"
#include "radiance/pixel_codec.hpp"

namespace bench {

struct PathSpec {
    bool library = false;
    radiance::DecodeMode decode_mode = radiance::DecodeMode::Radiance;
    OiioTarget oiio;
    bool is_openexr() const { return !library && oiio.format == "openexr"; }
};

// From --path, plus --compression and --half for OpenEXR.
bool parse_path_spec(const Options& options, PathSpec* out, std::string* error);

}  // namespace bench
