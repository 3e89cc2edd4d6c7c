// SPDX-License-Identifier: Apache-2.0
// Internal: finding new-RLE scanline records by their 4-byte start (2, 2, length >> 8,
// length & 255) without parsing what comes before them, so that threads can start decoding in
// the middle of the data. A match is only a candidate: the same bytes can occur inside a record,
// so whoever uses one must confirm it by parsing up to it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace radiance {

struct ScanlineMarker {
    uint8_t bytes[4];
};

// The start of every new-RLE record of scanlines of `length` pixels (8 <= length < 32768).
ScanlineMarker new_rle_marker(int length);

// Appends to `found`, in order, every position in [from, to) of data[0, size) where `marker`
// starts and lies wholly inside the data. Stops, returning false, once `found` holds more than
// `most` (a bound on memory whatever the data).
bool find_markers(const uint8_t* data, size_t size, size_t from, size_t to, ScanlineMarker marker,
                  size_t most, std::vector<int64_t>* found);

}  // namespace radiance
