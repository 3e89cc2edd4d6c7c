// SPDX-License-Identifier: Apache-2.0
// Pixel conversion. Two formulations of each direction live here on purpose: the reference
// (decode by an exponent table, encode by integer shifts of the float's significand) and the fast
// path (decode and encode by exact power-of-two scale factors built from exponent bits: portable
// loops the compiler vectorises, SSE2 for four pixels at a time, and AVX2 kernels for the planar
// layout the run-length codec works on and for flat 4-byte pixels, chosen at run time). They are
// tested against each other bit for bit, and both against Radiance's own tools.
#include "radiance/pixel_codec.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "simd_dispatch.hpp"

namespace radiance {
namespace {

inline uint32_t float_bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

inline float bits_float(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// 2^(e - 136) for e = 1..255, exactly (entries 1..9 are denormals); entry 0 is 0 so that an
// exponent byte of 0 decodes to black whatever the mantissas say.
const std::array<float, 256>& exponent_scale() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int e = 1; e < 256; ++e) t[static_cast<size_t>(e)] = std::ldexp(1.0f, e - 136);
        return t;
    }();
    return table;
}

// 2^(e - 128) from the exponent byte's bits: a normal float for e >= 2, the denormal 2^-127 for
// e = 1, and 0 for e = 0. (m + offset) / 256 is exact, so one multiply by this rounds once,
// exactly like Radiance's (m + 0.5f) * 2^(e - 136).
inline float exponent_factor(uint32_t e) { return bits_float(e >= 2 ? (e - 1) << 23 : e << 22); }

// Radiance writes black when the largest component is at most 1e-32 (a double constant): this is
// the largest float for which that holds.
const float kBlackLimit = [] {
    float t = static_cast<float>(1e-32);
    return static_cast<double>(t) > 1e-32 ? std::nextafter(t, 0.0f) : t;
}();

// Exponent field of 2^127, where Radiance's exponent byte would wrap to 0.
constexpr uint32_t kOverflowField = 254;

// The largest float below 2^127. The vector encoders clamp every component to it: a pixel's
// exponent field is then at most kOverflowField - 1 with no clamp of its own, and its scaled
// components stay below 256, those from 2^127 up giving 255 as Radiance's saturation does.
constexpr float kHighestUnclamped = 0x1.fffffep126f;

// floor(v * 2^(8 - e)) for a pixel whose maximum has biased float exponent max_field
// (e = max_field - 126), computed on the significand: the reference encoder.
uint32_t mantissa_by_shift(float v, uint32_t max_field) {
    const uint32_t bits = float_bits(v);
    const uint32_t field = bits >> 23;
    if (field == 0) return 0;  // zero or denormal: far below one step of a maximum above 1e-32
    if (field >= kOverflowField) return 255;
    const uint32_t significand = (bits & 0x7fffffu) | 0x800000u;
    // v = significand * 2^(field - 150); times 2^(134 - max_field) is a right shift by:
    const uint32_t shift = 16 + max_field - field;
    return std::min<uint32_t>(shift < 32 ? significand >> shift : 0, 255);
}

inline float sanitise(float v) { return v > 0 ? std::min(v, FLT_MAX) : 0.0f; }

}  // namespace

void decode_pixel_reference(const uint8_t* bytes, int channels, float* out, DecodeMode mode) {
    const float scale = exponent_scale()[bytes[channels]];
    const float offset = mode == DecodeMode::Radiance ? 0.5f : 0.0f;
    for (int i = 0; i < channels; ++i) out[i] = (static_cast<float>(bytes[i]) + offset) * scale;
}

void encode_pixel_reference(const float* in, int channels, uint8_t* bytes) {
    float max = 0;
    for (int i = 0; i < channels; ++i) max = std::max(max, in[i] > 0 ? in[i] : 0.0f);
    if (max <= kBlackLimit) {  // NaN, negatives and -0 count as 0 here and below
        std::memset(bytes, 0, static_cast<size_t>(channels) + 1);
        return;
    }
    // From 2^127 up, clamp: the largest exponent, mantissas saturated at 255.
    const uint32_t max_field = std::min(float_bits(max) >> 23, kOverflowField - 1);
    for (int i = 0; i < channels; ++i)
        bytes[i] = static_cast<uint8_t>(in[i] > 0 ? mantissa_by_shift(in[i], max_field) : 0);
    bytes[channels] = static_cast<uint8_t>(max_field + 2);  // e + 128 with e = field - 126
}

namespace {

// The four planes of a scanline: R (or X), G, B mantissas and the exponents.
struct Planes {
    const uint8_t *r, *g, *b, *e;
};

RADIANCE_SIMD_CLONES
void decode_planes_portable(Planes p, size_t begin, size_t end, float* out, float offset) {
    for (size_t i = begin; i < end; ++i) {
        const float s = exponent_factor(p.e[i]);
        out[3 * i + 0] = (static_cast<float>(p.r[i]) + offset) * (1.0f / 256) * s;
        out[3 * i + 1] = (static_cast<float>(p.g[i]) + offset) * (1.0f / 256) * s;
        out[3 * i + 2] = (static_cast<float>(p.b[i]) + offset) * (1.0f / 256) * s;
    }
}

#if RADIANCE_AVX2_KERNELS

RADIANCE_AVX2 inline __m256i load8_avx2(const uint8_t* bytes) {
    return _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes)));
}

// (m + offset) / 256 * scale for eight mantissas (one a 32-bit lane), then permuted by `order`.
RADIANCE_AVX2 inline __m256 channel8_avx2(__m256i m, __m256 offset, __m256 scale, __m256i order) {
    const __m256 v =
        _mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(m), offset), _mm256_set1_ps(1.0f / 256));
    return _mm256_permutevar8x32_ps(_mm256_mul_ps(v, scale), order);
}

// Eight pixels, given as one 32-bit lane per pixel for each mantissa and the exponent, with the
// arithmetic of decode_planes_portable lane by lane; the three channel vectors are permuted so
// that two blends each give the interleaved R G B R G B ... output.
RADIANCE_AVX2 inline void convert8_avx2(__m256i mr, __m256i mg, __m256i mb, __m256i e,
                                        __m256 offset, __m256 rgb[3]) {
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i to_r = _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5);  // r0 r3 r6 r1 r4 r7 r2 r5
    const __m256i to_g = _mm256_setr_epi32(5, 0, 3, 6, 1, 4, 7, 2);  // g5 g0 g3 g6 g1 g4 g7 g2
    const __m256i to_b = _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7);  // b2 b5 b0 b3 b6 b1 b4 b7
    const __m256 s = _mm256_castsi256_ps(_mm256_blendv_epi8(
        _mm256_slli_epi32(e, 22), _mm256_slli_epi32(_mm256_sub_epi32(e, one), 23),
        _mm256_cmpgt_epi32(e, one)));
    const __m256 r = channel8_avx2(mr, offset, s, to_r);
    const __m256 g = channel8_avx2(mg, offset, s, to_g);
    const __m256 b = channel8_avx2(mb, offset, s, to_b);
    rgb[0] = _mm256_blend_ps(_mm256_blend_ps(r, g, 0x92), b, 0x24);  // r g b r g b r g
    rgb[1] = _mm256_blend_ps(_mm256_blend_ps(b, r, 0x92), g, 0x24);  // b r g b r g b r
    rgb[2] = _mm256_blend_ps(_mm256_blend_ps(g, b, 0x92), r, 0x24);  // g b r g b r g b
}

// Eight pixels from `i` of the planes.
RADIANCE_AVX2 inline void convert8_avx2(Planes p, size_t i, __m256 offset, __m256 rgb[3]) {
    convert8_avx2(load8_avx2(p.r + i), load8_avx2(p.g + i), load8_avx2(p.b + i),
                  load8_avx2(p.e + i), offset, rgb);
}

// Interleaved 4-byte pixels (flat scanlines), eight a step: each pixel is one 32-bit lane, its
// bytes taken apart by shifts, with no shuffle across lanes.
RADIANCE_AVX2 void decode_rgbe_avx2(const uint8_t* bytes, size_t count, float* out, float offset) {
    const __m256 off = _mm256_set1_ps(offset);
    const __m256i low = _mm256_set1_epi32(0xff);
    for (size_t i = 0; i + 8 <= count; i += 8) {
        const __m256i px = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bytes + 4 * i));
        __m256 rgb[3];
        convert8_avx2(_mm256_and_si256(px, low), _mm256_and_si256(_mm256_srli_epi32(px, 8), low),
                      _mm256_and_si256(_mm256_srli_epi32(px, 16), low), _mm256_srli_epi32(px, 24),
                      off, rgb);
        for (size_t k = 0; k < 3; ++k) _mm256_storeu_ps(out + 3 * i + 8 * k, rgb[k]);
    }
}

// Cached stores go eight pixels per step. Streamed (non-temporal) ones go sixteen, so that each
// step writes three whole 64-byte lines in order and a write-combining buffer leaves as one full
// line: in steps of eight, every other line would be finished by the next step, and a buffer
// that leaves with part of a line costs a partial write to memory, slower than a whole line.
// Streaming needs `out + 3 * begin` 64-byte aligned.
template <bool kStream>
RADIANCE_AVX2 void decode_planes_avx2(Planes p, size_t begin, size_t end, float* out,
                                      float offset) {
    constexpr size_t kGroups = kStream ? 2 : 1;  // of eight pixels, per step
    const __m256 off = _mm256_set1_ps(offset);
    for (size_t i = begin; i + 8 * kGroups <= end; i += 8 * kGroups) {
        __m256 rgb[3 * kGroups];
        for (size_t g = 0; g < kGroups; ++g) convert8_avx2(p, i + 8 * g, off, rgb + 3 * g);
        for (size_t k = 0; k < 3 * kGroups; ++k) {
            if (kStream) _mm256_stream_ps(out + 3 * i + 8 * k, rgb[k]);
            else _mm256_storeu_ps(out + 3 * i + 8 * k, rgb[k]);
        }
    }
}

// Pixels to decode before out + 3 * k is 64-byte aligned (16 when it never is).
size_t pixels_before_line(const float* out) {
    size_t k = 0;
    while (k < 16 && (reinterpret_cast<uintptr_t>(out + 3 * k) & 63) != 0) ++k;
    return k;
}
#endif

}  // namespace

void decode_planes(const uint8_t* planes, size_t plane_stride, size_t count, float* out,
                   DecodeMode mode, OutputCaching caching) {
    const Planes p{planes, planes + plane_stride, planes + 2 * plane_stride,
                   planes + 3 * plane_stride};
    const float offset = mode == DecodeMode::Radiance ? 0.5f : 0.0f;
    size_t done = 0;
#if RADIANCE_AVX2_KERNELS
    if (use_avx2()) {
        const size_t head = pixels_before_line(out);
        if (caching == OutputCaching::Streamed && head < 16 && head + 16 <= count) {
            decode_planes_portable(p, 0, head, out, offset);
            done = count - (count - head) % 16;
            decode_planes_avx2<true>(p, head, done, out, offset);
            _mm_sfence();  // streamed stores are weakly ordered: finish them before returning
        }
        // What streaming left (fewer than 16 pixels, starting on a line) or everything.
        const size_t blocks_end = count - (count - done) % 8;
        decode_planes_avx2<false>(p, done, blocks_end, out, offset);
        done = blocks_end;
    }
#else
    (void)caching;
#endif
    decode_planes_portable(p, done, count, out, offset);
}

namespace {

RADIANCE_SIMD_CLONES
void decode_pixels_portable(const uint8_t* bytes, size_t count, int channels, float* out,
                            float offset) {
    const size_t n = static_cast<size_t>(channels);
    if (n == 3) {
        for (size_t p = 0; p < count; ++p) {
            const float s = exponent_factor(bytes[4 * p + 3]);
            for (size_t c = 0; c < 3; ++c)
                out[3 * p + c] = (static_cast<float>(bytes[4 * p + c]) + offset) * (1.0f / 256) * s;
        }
        return;
    }
    for (size_t p = 0; p < count; ++p) {
        const float s = exponent_factor(bytes[(n + 1) * p + n]);
        for (size_t c = 0; c < n; ++c)
            out[n * p + c] =
                (static_cast<float>(bytes[(n + 1) * p + c]) + offset) * (1.0f / 256) * s;
    }
}

}  // namespace

void decode_pixels(const uint8_t* bytes, size_t count, int channels, float* out, DecodeMode mode) {
    const float offset = mode == DecodeMode::Radiance ? 0.5f : 0.0f;
    size_t done = 0;
#if RADIANCE_AVX2_KERNELS
    if (channels == 3 && use_avx2()) {
        done = count & ~size_t(7);
        decode_rgbe_avx2(bytes, done, out, offset);
    }
#endif
    decode_pixels_portable(bytes + (channels + 1) * done, count - done, channels,
                           out + channels * done, offset);
}

// The fast encoder: with e from the maximum's exponent bits, 2^(8 - e) is a float built from bits,
// v * 2^(8 - e) is exact, and truncating it is Radiance's mantissa.
template <size_t N>
static inline void encode_one(const float* in, size_t n, uint8_t* bytes) {
    float v[N == 0 ? kMaxSpectralChannels : N];
    const size_t channels = N == 0 ? n : N;
    float max = 0;
    for (size_t c = 0; c < channels; ++c) {
        v[c] = sanitise(in[c]);
        max = std::max(max, v[c]);
    }
    const uint32_t field = std::min(float_bits(max) >> 23, kOverflowField - 1);
    const float scale = bits_float((261u - field) << 23);  // 2^(134 - field)
    const bool black = max <= kBlackLimit;
    for (size_t c = 0; c < channels; ++c)
        bytes[c] =
            black ? 0 : static_cast<uint8_t>(static_cast<int>(std::min(v[c] * scale, 255.0f)));
    bytes[channels] = black ? 0 : static_cast<uint8_t>(field + 2);
}

#if RADIANCE_SSE2_KERNELS
namespace {

// Four RGB pixels encoded at once with SSE2: the arithmetic of encode_one<3>, lane by lane.
// Each result lane holds one pixel's byte (0..255); black pixels are all zero.
struct Encoded4 {
    __m128i r, g, b, e;
};

inline Encoded4 encode4_sse2(const float* in) {
    const __m128 zero = _mm_setzero_ps();
    const __m128 highest = _mm_set1_ps(kHighestUnclamped);
    // (r0 g0 b0 r1) (g1 b1 r2 g2) (b2 r3 g3 b3) -> R, G, B.
    const __m128 a = _mm_loadu_ps(in), b = _mm_loadu_ps(in + 4), c = _mm_loadu_ps(in + 8);
    const __m128 u = _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2));   // b2 b2 c1 c1
    const __m128 r = _mm_shuffle_ps(a, u, _MM_SHUFFLE(2, 0, 3, 0));   // a0 a3 b2 c1
    const __m128 w = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1));   // a1 a1 b0 b0
    const __m128 x = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3));   // b3 b3 c2 c2
    const __m128 g = _mm_shuffle_ps(w, x, _MM_SHUFFLE(2, 0, 2, 0));   // a1 b0 b3 c2
    const __m128 y = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2));   // a2 a2 b1 b1
    const __m128 z = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0));   // c0 c0 c3 c3
    const __m128 bl = _mm_shuffle_ps(y, z, _MM_SHUFFLE(2, 0, 2, 0));  // a2 b1 c0 c3
    // max(v, 0) turns NaN (the second operand is returned) and -0 into +0; the clamp below 2^127
    // leaves the exponent field at most kOverflowField - 1 and the scaled values below 256.
    const __m128 vr = _mm_min_ps(_mm_max_ps(r, zero), highest);
    const __m128 vg = _mm_min_ps(_mm_max_ps(g, zero), highest);
    const __m128 vb = _mm_min_ps(_mm_max_ps(bl, zero), highest);
    const __m128 mx = _mm_max_ps(vr, _mm_max_ps(vg, vb));
    const __m128i field = _mm_srli_epi32(_mm_castps_si128(mx), 23);
    const __m128i black = _mm_castps_si128(_mm_cmple_ps(mx, _mm_set1_ps(kBlackLimit)));
    // A scale of 0 gives black pixels (whose values are finite) zero mantissas.
    const __m128 scale = _mm_castsi128_ps(
        _mm_andnot_si128(black, _mm_slli_epi32(_mm_sub_epi32(_mm_set1_epi32(261), field), 23)));
    auto mantissa = [&](__m128 v) { return _mm_cvttps_epi32(_mm_mul_ps(v, scale)); };
    return {mantissa(vr), mantissa(vg), mantissa(vb),
            _mm_andnot_si128(black, _mm_add_epi32(field, _mm_set1_epi32(2)))};
}

void encode_rgb_sse2(const float* in, size_t count, uint8_t* bytes) {
    for (size_t p = 0; p + 4 <= count; p += 4, in += 12, bytes += 16) {
        const Encoded4 q = encode4_sse2(in);
        const __m128i packed =
            _mm_or_si128(_mm_or_si128(q.r, _mm_slli_epi32(q.g, 8)),
                         _mm_or_si128(_mm_slli_epi32(q.b, 16), _mm_slli_epi32(q.e, 24)));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(bytes), packed);
    }
}

// The low four bytes of each 32-bit lane, packed.
inline void store4(uint8_t* dst, __m128i lanes) {
    const __m128i words = _mm_packs_epi32(lanes, lanes);
    const int v = _mm_cvtsi128_si32(_mm_packus_epi16(words, words));
    std::memcpy(dst, &v, 4);
}

void encode_rgb_planes_sse2(const float* in, size_t count, uint8_t* planes, size_t stride) {
    for (size_t p = 0; p + 4 <= count; p += 4, in += 12) {
        const Encoded4 q = encode4_sse2(in);
        store4(planes + p, q.r);
        store4(planes + stride + p, q.g);
        store4(planes + 2 * stride + p, q.b);
        store4(planes + 3 * stride + p, q.e);
    }
}

}  // namespace
#endif

#if RADIANCE_AVX2_KERNELS
namespace {

struct Encoded8 {
    __m256i r, g, b, e;
};

// Eight RGB pixels (24 floats in a, b, c), the arithmetic of encode4_sse2 lane by lane: the
// floats are split into channels by blends and permutes (the inverse of decode_planes_avx2's).
RADIANCE_AVX2 inline Encoded8 encode8_avx2(__m256 a, __m256 b, __m256 c, __m256 black_limit) {
    const __m256 zero = _mm256_setzero_ps();
    const __m256 highest = _mm256_set1_ps(kHighestUnclamped);
    const __m256i from_r = _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5);
    const __m256i from_g = _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6);
    const __m256i from_b = _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7);
    // r0 g0 b0 r1 g1 b1 r2 g2 | b2 r3 g3 b3 r4 g4 b4 r5 | g5 b5 r6 g6 b6 r7 g7 b7
    const __m256 r =
        _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0x92), c, 0x24), from_r);
    const __m256 g =
        _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(c, a, 0x92), b, 0x24), from_g);
    const __m256 bl =
        _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(b, c, 0x92), a, 0x24), from_b);
    const __m256 vr = _mm256_min_ps(_mm256_max_ps(r, zero), highest);  // NaN and -0 -> +0
    const __m256 vg = _mm256_min_ps(_mm256_max_ps(g, zero), highest);
    const __m256 vb = _mm256_min_ps(_mm256_max_ps(bl, zero), highest);
    const __m256 mx = _mm256_max_ps(vr, _mm256_max_ps(vg, vb));
    const __m256i field = _mm256_srli_epi32(_mm256_castps_si256(mx), 23);
    const __m256i black = _mm256_castps_si256(_mm256_cmp_ps(mx, black_limit, _CMP_LE_OQ));
    // A scale of 0 gives black pixels (whose values are finite) zero mantissas.
    const __m256 scale = _mm256_castsi256_ps(_mm256_andnot_si256(
        black, _mm256_slli_epi32(_mm256_sub_epi32(_mm256_set1_epi32(261), field), 23)));
    return {_mm256_cvttps_epi32(_mm256_mul_ps(vr, scale)),
            _mm256_cvttps_epi32(_mm256_mul_ps(vg, scale)),
            _mm256_cvttps_epi32(_mm256_mul_ps(vb, scale)),
            _mm256_andnot_si256(black, _mm256_add_epi32(field, _mm256_set1_epi32(2)))};
}

// Sixteen pixels per step, as two groups of eight whose lanes are packed together: 16 bytes per
// plane, with fewer packs and permutes per pixel than eight at a time would take.
RADIANCE_AVX2 void encode_rgb_planes_avx2(const float* in, size_t count, uint8_t* planes,
                                          size_t stride) {
    // Loaded once: the limit is a variable, which the byte stores could alias.
    const __m256 black_limit = _mm256_set1_ps(kBlackLimit);
    const __m256i black_bits = _mm256_castps_si256(black_limit);
    const __m256i plane_order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
    for (size_t p = 0; p + 16 <= count; p += 16, in += 48) {
        // The caller's floats usually come from memory, in 4 KiB pages: touching them 8 KiB
        // ahead (two pages on), a prefetch for each 64-byte line of the step's 192 bytes, has
        // the translation and the lines ready by the time this loop gets there. A prefetch
        // never faults, even past the buffer's end.
        for (uintptr_t k = 0; k < 192; k += 64)
            _mm_prefetch(reinterpret_cast<const char*>(reinterpret_cast<uintptr_t>(in) + 8192 + k),
                         _MM_HINT_T0);
        __m256 f[6];
        for (size_t k = 0; k < 6; ++k) f[k] = _mm256_loadu_ps(in + 8 * k);
        // Sixteen black pixels (no float above the limit: as integers, NaNs compare above it
        // and negative floats below) are all zero bytes. Pictures often have wide black areas.
        __m256i top = _mm256_castps_si256(f[0]);
        for (size_t k = 1; k < 6; ++k) top = _mm256_max_epi32(top, _mm256_castps_si256(f[k]));
        const __m256i lit = _mm256_cmpgt_epi32(top, black_bits);
        if (_mm256_testz_si256(lit, lit)) {
            const __m128i none = _mm_setzero_si128();
            for (size_t k = 0; k < 4; ++k)
                _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + k * stride + p), none);
            continue;
        }
        const Encoded8 q0 = encode8_avx2(f[0], f[1], f[2], black_limit),
                       q1 = encode8_avx2(f[3], f[4], f[5], black_limit);
        // Per 128-bit half, the 16-bit packs give bytes r0-3 r8-11 g0-3 g8-11 | r4-7 r12-15
        // g4-7 g12-15 (and b, e alike); the permute puts each plane's 16 in order.
        const __m256i rg = _mm256_permutevar8x32_epi32(
            _mm256_packus_epi16(_mm256_packus_epi32(q0.r, q1.r), _mm256_packus_epi32(q0.g, q1.g)),
            plane_order);
        const __m256i be = _mm256_permutevar8x32_epi32(
            _mm256_packus_epi16(_mm256_packus_epi32(q0.b, q1.b), _mm256_packus_epi32(q0.e, q1.e)),
            plane_order);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + p), _mm256_castsi256_si128(rg));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + stride + p),
                         _mm256_extracti128_si256(rg, 1));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + 2 * stride + p),
                         _mm256_castsi256_si128(be));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + 3 * stride + p),
                         _mm256_extracti128_si256(be, 1));
    }
}

}  // namespace
#endif

void encode_pixels_to_planes(const float* in, size_t count, uint8_t* planes, size_t plane_stride) {
    size_t p = 0;
#if RADIANCE_AVX2_KERNELS
    if (use_avx2()) {
        p = count & ~size_t(15);
        encode_rgb_planes_avx2(in, p, planes, plane_stride);
    }
#endif
#if RADIANCE_SSE2_KERNELS
    if (use_sse2()) {
        const size_t quads = (count - p) & ~size_t(3);
        encode_rgb_planes_sse2(in + 3 * p, quads, planes + p, plane_stride);
        p += quads;
    }
#endif
    for (; p < count; ++p) {
        uint8_t px[4];
        encode_one<3>(in + 3 * p, 3, px);
        for (size_t c = 0; c < 4; ++c) planes[c * plane_stride + p] = px[c];
    }
}

void encode_pixels(const float* in, size_t count, int channels, uint8_t* bytes) {
    const size_t n = static_cast<size_t>(channels);
    if (n == 3) {
        size_t p = 0;
#if RADIANCE_SSE2_KERNELS
        if (use_sse2()) {
            p = count & ~size_t(3);
            encode_rgb_sse2(in, p, bytes);
        }
#endif
        for (; p < count; ++p) encode_one<3>(in + 3 * p, 3, bytes + 4 * p);
        return;
    }
    for (size_t p = 0; p < count; ++p) encode_one<0>(in + n * p, n, bytes + (n + 1) * p);
}

}  // namespace radiance
