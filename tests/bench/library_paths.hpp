// SPDX-License-Identifier: Apache-2.0
// The benchmarked paths through this project's core library, with no OpenImageIO in between.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "raw_image.hpp"

namespace bench {

// Scanline length and count of an RGBE/XYZE picture.
bool library_probe(const std::string& path, int* width, int* height, std::string* error);

// Open and decode the whole picture into `out` (width * height * 3 floats, file scanline order).
bool library_decode(const std::string& path, int threads, radiance::DecodeMode mode, float* out,
                    size_t floats, std::string* error);

// Encode `image` as a standard-orientation RGBE picture.
bool library_encode(const FloatImage& image, int threads, const std::string& path,
                    std::string* error);

// What iinfo needs: open the picture, which parses the header and resolution line only.
bool library_open_header(const std::string& path, std::string* error);

// The stored RGBE bytes of every pixel, for comparing encoders pixel by pixel.
bool library_read_rgbe(const std::string& path, int* width, int* height,
                       std::vector<uint8_t>* bytes, std::string* error);

// Everything after the resolution line: the scanline records exactly as the encoder laid them out.
bool library_read_scanline_records(const std::string& path, std::vector<uint8_t>* bytes,
                                   std::string* error);

}  // namespace bench
