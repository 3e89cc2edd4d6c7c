// SPDX-License-Identifier: Apache-2.0
#include "picture_limits.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace radiance::detail {
namespace {

std::string bytes_text(int64_t n) {
    char text[32];
    if (n >= (int64_t(1) << 30))
        std::snprintf(text, sizeof text, "%.1f GiB", double(n) / double(int64_t(1) << 30));
    else if (n >= (int64_t(1) << 20))
        std::snprintf(text, sizeof text, "%.1f MiB", double(n) / double(int64_t(1) << 20));
    else std::snprintf(text, sizeof text, "%lld bytes", static_cast<long long>(n));
    return text;
}

Status too_large(const std::string& why) { return Status::failure(ErrorKind::TooLarge, why); }

// Decoded sizes are checked only above this; below it even a crafted file costs little.
constexpr int64_t kRatioCheckedFrom = int64_t(1) << 30;

}  // namespace

int64_t min_scanline_bytes(const PixelFormat& format, int64_t length) {
    // Spectral scanlines are always flat.
    if (format.model == ColourModel::Spectral) return length * format.bytes_per_pixel();
    // RGBE and XYZE: old-style runs are the shortest of the three encodings at every length (a
    // new-RLE scanline spends 4 bytes on its marker and 2 on every run of at most 127 values of
    // each component). The first pixel is literal; each (1,1,1,n) marker after it repeats n times
    // 256 to the power of the markers before it, so 1 + m markers cover up to 256^m pixels.
    int64_t bytes = 4;
    for (int64_t covered = 1; covered < length; covered *= 256) bytes += 4;
    return bytes;
}

Status check_picture_size(const PixelFormat& format, int64_t length, int64_t count,
                          int64_t data_offset, int64_t source_size, const ReaderOptions& options) {
    for (const int64_t side : {length, count})
        if (side > options.max_dimension)
            return too_large(std::to_string(side) + " pixels on a side, over the limit of " +
                             std::to_string(options.max_dimension) +
                             " (ReaderOptions::max_dimension)");
    const int64_t samples = int64_t(format.channels) * int64_t(sizeof(float));
    if (length > 0 && count > 0 && length > options.max_image_bytes / count / samples)
        return too_large(std::to_string(length) + " x " + std::to_string(count) + " x " +
                         std::to_string(format.channels) + " floats, over the limit of " +
                         bytes_text(options.max_image_bytes) + " (ReaderOptions::max_image_bytes)");
    if (length * format.bytes_per_pixel() > options.max_scanline_bytes)
        return too_large("scanlines longer than " + std::to_string(options.max_scanline_bytes) +
                         " bytes (ReaderOptions::max_scanline_bytes)");
    if (source_size < 0) return {};

    const int64_t left = std::max<int64_t>(0, source_size - data_offset);
    const int64_t smallest = min_scanline_bytes(format, length);
    if (count > 0 && smallest > left / count)
        return Status::failure(ErrorKind::TooLarge,
                               std::to_string(count) + " scanlines of " + std::to_string(length) +
                                   " pixels need at least " + std::to_string(smallest) +
                                   " bytes each, and only " + std::to_string(left) + " are left")
            .at_offset(data_offset);
    const int64_t decoded = length * count * samples;
    if (decoded > kRatioCheckedFrom && decoded / options.max_compression_ratio > left)
        return too_large(bytes_text(decoded) + " of pixels from " + bytes_text(left) +
                         " of data, over " + std::to_string(options.max_compression_ratio) +
                         " to 1 (ReaderOptions::max_compression_ratio; Radiance's writers stay "
                         "under 200 to 1)");
    return {};
}

}  // namespace radiance::detail
