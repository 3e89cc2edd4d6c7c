// SPDX-License-Identifier: Apache-2.0
// Scanline records: the three encodings Radiance reads (flat, old RLE, new RLE) and the two it
// writes (new RLE for lengths in [min_rle_length, 32767], flat otherwise; spectral always flat).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "radiance/byte_cursor.hpp"
#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance {

// The longest scanline new RLE can describe, and the default shortest Radiance 6.0a encodes so.
constexpr int kMaxRleLength = 32767;
constexpr int kDefaultMinRleLength = 17;

enum class ScanlineEncoding { Flat, OldRle, NewRle };

// Decode one scanline of 4-byte pixels (RGBE/XYZE) into out (4 * length bytes), choosing the
// encoding from its first bytes as Radiance does. `encoding`, if given, receives what was found.
// Errors carry the offset; the caller adds the scanline number and source name.
Status decode_scanline4(ByteCursor& in, int length, uint8_t* out,
                        ScanlineEncoding* encoding = nullptr);
// The same parse without storing pixels: finds where the next scanline starts.
Status skip_scanline4(ByteCursor& in, int length);
// The parse of one component of a new-RLE record (the first follows its 4-byte start), without
// storing it: a cheap test of whether bytes that look like a record's start begin one.
Status skip_rle_component(ByteCursor& in, int length);

// Bytes a component plane needs past the scanline length (decoding writes the first 64 values
// of every code, and whole 16-byte blocks after them, whatever the code's count).
constexpr size_t kPlaneSlack = 64;
// The fast form of decode_scanline4: a new-RLE scanline lands in four planes, `plane_stride`
// bytes apart (each at least length + kPlaneSlack), and *planar is set; a flat or old-RLE one
// lands as interleaved 4-byte pixels at `planes` (which must then hold 4 * length bytes).
Status decode_scanline4_planes(ByteCursor& in, int length, uint8_t* planes, size_t plane_stride,
                               bool* planar, ScanlineEncoding* encoding = nullptr);

// Flat scanline of bytes_per_pixel-byte pixels (spectral pictures).
Status decode_scanline_flat(ByteCursor& in, int length, int bytes_per_pixel, uint8_t* out);

// Room a scanline of `length` 4-byte pixels needs in a caller's buffer for the encoders below:
// more than the record keeps, because they copy literals in whole blocks.
size_t scanline4_room(int length);

// Encode one scanline of 4-byte pixels into out (scanline4_room(length) bytes), returning the
// record's size: new RLE when min_rle_length <= length <= 32767, flat otherwise.
// Byte-identical to Radiance 6.0a.
size_t encode_scanline4(const uint8_t* pixels, int length, int min_rle_length, uint8_t* out);
// The same, appended to a vector.
void encode_scanline4(const uint8_t* pixels, int length, int min_rle_length,
                      std::vector<uint8_t>* out);

// The new-RLE record of a scanline held as four component planes, `plane_stride` bytes apart,
// written to out (scanline4_room(length) bytes); returns its size. The caller has checked the
// length is one Radiance run-length encodes.
size_t encode_scanline_planes(const uint8_t* planes, size_t plane_stride, int length, uint8_t* out);

// Encode one component stream with Radiance's run/literal rules (used by encode_scanline4; exposed
// for tests). `values` advances by `stride` bytes per pixel.
void encode_rle_component(const uint8_t* values, int length, int stride, std::vector<uint8_t>* out);

}  // namespace radiance
