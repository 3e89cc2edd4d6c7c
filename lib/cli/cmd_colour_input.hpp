// SPDX-License-Identifier: Apache-2.0
// What the colour subcommands take as a colour space: a picture, or eight chromaticities.
#pragma once

#include <string>

#include "commands.hpp"
#include "radiance/info_header.hpp"
#include "radiance/status.hpp"

namespace radiance::cli {

// The chromaticities of a picture file's pixels (radiance::pixel_chromaticities); spectral pictures
// have none and are refused.
Status picture_chromaticities(const std::string& path, Chromaticities* out);

// Eight numbers rx ry gx gy bx by wx wy from args[first...]; false if there are not eight numbers.
bool parse_chromaticities(const Args& args, size_t first, Chromaticities* out);

}  // namespace radiance::cli
