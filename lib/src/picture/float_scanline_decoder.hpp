// SPDX-License-Identifier: Apache-2.0
// Internal: decodes a picture's scanlines one at a time into floats, each converted while its
// bytes are still in the first-level cache. It holds the scratch for that, so each thread that
// decodes needs its own.
#pragma once

#include <cstdint>
#include <vector>

#include "radiance/byte_cursor.hpp"
#include "radiance/picture_reader.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/status.hpp"

namespace radiance {

class FloatScanlineDecoder {
public:
    FloatScanlineDecoder(const PixelFormat& format, int length, DecodeMode mode,
                         OutputCaching caching);
    // Decode the scanline at the cursor into format.channels floats per pixel at `row`.
    Status decode(ByteCursor& in, float* row);

private:
    PixelFormat format_;
    int length_;
    DecodeMode mode_;
    OutputCaching caching_;
    size_t plane_stride_;
    std::vector<uint8_t> scratch_;  // four RGBE planes, or one spectral scanline's bytes
};

}  // namespace radiance
