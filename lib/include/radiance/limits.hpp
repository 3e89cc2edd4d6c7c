// SPDX-License-Identifier: Apache-2.0
// The guards against hostile files that every reader in this library applies, so that pictures,
// render layers and matrices refuse the same things at open, before anything is allocated: a
// header too long, a side too long, a decoded image too large, a scanline too long to buffer.
// The defaults are OpenImageIO 3.2's own (limits:resolution, limits:imagesize_MB).
#pragma once

#include <cstdint>

#include "radiance/info_header.hpp"
#include "radiance/status.hpp"

namespace radiance {

constexpr int64_t kDefaultMaxDimension = int64_t(1) << 20;
constexpr int64_t kDefaultMaxScanlineBytes = int64_t(1) << 30;
// min(32 GiB, physical memory).
int64_t default_max_image_bytes();

struct RasterLimits {
    HeaderLimits header;
    // Width or height (matrices: rows or columns) over this many pixels.
    int64_t max_dimension = kDefaultMaxDimension;
    // Decoded images (matrices: their float values) over this many bytes.
    int64_t max_image_bytes = default_max_image_bytes();
    // Scanlines (matrix rows) of more stored or decoded bytes than this.
    int64_t max_scanline_bytes = kDefaultMaxScanlineBytes;
};

// Refuse (ErrorKind::TooLarge, naming the limit) a raster of `length` x `count` (pixels a scanline,
// scanlines; matrices: columns, rows) that decodes to `decoded_bytes` bytes a pixel and stores
// `stored_bytes` bytes a pixel.
Status check_raster_limits(const RasterLimits& limits, int64_t length, int64_t count,
                           int64_t decoded_bytes, int64_t stored_bytes);

}  // namespace radiance
