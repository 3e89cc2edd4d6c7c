// SPDX-License-Identifier: Apache-2.0
#include "scanline_markers.hpp"

#include <algorithm>

#include "simd_dispatch.hpp"

namespace radiance {
namespace {

// The vector loops compare only bytes 2 and 3 of each position, the scanline length: in pixel
// data they match far less often than the two 2s do. Two compares instead of four halve the
// vector work, and the few positions that pass are checked for bytes 0 and 1 one at a time.
// Appends the positions flagged in `bits` (bit k for position at + k) whose bytes 0 and 1
// match too.
inline void add_matches(uint64_t bits, const uint8_t* data, size_t at, ScanlineMarker m,
                        std::vector<int64_t>* found) {
    for (; bits; bits &= bits - 1) {
        const size_t p = at + static_cast<size_t>(__builtin_ctzll(bits));
        if (data[p] == m.bytes[0] && data[p + 1] == m.bytes[1])
            found->push_back(static_cast<int64_t>(p));
    }
}

// Positions [p, to), one at a time.
void find_tail(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
               std::vector<int64_t>* found) {
    for (; p < to; ++p)
        if (data[p + 2] == m.bytes[2] && data[p + 3] == m.bytes[3])
            add_matches(1, data, p, m, found);
}

// Positions [p, to), 16 at a time. Returns where it stopped.
size_t find_blocks16(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
                     std::vector<int64_t>* found) {
#if RADIANCE_SSE2_KERNELS
    if (!use_sse2()) return p;
    const __m128i want2 = _mm_set1_epi8(static_cast<char>(m.bytes[2]));
    const __m128i want3 = _mm_set1_epi8(static_cast<char>(m.bytes[3]));
    for (; p + 16 <= to; p += 16) {
        const __m128i v2 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + p + 2));
        const __m128i v3 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + p + 3));
        const __m128i both = _mm_and_si128(_mm_cmpeq_epi8(v2, want2), _mm_cmpeq_epi8(v3, want3));
        add_matches(static_cast<uint32_t>(_mm_movemask_epi8(both)), data, p, m, found);
    }
#else
    (void)data, (void)to, (void)m, (void)found;
#endif
    return p;
}

#if RADIANCE_AVX2_KERNELS
// Positions [p, p + 32) whose bytes 2 and 3 match, as bits.
RADIANCE_AVX2 inline uint32_t length_matches32(const uint8_t* data, size_t p, __m256i want2,
                                               __m256i want3) {
    const __m256i v2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + p + 2));
    const __m256i v3 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + p + 3));
    return static_cast<uint32_t>(_mm256_movemask_epi8(
        _mm256_and_si256(_mm256_cmpeq_epi8(v2, want2), _mm256_cmpeq_epi8(v3, want3))));
}

// Positions [p, to), 64 at a time.
RADIANCE_AVX2 size_t find_blocks64(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
                                   std::vector<int64_t>* found) {
    const __m256i want2 = _mm256_set1_epi8(static_cast<char>(m.bytes[2]));
    const __m256i want3 = _mm256_set1_epi8(static_cast<char>(m.bytes[3]));
    for (; p + 64 <= to; p += 64) {
        const uint64_t bits = length_matches32(data, p, want2, want3) |
                              uint64_t(length_matches32(data, p + 32, want2, want3)) << 32;
        add_matches(bits, data, p, m, found);
    }
    return p;
}
#endif

}  // namespace

ScanlineMarker new_rle_marker(int length) {
    return {{2, 2, static_cast<uint8_t>(length >> 8), static_cast<uint8_t>(length & 255)}};
}

bool find_markers(const uint8_t* data, size_t size, size_t from, size_t to, ScanlineMarker marker,
                  size_t most, std::vector<int64_t>* found) {
    // Every position below `to` then has its four bytes inside the data, so the block loops
    // may load 3 bytes past their last position.
    to = std::min(to, size >= 4 ? size - 3 : 0);
    // In stretches, so that the bound is checked before matches can pile up.
    constexpr size_t kStretch = 1 << 14;
    for (size_t p = from; p < to && found->size() <= most;) {
        const size_t stop = std::min(to, p + kStretch);
#if RADIANCE_AVX2_KERNELS
        if (use_avx2()) p = find_blocks64(data, p, stop, marker, found);
#endif
        p = find_blocks16(data, p, stop, marker, found);
        find_tail(data, p, stop, marker, found);
        p = stop;
    }
    return found->size() <= most;
}

}  // namespace radiance
