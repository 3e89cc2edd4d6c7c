// Scanline encoding, giving the bytes Radiance 6.0a's writer gives.
//
// Radiance looks for the next run by measuring the run at a position and jumping past it when it
// is shorter than 4. No run of 4 or more can start inside a jumped-over stretch (it would have made
// that stretch's run at least 4 long), so the position it finds is simply the first where four
// equal values begin. That lets the search compare 16 positions at a time on a contiguous plane.
#include <algorithm>
#include <cstring>

#include "radiance/scanline_codec.hpp"
#include "simd_dispatch.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace radiance {
namespace {

constexpr int kMinRun = 4;        // shorter repeats are written as literals (or short runs)
constexpr int kLongestRun = 127;  // run code 128 + 127 = 255
constexpr int kLongestLiteral = 128;

// The encoder's one search, next_run(v, from, length, &count): the first k >= from where
// v[k..k+3] are equal, or `length` if there is none, and the length of that run counted no
// further than kLongestRun values (count = 0 when there is none). The portable scan compares 16
// positions at a time with SSE2 (or one at a time).
struct PortableScan {
    static int next_run(const uint8_t* v, int from, int length, int* count) {
        const int start = run_start(v, from, length);
        *count = start < length ? run_length(v, start, kMinRun, std::min(kLongestRun, length - start)) : 0;
        return start;
    }

    // The first k >= from where v[k..k+3] are equal, or `length`.
    static int run_start(const uint8_t* v, int from, int length) {
        int k = from;
#if defined(__SSE2__)
        for (; k + 19 <= length; k += 16) {
            const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k));
            const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k + 1));
            const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k + 2));
            const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + k + 3));
            const __m128i all = _mm_and_si128(_mm_and_si128(_mm_cmpeq_epi8(a, b), _mm_cmpeq_epi8(a, c)),
                                              _mm_cmpeq_epi8(a, d));
            const int mask = _mm_movemask_epi8(all);
            if (mask) return k + __builtin_ctz(static_cast<unsigned>(mask));
        }
#endif
        for (; k + kMinRun <= length; ++k)
            if (v[k] == v[k + 1] && v[k] == v[k + 2] && v[k] == v[k + 3]) return k;
        return length;
    }

    // The length of the run of v[at], known to be at least `known` (<= limit), counting no
    // further than `limit` values.
    static int run_length(const uint8_t* v, int at, int known, int limit) {
        int n = known;
#if defined(__SSE2__)
        const __m128i value = _mm_set1_epi8(static_cast<char>(v[at]));
        for (; n + 16 <= limit; n += 16) {
            const __m128i next = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + at + n));
            const unsigned same = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(next, value)));
            if (same != 0xffffu) return n + __builtin_ctz(~same);
        }
#endif
        while (n < limit && v[at + n] == v[at]) ++n;
        return n;
    }
};

#if RADIANCE_AVX2_KERNELS
// The same search 32 values at a time, comparing each value with the next once: bit i of
// `equal` says v[k+i] == v[k+i+1], so three set bits in a row start a run, one step settles 30
// positions, and the same bits give the run's length when it ends within them. Encoding is a
// chain of such searches, each starting where the last run ended, so one load and compare per
// run instead of two is what makes it faster.
struct Avx2Scan {
    RADIANCE_AVX2 static int next_run(const uint8_t* v, int from, int length, int* count) {
        int k = from;
        for (; k + 33 <= length; k += 30) {
            const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + k));
            const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + k + 1));
            // In 64 bits, so that a complement is never 0.
            const uint64_t equal =
                static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(a, b)));
            // Most runs follow a run: one starting right at k is tested first, the shorter chain.
            int i = 0;
            int pairs = __builtin_ctzll(~equal);  // equal neighbours from v[k + i] on
            if (pairs < kMinRun - 1) {
                const uint64_t starts = equal & (equal >> 1) & (equal >> 2) & 0x3fffffffu;
                if (!starts) continue;
                i = __builtin_ctzll(starts);
                pairs = __builtin_ctzll(~(equal >> i));
            }
            const int start = k + i;
            const int limit = std::min(kLongestRun, length - start);
            // A run reaching v[k+32], the last value compared, may go on past it.
            *count = i + pairs < 32 ? std::min(pairs + 1, limit)
                                    : PortableScan::run_length(v, start, std::min(33 - i, limit), limit);
            return start;
        }
        return PortableScan::next_run(v, k, length, count);
    }
};
#endif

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
size_t component_bound(int length) { return static_cast<size_t>(length) + length / kLongestLiteral + 1; }

// Encodes one contiguous plane into `out`, which has room for component_bound(length) bytes;
// returns the bytes used.
template <class Scan>
inline __attribute__((always_inline)) size_t encode_plane_with(const uint8_t* v, int length,
                                                               uint8_t* out) {
    uint8_t* o = out;
    int j = 0;  // first value not yet written
    while (j < length) {
        int cnt = 0;
        const int beg = Scan::next_run(v, j, length, &cnt);
        // A gap of 2 or 3 equal values before that run (or the end) is written as a short run.
        const int gap = beg - j;
        if (gap > 1 && gap < kMinRun && v[j + 1] == v[j] && (gap == 2 || v[j + 2] == v[j])) {
            *o++ = static_cast<uint8_t>(128 + gap);
            *o++ = v[j];
            j = beg;
        }
        while (j < beg) {
            const int n = std::min(beg - j, kLongestLiteral);
            *o++ = static_cast<uint8_t>(n);
            copy_literal(o, v + j, static_cast<size_t>(n));
            o += n;
            j += n;
        }
        if (cnt == 0) break;
        *o++ = static_cast<uint8_t>(128 + cnt);
        *o++ = v[beg];
        j = beg + cnt;
    }
    return static_cast<size_t>(o - out);
}

#if RADIANCE_AVX2_KERNELS
RADIANCE_AVX2 size_t encode_plane_avx2(const uint8_t* v, int length, uint8_t* out) {
    return encode_plane_with<Avx2Scan>(v, length, out);
}
#endif

size_t encode_plane(const uint8_t* v, int length, uint8_t* out) {
#if RADIANCE_AVX2_KERNELS
    if (cpu_has_avx2()) return encode_plane_avx2(v, length, out);
#endif
    return encode_plane_with<PortableScan>(v, length, out);
}

void gather_component(const uint8_t* values, int length, int stride, uint8_t* plane) {
    for (int k = 0; k < length; ++k)
        plane[k] = values[static_cast<size_t>(k) * static_cast<size_t>(stride)];
}

}  // namespace

void encode_rle_component(const uint8_t* values, int length, int stride, std::vector<uint8_t>* out) {
    std::vector<uint8_t> plane(static_cast<size_t>(length));
    gather_component(values, length, stride, plane.data());
    const size_t used = out->size();
    out->resize(used + component_bound(length));
    out->resize(used + encode_plane(plane.data(), length, out->data() + used));
}

void encode_scanline4(const uint8_t* pixels, int length, int min_rle_length,
                      std::vector<uint8_t>* out) {
    if (length < min_rle_length || length > kMaxRleLength) {
        out->insert(out->end(), pixels, pixels + static_cast<size_t>(length) * 4);
        return;
    }
    // Each thread keeps its planes between calls: encoding is called once per scanline.
    thread_local std::vector<uint8_t> planes;
    const size_t n = static_cast<size_t>(length);
    planes.resize(4 * n);
    for (size_t k = 0; k < n; ++k)
        for (size_t c = 0; c < 4; ++c) planes[c * n + k] = pixels[4 * k + c];
    encode_scanline_planes(planes.data(), n, length, out);
}

void encode_scanline_planes(const uint8_t* planes, size_t plane_stride, int length,
                            std::vector<uint8_t>* out) {
    size_t used = out->size();
    out->resize(used + 4 + 4 * component_bound(length));
    uint8_t* o = out->data() + used;
    o[0] = 2;
    o[1] = 2;
    o[2] = static_cast<uint8_t>(length >> 8);
    o[3] = static_cast<uint8_t>(length & 255);
    used += 4;
    for (size_t c = 0; c < 4; ++c)
        used += encode_plane(planes + c * plane_stride, length, out->data() + used);
    out->resize(used);
}

}  // namespace radiance
