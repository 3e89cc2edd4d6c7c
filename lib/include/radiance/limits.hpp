// SPDX-License-Identifier: Apache-2.0
// The guards against hostile files that every reader in this library applies, so that pictures,
// render layers and matrices refuse the same things at open, before anything is allocated: a
// header too long, a side too long, a decoded image too large, a scanline too long to buffer.
// The defaults are OpenImageIO 3.2's own (limits:resolution, limits:imagesize_MB).
#pragma once

#include <cstdint>

#include "radiance/info_header.hpp"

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

}  // namespace radiance
