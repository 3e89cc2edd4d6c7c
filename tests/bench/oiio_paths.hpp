// SPDX-License-Identifier: Apache-2.0
// The benchmarked paths through OpenImageIO: this project's plugin ("radiance", found through
// OIIO_LIBRARY_PATH), OIIO's builtin reader and writer ("hdr"), and OpenEXR ("openexr") as the
// reference for what half and float storage cost and give.
#pragma once

#include <string>

#include "raw_image.hpp"

namespace bench {

struct OiioTarget {
    std::string format;       // an OIIO format name: "radiance", "hdr", "openexr"
    std::string compression;  // OpenEXR only: "none", "zip", "piz"
    bool half = false;        // OpenEXR only: store half instead of float
};

// Both OIIO's global "threads" (and OpenEXR's "exr_threads") and each ImageInput/ImageOutput's
// own threads() are set, so every layer sees the same count.
void oiio_use_threads(int threads);

bool oiio_probe(const OiioTarget& target, const std::string& path, int* width, int* height,
                std::string* error);
// Open the file with the named format and read it whole as float RGB.
bool oiio_decode(const OiioTarget& target, const std::string& path, int threads, float* out,
                 size_t floats, std::string* error);
bool oiio_encode(const OiioTarget& target, const FloatImage& image, int threads,
                 const std::string& path, std::string* error);
// Create and open, as iinfo does, then close.
bool oiio_open_header(const OiioTarget& target, const std::string& path, std::string* error);

}  // namespace bench
