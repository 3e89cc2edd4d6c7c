// SPDX-License-Identifier: Apache-2.0
// The open-time guards of PictureReader against decompression bombs: what the dimensions and the
// decoded size may be (ReaderOptions), and what the file's remaining bytes can hold.
#pragma once

#include <cstdint>

#include "radiance/picture_reader.hpp"

namespace radiance::detail {

// The fewest bytes any encoding Radiance reads can spend on a scanline of `length` pixels.
int64_t min_scanline_bytes(const PixelFormat& format, int64_t length);

// Refuses (ErrorKind::TooLarge, naming the limit) a picture of `length` x `count` pixels whose
// data starts at `data_offset` of a source of `source_size` bytes (negative: unknown), when it
// breaks a limit of `options` or cannot fit in the bytes the source has left.
Status check_picture_size(const PixelFormat& format, int64_t length, int64_t count,
                          int64_t data_offset, int64_t source_size, const ReaderOptions& options);

}  // namespace radiance::detail
