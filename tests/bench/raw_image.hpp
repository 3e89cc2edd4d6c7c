// SPDX-License-Identifier: Apache-2.0
// Float RGB rasters as the benchmark exchanges them: raw float32, three per pixel, rows in file
// scanline order, no header (the layout `pvalue -h -H -df` writes and `pvalue -r -h -H -df` reads).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bench {

struct FloatImage {
    int width = 0;   // pixels per scanline
    int height = 0;  // scanlines
    std::vector<float> rgb;
    size_t pixel_count() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

// Read a raw file that must hold exactly width * height * 3 floats. Returns what failed, or "".
std::string load_raw_rgb(const std::string& path, int width, int height, FloatImage* out);
std::string save_raw_rgb(const std::string& path, const FloatImage& image);

// A buffer whose every page has already been written: timings must not include the first-touch
// page faults, which cost more than decoding for large pictures (performance-notes section 2).
std::vector<float> warmed_buffer(size_t floats);

}  // namespace bench
