// SPDX-License-Identifier: Apache-2.0
// Radiance's portable binary numbers, as octrees store them: big-endian two's-complement integers
// of 1..8 bytes, and 5-byte reals (a 4-byte mantissa scaled by 0x7fffffff, a 1-byte exponent).
#pragma once

#include <cstddef>
#include <cstdint>

namespace radiance {

constexpr size_t kOctreeRealBytes = 5;

// Decode `size` bytes (1..8), sign-extending the first: ff ff ff ff reads as -1. Inline: the tree
// reader calls it for every set member.
inline int64_t decode_octree_int(const uint8_t* bytes, int size) {
    // Unsigned arithmetic, so that shifting a negative value is well defined.
    uint64_t value = (bytes[0] & 0x80) ? ~uint64_t(0) : 0;
    for (int i = 0; i < size; ++i) value = (value << 8) | bytes[i];
    return static_cast<int64_t>(value);
}
// The low `size` bytes of value, most significant first.
void encode_octree_int(int64_t value, int size, uint8_t* out);
// Whether value survives encode/decode at this size.
bool octree_int_fits(int64_t value, int size);

// The value Radiance's reader gives these 5 bytes (a zero mantissa is 0 whatever the exponent).
double decode_octree_real(const uint8_t bytes[kOctreeRealBytes]);
// The bytes Radiance's writer gives this value, overflow saturating and underflow going to zero;
// false (and nothing written) for NaN and infinities, which Radiance's writer leaves undefined.
bool encode_octree_real(double value, uint8_t out[kOctreeRealBytes]);

}  // namespace radiance
