// SPDX-License-Identifier: Apache-2.0
// Literal scanline records from the spec (A.4, A.8) and small helpers to build and decode them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance::test {

using ByteVector = std::vector<uint8_t>;

inline ByteVector concat(std::initializer_list<ByteVector> parts) {
    ByteVector out;
    for (const ByteVector& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

inline ByteVector repeat_pixel(const ByteVector& px, int times) {
    ByteVector out;
    for (int i = 0; i < times; ++i) out.insert(out.end(), px.begin(), px.end());
    return out;
}

// Row 0 of samples/rle20.hdr as pixels, read off the component streams the spec lists.
inline ByteVector rle20_row0_pixels() {
    const uint8_t r[20] = {0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0xcc, 0xcc,
                           0x99, 0xcc, 0x80, 0x99, 0xb3, 0xcc, 0xe6, 0x80, 0x8c, 0x99};
    const uint8_t g[20] = {0x40, 0x40, 0x40, 0x40, 0x40, 0x40, 0x80, 0x80, 0x66, 0x66,
                           0x4c, 0x66, 0x40, 0x4c, 0x59, 0x66, 0x73, 0x40, 0x46, 0x4c};
    const uint8_t b[20] = {0x20, 0x20, 0x20, 0x20, 0x20, 0x20, 0x80, 0x80, 0x14, 0x0a,
                           0x05, 0x05, 0x02, 0x02, 0x02, 0x02, 0x02, 0x01, 0x01, 0x01};
    const uint8_t e[20] = {0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0x82, 0x82, 0x7d, 0x7e,
                           0x7f, 0x7f, 0x80, 0x80, 0x80, 0x80, 0x80, 0x81, 0x81, 0x81};
    ByteVector px;
    for (int i = 0; i < 20; ++i) px.insert(px.end(), {r[i], g[i], b[i], e[i]});
    return px;
}

// The encoded row 0, exactly as printed in spec A.4.
inline ByteVector rle20_row0_encoded() {
    return {0x02, 0x02, 0x00, 0x14,
            // R
            0x88, 0x80, 0x0c, 0xcc, 0xcc, 0x99, 0xcc, 0x80, 0x99, 0xb3, 0xcc, 0xe6, 0x80, 0x8c,
            0x99,
            // G
            0x86, 0x40, 0x0e, 0x80, 0x80, 0x66, 0x66, 0x4c, 0x66, 0x40, 0x4c, 0x59, 0x66, 0x73,
            0x40, 0x46, 0x4c,
            // B
            0x86, 0x20, 0x06, 0x80, 0x80, 0x14, 0x0a, 0x05, 0x05, 0x85, 0x02, 0x83, 0x01,
            // E
            0x86, 0x81, 0x06, 0x82, 0x82, 0x7d, 0x7e, 0x7f, 0x7f, 0x85, 0x80, 0x83, 0x81};
}

struct DecodeResult {
    Status status;
    ByteVector pixels;
    ScanlineEncoding encoding = ScanlineEncoding::Flat;
    int64_t end_offset = -1;
};

// Decode one 4-byte-pixel scanline from the start of `record`.
inline DecodeResult decode_one(const ByteVector& record, int length) {
    auto src = memory_source(record.data(), record.size(), "scan");
    ByteCursor cursor(*src, 0);
    DecodeResult r;
    r.pixels.assign(static_cast<size_t>(length) * 4, 0xee);
    r.status = decode_scanline4(cursor, length, r.pixels.data(), &r.encoding);
    r.end_offset = cursor.offset();
    return r;
}

}  // namespace radiance::test
