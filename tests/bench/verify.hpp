// SPDX-License-Identifier: Apache-2.0
// After the timed runs: what a path produced, compared with the exact values (and, for encoders,
// with the RGBE bytes Radiance's own encoder wrote for the same values).
#pragma once

#include <string>

#include "accuracy.hpp"
#include "json_line.hpp"
#include "raw_image.hpp"

namespace bench {

void add_error_stats(const ErrorStats& stats, JsonLine* json);

// An encoded file, read back and compared with `exact`. RGBE files are decoded with the library's
// Radiance (+0.5) decode, so every encoder is judged by the same decoder; OpenEXR files are read
// through OIIO, which is lossless for what was stored. When `reference` names an RGBE picture, the
// stored bytes are also compared with it, pixel by pixel and as scanline records (the same run
// and literal choices, byte for byte, after the header).
bool verify_encoded(const FloatImage& exact, const std::string& path, bool is_openexr,
                    const std::string& reference, JsonLine* json, std::string* error);

}  // namespace bench
