// SPDX-License-Identifier: Apache-2.0
// Constructors for the two adapters, so plugin_exports.cpp needs neither class definition.
#pragma once

#include <OpenImageIO/imageio.h>

namespace radiance_plugin {

// The format name OIIO knows this plugin by; it prefixes every exported symbol.
constexpr const char* kFormatName = "radiance";

OIIO::ImageInput* create_radiance_input();
OIIO::ImageOutput* create_radiance_output();

}  // namespace radiance_plugin
