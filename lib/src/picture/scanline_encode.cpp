// SPDX-License-Identifier: Apache-2.0
// Scanline encoding, giving the bytes Radiance 6.0a's writer gives.
//
// Radiance looks for the next run by measuring the run at a position and jumping past it when it
// is shorter than 4. No run of 4 or more can start inside a jumped-over stretch (it would have made
// that stretch's run at least 4 long), so every run it writes starts where a stretch of 4 or more
// equal values starts, wherever the search began. The runs are therefore known before encoding:
// one pass marks equal neighbours in a bit mask, a second turns the mask into the list of those
// stretches, and the last writes literals between them. None of the passes waits on the one
// before it value by value, as Radiance's search does, and their branches rarely depend on the
// data.
#include <algorithm>
#include <cstring>

#include "radiance/scanline_codec.hpp"
#include "simd_dispatch.hpp"

namespace radiance {
namespace {

constexpr int kMinRun = 4;        // shorter repeats are written as literals (or short runs)
constexpr int kLongestRun = 127;  // run code 128 + 127 = 255
constexpr int kLongestLiteral = 128;
// A literal of up to 128 values is copied as a whole 128 bytes (its count byte ahead of it), so
// the output has this much room past what it keeps.
constexpr size_t kOutputSlack = kLongestLiteral + 1;

// memcpy of a literal (at most 128 bytes) without a call: overlapping fixed-size copies that
// stay within both ranges.
inline void copy_literal(uint8_t* dst, const uint8_t* src, size_t n) {
    auto copy_fixed = [&](size_t width) {
        for (size_t k = 0; k + width < n; k += width) std::memcpy(dst + k, src + k, width);
        std::memcpy(dst + n - width, src + n - width, width);
    };
    if (n >= 16) copy_fixed(16);
    else if (n >= 8) copy_fixed(8);
    else if (n >= 4) copy_fixed(4);
    else
        for (size_t k = 0; k < n; ++k) dst[k] = src[k];
}

// Bytes one component stream can take at most: every value literal, plus a count byte per
// 128 values (runs only ever shorten it).
size_t component_bound(int length) {
    return static_cast<size_t>(length) + length / kLongestLiteral + 1;
}

int words_for(int length) { return (length + 63) / 64; }

// Pass 1: bit i of equal[] says v[i] == v[i+1] (never for the last value). Fills
// words_for(length) + 1 words, the last always 0, so pass 2 can read one word ahead. The
// portable form compares 16 values at a time with SSE2 (or one at a time).
struct PortableBits {
    static void equal_neighbours(const uint8_t* v, int length, uint64_t* equal) {
        std::fill(equal, equal + words_for(length) + 1, uint64_t{0});
        int k = 0;
#if RADIANCE_SSE2_KERNELS
        if (use_sse2()) {
            for (; k + 17 <= length; k += 16) {
                const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k));
                const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k + 1));
                const uint64_t same =
                    static_cast<uint16_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(a, b)));
                equal[k / 64] |= same << (k % 64);
            }
        }
#endif
        for (; k + 1 < length; ++k)
            if (v[k] == v[k + 1]) equal[k / 64] |= uint64_t{1} << (k % 64);
    }
    static int trailing_zeros(uint64_t x) { return x ? __builtin_ctzll(x) : 64; }
    static void copy_gap(uint8_t* dst, const uint8_t* src, int) {
        std::memcpy(dst, src, kLongestLiteral);
    }
};

#if RADIANCE_AVX2_KERNELS
struct Avx2Bits {
    // Bits for v[0..31] against v[1..32].
    RADIANCE_AVX2 static uint32_t compare32(const uint8_t* v) {
        const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v));
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + 1));
        return static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(a, b)));
    }
    // Each word is built in a register and stored whole: pass 2 reads the words straight away,
    // and a load cannot be forwarded from two narrower stores still on their way to the cache
    // (it waits for them), which on short planes took as long as the comparisons.
    RADIANCE_AVX2 static void equal_neighbours(const uint8_t* v, int length, uint64_t* equal) {
        if (length < 33) return PortableBits::equal_neighbours(v, length, equal);
        const int words = words_for(length);
        // Every word but the last has all its comparisons inside the plane (v[64w + 64] is
        // still in it).
        for (int w = 0; w + 1 < words; ++w)
            equal[w] = compare32(v + 64 * w) | uint64_t{compare32(v + 64 * w + 32)} << 32;
        // The last word's comparisons run to v[length-2] against v[length-1]: those from
        // v[length-33] on, and those of its first half when that lies wholly inside. Where the
        // two overlap they give the same bits; the ones before the word are shifted out.
        const int k = 64 * (words - 1), base = length - 33;
        uint64_t last = k + 33 <= length ? compare32(v + k) : 0;
        const uint64_t tail = compare32(v + base);
        last |= base >= k ? tail << (base - k) : tail >> (k - base);
        equal[words - 1] = last;
        equal[words] = 0;
    }
    RADIANCE_AVX2 static int trailing_zeros(uint64_t x) { return static_cast<int>(_tzcnt_u64(x)); }
    // The `gap` values of a literal (at most 128; 128 bytes are readable and writable), 64 at a
    // time: most literals between runs are shorter, and copying all 128 would take twice the
    // stores.
    RADIANCE_AVX2 static void copy_gap(uint8_t* dst, const uint8_t* src, int gap) {
        int k = 0;
        do {
            for (int half = 0; half < 64; half += 32)
                _mm256_storeu_si256(
                    reinterpret_cast<__m256i*>(dst + k + half),
                    _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + k + half)));
            k += 64;
        } while (k < gap);
    }
};
#endif

// Where each stretch of 4 or more equal values begins and ends (inclusive), in order.
struct Stretches {
    std::vector<uint32_t> first, last;
    std::vector<uint64_t> equal;
};

// Appends the positions of the set bits of `bits` (word `word`) at out[n], returning the new n.
// Writes 8 positions whatever the count, so out needs 8 slots of room past the last.
template <class Bits>
inline __attribute__((always_inline)) int append_positions(uint64_t bits, int word, uint32_t* out,
                                                           int n) {
    const int count = __builtin_popcountll(bits);
    const uint32_t base = static_cast<uint32_t>(word) * 64;
    for (int i = 0; i < 8; ++i) {
        out[n + i] = base + static_cast<uint32_t>(Bits::trailing_zeros(bits));
        bits &= bits - 1;
    }
    for (int i = 8; i < count; ++i) {
        out[n + i] = base + static_cast<uint32_t>(Bits::trailing_zeros(bits));
        bits &= bits - 1;
    }
    return n + count;
}

// Pass 2: a stretch starts at i when v[i..i+3] are equal and v[i-1] is not v[i]; it ends at i
// when v[i] is not v[i+1] and v[i-3..i] are equal. Returns the number of stretches.
template <class Bits>
inline __attribute__((always_inline)) int find_stretches(const uint8_t* v, int length,
                                                         Stretches* s) {
    const int words = words_for(length);
    const size_t most = static_cast<size_t>(length) / kMinRun + 8;  // + room for append_positions
    if (s->first.size() < most) {
        s->first.resize(most);
        s->last.resize(most);
    }
    if (s->equal.size() < static_cast<size_t>(words) + 1)
        s->equal.resize(static_cast<size_t>(words) + 1);
    uint64_t* equal = s->equal.data();
    Bits::equal_neighbours(v, length, equal);
    int starts = 0, ends = 0;
    uint64_t previous = 0;
    for (int w = 0; w < words; ++w) {
        const uint64_t e = equal[w], next = equal[w + 1];
        const uint64_t back1 = e << 1 | previous >> 63, back2 = e << 2 | previous >> 62,
                       back3 = e << 3 | previous >> 61;  // bit i: v[i-k] == v[i-k+1]
        const uint64_t ahead1 = e >> 1 | next << 63, ahead2 = e >> 2 | next << 62;
        previous = e;
        const uint64_t start_bits = e & ahead1 & ahead2 & ~back1,
                       end_bits = ~e & back1 & back2 & back3;
        if ((start_bits | end_bits) == 0) continue;  // most words of literal-heavy planes
        starts = append_positions<Bits>(start_bits, w, s->first.data(), starts);
        ends = append_positions<Bits>(end_bits, w, s->last.data(), ends);
    }
    return starts;
}

// Whether the `gap` values from v[j] on are 2 or 3 equal ones, which Radiance writes as a short
// run.
inline bool is_short_run(const uint8_t* v, int j, int gap) {
    return (gap == 2 || gap == 3) && v[j + 1] == v[j] && (gap == 2 || v[j + 2] == v[j]);
}

// Writes v[j..beg) as Radiance does: a short run when it is 2 or 3 equal values, otherwise
// literals of at most 128, each copied as a whole 128 bytes while the plane has them.
inline void write_gap(const uint8_t* v, int j, int beg, int length, uint8_t*& o) {
    const int gap = beg - j;
    if (is_short_run(v, j, gap)) {
        *o++ = static_cast<uint8_t>(128 + gap);
        *o++ = v[j];
        return;
    }
    while (j < beg) {
        const int n = std::min(beg - j, kLongestLiteral);
        *o++ = static_cast<uint8_t>(n);
        if (j + kLongestLiteral <= length) std::memcpy(o, v + j, kLongestLiteral);
        else copy_literal(o, v + j, static_cast<size_t>(n));
        o += n;
        j += n;
    }
}

// Encodes one contiguous plane into `out`, which has room for component_bound(length) +
// kOutputSlack bytes; returns the bytes used.
template <class Bits>
inline __attribute__((always_inline)) size_t encode_plane_with(const uint8_t* v, int length,
                                                               uint8_t* out) {
    thread_local Stretches stretches;
    const int count = find_stretches<Bits>(v, length, &stretches);
    const uint32_t* first = stretches.first.data();
    const uint32_t* last = stretches.last.data();
    uint8_t* o = out;
    int j = 0;  // first value not yet written
    for (int r = 0; r < count; ++r) {
        int beg = static_cast<int>(first[r]);
        const int gap = beg - j;
        if (gap <= kLongestLiteral && j + kLongestLiteral <= length) {
            // One literal or short run, written without a branch: both start with the gap's
            // count byte and first value, and the literal's other values are copied regardless.
            // Whether it is a short run is worked out from values read whatever the gap (they
            // are in the plane): gaps of 2 and 3 are common and follow no pattern a branch
            // predictor could learn.
            const int first_value = v[j];
            const int same1 = v[j + 1] == first_value, same2 = v[j + 2] == first_value;
            const int is_short =
                (static_cast<unsigned>(gap - 2) <= 1) & same1 & (same2 | (gap == 2));
            o[0] = static_cast<uint8_t>(gap + 128 * is_short);
            Bits::copy_gap(o + 1, v + j, gap);
            const int literal = gap + (gap != 0);  // nothing at all for no gap
            o += literal + is_short * (2 - literal);
        } else {
            write_gap(v, j, beg, length, o);
        }
        int run = static_cast<int>(last[r]) - beg + 1;
        j = beg + run;
        if (run >= kLongestRun) {  // written 127 at a time; a remainder under 4 joins the next gap
            for (; run >= kLongestRun; run -= kLongestRun, beg += kLongestRun) {
                o[0] = 128 + kLongestRun;
                o[1] = v[beg];
                o += 2;
            }
            if (run < kMinRun) {
                j = beg;
                continue;
            }
        }
        o[0] = static_cast<uint8_t>(128 + run);
        o[1] = v[beg];
        o += 2;
    }
    write_gap(v, j, length, length, o);
    return static_cast<size_t>(o - out);
}

#if RADIANCE_AVX2_KERNELS
RADIANCE_AVX2 size_t encode_plane_avx2(const uint8_t* v, int length, uint8_t* out) {
    return encode_plane_with<Avx2Bits>(v, length, out);
}
#endif

size_t encode_plane(const uint8_t* v, int length, uint8_t* out) {
#if RADIANCE_AVX2_KERNELS
    if (use_avx2()) return encode_plane_avx2(v, length, out);
#endif
    return encode_plane_with<PortableBits>(v, length, out);
}

void gather_component(const uint8_t* values, int length, int stride, uint8_t* plane) {
    for (int k = 0; k < length; ++k)
        plane[k] = values[static_cast<size_t>(k) * static_cast<size_t>(stride)];
}

}  // namespace

void encode_rle_component(const uint8_t* values, int length, int stride,
                          std::vector<uint8_t>* out) {
    std::vector<uint8_t> plane(static_cast<size_t>(length));
    gather_component(values, length, stride, plane.data());
    const size_t used = out->size();
    out->resize(used + component_bound(length) + kOutputSlack);
    out->resize(used + encode_plane(plane.data(), length, out->data() + used));
}

size_t scanline4_room(int length) {
    const size_t flat = static_cast<size_t>(std::max(length, 0)) * 4;
    return std::max(flat, 4 + 4 * component_bound(length) + kOutputSlack);
}

size_t encode_scanline4(const uint8_t* pixels, int length, int min_rle_length, uint8_t* out) {
    const size_t n = static_cast<size_t>(length);
    if (length < min_rle_length || length > kMaxRleLength) {
        std::memcpy(out, pixels, 4 * n);
        return 4 * n;
    }
    // Each thread keeps its planes between calls: encoding is called once per scanline.
    thread_local std::vector<uint8_t> planes;
    planes.resize(4 * n);
    for (size_t k = 0; k < n; ++k)
        for (size_t c = 0; c < 4; ++c) planes[c * n + k] = pixels[4 * k + c];
    return encode_scanline_planes(planes.data(), n, length, out);
}

void encode_scanline4(const uint8_t* pixels, int length, int min_rle_length,
                      std::vector<uint8_t>* out) {
    const size_t used = out->size();
    out->resize(used + scanline4_room(length));
    out->resize(used + encode_scanline4(pixels, length, min_rle_length, out->data() + used));
}

size_t encode_scanline_planes(const uint8_t* planes, size_t plane_stride, int length,
                              uint8_t* out) {
    out[0] = 2;
    out[1] = 2;
    out[2] = static_cast<uint8_t>(length >> 8);
    out[3] = static_cast<uint8_t>(length & 255);
    size_t used = 4;
    for (size_t c = 0; c < 4; ++c)
        used += encode_plane(planes + c * plane_stride, length, out + used);
    return used;
}

}  // namespace radiance
