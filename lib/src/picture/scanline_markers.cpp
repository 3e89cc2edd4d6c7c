#include "scanline_markers.hpp"

#include <algorithm>

#include "simd_dispatch.hpp"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace radiance {
namespace {

// Appends the positions flagged in `bits` (bit k for position at + k).
inline void add_matches(uint32_t bits, size_t at, std::vector<int64_t>* found) {
    for (; bits; bits &= bits - 1)
        found->push_back(static_cast<int64_t>(at) + __builtin_ctz(bits));
}

// Positions [p, to): one byte compare rules out almost every position.
void find_tail(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
               std::vector<int64_t>* found) {
    for (; p < to; ++p)
        if (data[p] == m.bytes[0] && data[p + 1] == m.bytes[1] && data[p + 2] == m.bytes[2] &&
            data[p + 3] == m.bytes[3])
            add_matches(1, p, found);
}

// Positions [p, to), 16 at a time: the four bytes of each are compared in four shifted loads.
// Returns where it stopped.
size_t find_blocks16(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
                     std::vector<int64_t>* found) {
#if defined(__SSE2__)
    __m128i want[4];
    for (int k = 0; k < 4; ++k) want[k] = _mm_set1_epi8(static_cast<char>(m.bytes[k]));
    for (; p + 16 <= to; p += 16) {
        __m128i all = _mm_set1_epi8(-1);
        for (int k = 0; k < 4; ++k) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + p + k));
            all = _mm_and_si128(all, _mm_cmpeq_epi8(v, want[k]));
        }
        add_matches(static_cast<uint32_t>(_mm_movemask_epi8(all)), p, found);
    }
#else
    (void)data, (void)to, (void)m, (void)found;
#endif
    return p;
}

#if RADIANCE_AVX2_KERNELS
RADIANCE_AVX2 size_t find_blocks32(const uint8_t* data, size_t p, size_t to, ScanlineMarker m,
                                   std::vector<int64_t>* found) {
    __m256i want[4];
    for (int k = 0; k < 4; ++k) want[k] = _mm256_set1_epi8(static_cast<char>(m.bytes[k]));
    for (; p + 32 <= to; p += 32) {
        __m256i all = _mm256_set1_epi8(-1);
        for (int k = 0; k < 4; ++k) {
            const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(data + p + k));
            all = _mm256_and_si256(all, _mm256_cmpeq_epi8(v, want[k]));
        }
        add_matches(static_cast<uint32_t>(_mm256_movemask_epi8(all)), p, found);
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
        if (cpu_has_avx2()) p = find_blocks32(data, p, stop, marker, found);
#endif
        p = find_blocks16(data, p, stop, marker, found);
        find_tail(data, p, stop, marker, found);
        p = stop;
    }
    return found->size() <= most;
}

}  // namespace radiance
