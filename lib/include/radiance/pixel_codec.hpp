// SPDX-License-Identifier: Apache-2.0
// Pixel formats and the conversion between shared-exponent bytes and floats.
//
// A pixel is `channels` mantissa bytes followed by one exponent byte: RGBE and XYZE have 3
// channels, spectral pictures 4..24. Decoding is Radiance's (m + 0.5) * 2^(E - 136), with E = 0
// meaning black; encoding is Radiance's exact truncation, computed from the float's bits. Where
// Radiance is undefined or wrong the behaviour is defined here: NaN, negatives and -0 become 0,
// +Inf and values of 2^127 and above clamp to the largest representable value instead of wrapping
// to black.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "radiance/info_header.hpp"
#include "radiance/status.hpp"

namespace radiance {

enum class ColourModel { Rgb, Xyz, Spectral };

struct PixelFormat {
    ColourModel model = ColourModel::Rgb;
    int channels = 3;  // 3 for RGB/XYZ, NCOMP (4..24) for spectral
    int bytes_per_pixel() const { return channels + 1; }
    // The FORMAT= value Radiance writes for it.
    const char* format_name() const;
    bool operator==(const PixelFormat& o) const {
        return model == o.model && channels == o.channels;
    }
};

constexpr int kMinSpectralChannels = 4;
constexpr int kMaxSpectralChannels = 24;

// The pixel format a header describes: FORMAT (missing = RGBE) and, for spectral data, NCOMP.
Status pixel_format_from_header(const InfoHeader& header, PixelFormat* out);

enum class DecodeMode {
    Radiance,  // (m + 0.5) * 2^(E-136): Radiance's values, centred in each truncation bin
    NoOffset,  // m * 2^(E-136): the values of OpenImageIO's builtin reader and rgbe.c
};

// Decode `count` pixels of `channels` mantissas + 1 exponent into channels floats each.
void decode_pixels(const uint8_t* bytes, size_t count, int channels, float* out,
                   DecodeMode mode = DecodeMode::Radiance);

// Whether decoded floats should stay in the caches. A read much larger than the caches evicts
// its own output before anyone reads it, and writing around the caches (non-temporal stores)
// saves fetching every output line from memory first, and leaves the caches to data still to
// be used. The values are the same either way.
enum class OutputCaching { Cached, Streamed };

// Decode `count` RGBE/XYZE pixels held as four planes (three mantissas and the exponent, each
// `plane_stride` bytes apart) into 3 floats each.
void decode_planes(const uint8_t* planes, size_t plane_stride, size_t count, float* out,
                   DecodeMode mode = DecodeMode::Radiance,
                   OutputCaching caching = OutputCaching::Cached);

// Encode `count` pixels of `channels` floats into channels + 1 bytes each.
void encode_pixels(const float* in, size_t count, int channels, uint8_t* bytes);

// Encode `count` RGB/XYZ pixels of 3 floats into four planes (three mantissas and the exponent,
// each `plane_stride` bytes apart): the layout the RLE encoder works on.
void encode_pixels_to_planes(const float* in, size_t count, uint8_t* planes, size_t plane_stride);

// One pixel, the reference definitions every fast path is tested against.
void decode_pixel_reference(const uint8_t* bytes, int channels, float* out, DecodeMode mode);
void encode_pixel_reference(const float* in, int channels, uint8_t* bytes);

}  // namespace radiance
