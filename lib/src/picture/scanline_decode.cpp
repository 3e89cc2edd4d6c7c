// SPDX-License-Identifier: Apache-2.0
// Scanline decoding. One parser serves decoding and skipping (Store = false), so the offset index
// is built by exactly the rules that decode.
//
// New-RLE scanlines decode into four component planes. While at least kFastMargin input bytes
// remain, every literal and run writes at least 64 values and then whole 16-byte blocks ("wild
// copies"): the writes may run past the code's values or into the plane's slack, which later
// codes overwrite; this trades a few wasted bytes for the absence of per-byte loops and
// unpredictable branches. Near the end of the data the exact path takes over, so nothing is ever
// read past what the source holds.
#include <algorithm>
#include <cstring>
#include <string>

#include "radiance/scanline_codec.hpp"
#include "simd_dispatch.hpp"

namespace radiance {
namespace {

constexpr size_t kBlock = 16;
// A code byte, the longest literal, and one block of over-read.
constexpr size_t kFastMargin = 1 + 128 + kBlock;
// How much input to ask the cursor for at a time.
constexpr size_t kInputChunk = 1 << 16;
// Skipping reads only the code bytes, each found from the one before, so the loads cannot
// overlap and literal-heavy data waits on memory at every code; asking for the bytes this far
// ahead lets them. The distance has to cover a fetch from memory at the rate codes go by, and
// not be so long that the lines leave the cache before they are read: nearer and further both
// did worse. Decoding asks too, for the same reason when its input comes from memory (each thread
// also skips to its chunks); input that stays in cache pays a little for the extra instruction.
constexpr size_t kPrefetchAhead = 4096;
// Skipping also asks for the line after, since a skip over literal-heavy data moves through its
// input faster than one request per line keeps up with; data of long runs pays a little for it.
constexpr size_t kSkipPrefetchAlso = kPrefetchAhead + 64;

Status truncated(const ByteCursor& in, const char* what) {
    if (!in.status().ok()) return in.status();
    return Status::failure(ErrorKind::Truncated, std::string("data ends inside ") + what)
        .at_offset(in.offset());
}

Status overrun(int64_t offset, int component, int at, int count, int length) {
    return Status::failure(ErrorKind::BadScanline,
                           "RLE overrun: component " + std::to_string(component) + " has " +
                               std::to_string(count) + " more values at pixel " +
                               std::to_string(at) + " of " + std::to_string(length))
        .at_offset(offset);
}

inline void copy_blocks(uint8_t* dst, const uint8_t* src, int n) {
    for (int k = 0; k < n; k += static_cast<int>(kBlock)) std::memcpy(dst + k, src + k, kBlock);
}

inline void fill_blocks(uint8_t* dst, uint8_t v, int n) {
    uint8_t block[kBlock];
    std::memset(block, v, kBlock);
    for (int k = 0; k < n; k += static_cast<int>(kBlock)) std::memcpy(dst + k, block, kBlock);
}

// The fast path writes the first kHead values of every code as one fixed-size store sequence
// and only the rest, if any, in a loop: most codes of real pictures cover no more than 64 values
// (in render_4k, 90% of runs and 55% of literals), so the loop's exit no longer mispredicts on
// most codes. Data of long literals only pays a little for the fixed sequence, which it always
// runs past.
constexpr int kHead = 64;

inline void put_run(uint8_t* dst, uint8_t v, int count) {
    fill_blocks(dst, v, kHead);
    if (count > kHead) fill_blocks(dst + kHead, v, count - kHead);
}

inline void put_literal(uint8_t* dst, const uint8_t* src, int count) {
    copy_blocks(dst, src, kHead);
    if (count > kHead) copy_blocks(dst + kHead, src + kHead, count - kHead);
}

// One component stream of a new-RLE scanline: codes > 128 are runs of (code - 128) copies of the
// next byte, codes <= 128 are that many literal bytes (0 is legal and does nothing); the stream
// holds exactly `length` values. `plane` has kPlaneSlack bytes of room past `length`.
template <bool Store>
Status decode_component(ByteCursor& in, int length, int component, uint8_t* plane) {
    int j = 0;
    while (j < length) {
        const size_t available = in.ensure(kInputChunk);
        const uint8_t* const start = in.data();
        if (available >= kFastMargin) {
            const uint8_t* p = start;
            const uint8_t* const limit = start + (available - kFastMargin);
            while (j < length && p <= limit) {
                // No further than the data the cursor holds.
                __builtin_prefetch(p + std::min<size_t>(kPrefetchAhead, limit - p));
                if (!Store) __builtin_prefetch(p + std::min<size_t>(kSkipPrefetchAlso, limit - p));
                const int code = *p;
                const bool is_run = code > 128;
                const int count = is_run ? code - 128 : code;
                if (count > length - j) {
                    in.advance(static_cast<size_t>(p - start));
                    return overrun(in.offset(), component, j, count, length);
                }
                if (Store) {
                    if (is_run) put_run(plane + j, p[1], count);
                    else put_literal(plane + j, p + 1, count);
                }
                p += is_run ? 2 : 1 + count;
                j += count;
            }
            in.advance(static_cast<size_t>(p - start));
            continue;
        }
        // Exact path: one code, copying only the bytes it covers.
        if (available < 1) return truncated(in, "an RLE scanline");
        const int code = start[0];
        const int count = code > 128 ? code - 128 : code;
        if (count > length - j) return overrun(in.offset(), component, j, count, length);
        if (code > 128) {
            if (available < 2) return truncated(in, "an RLE run");
            if (Store) std::memset(plane + j, start[1], static_cast<size_t>(count));
            in.advance(2);
        } else {
            in.advance(1);
            if (in.ensure(static_cast<size_t>(count)) < static_cast<size_t>(count))
                return truncated(in, "an RLE literal");
            if (Store) std::memcpy(plane + j, in.data(), static_cast<size_t>(count));
            in.advance(static_cast<size_t>(count));
        }
        j += count;
    }
    return {};
}

template <bool Store>
Status decode_new_rle(ByteCursor& in, int length, uint8_t* planes, size_t plane_stride) {
    const uint8_t* marker = in.data();
    const int stated = marker[2] << 8 | marker[3];
    if (stated != length)
        return Status::failure(ErrorKind::BadScanline,
                               "scanline length mismatch: the RLE record says " +
                                   std::to_string(stated) + ", the picture " +
                                   std::to_string(length))
            .at_offset(in.offset());
    in.advance(4);
    for (int c = 0; c < 4; ++c)
        RADIANCE_TRY((decode_component<Store>(in, length, c, planes + plane_stride * c)));
    return {};
}

// Flat pixels and old-style runs: a pixel (1,1,1,n) repeats the previous pixel n << shift times,
// where shift grows by 8 with each consecutive marker (a little-endian multi-byte count). The
// first pixel is always literal. Repeats past the end are dropped, as Radiance does. Output is
// interleaved 4-byte pixels.
inline bool is_run_marker(const uint8_t* p) { return p[0] == 1 && p[1] == 1 && p[2] == 1; }

// How many of the n pixels from p on come before the first run marker. Flat scanlines have no
// marker at all, so a test per pixel would be most of the cost of decoding them: with SSE2, eight
// pixels are tested at a time (bytes equal to 1 as a bit mask; a marker is three such bits at the
// start of a pixel). sse2 is use_sse2(), asked once per scanline by the caller: a record of short
// runs calls this every few pixels.
size_t pixels_before_marker(const uint8_t* p, size_t n, bool sse2) {
    size_t k = 0;
#if RADIANCE_SSE2_KERNELS
    if (sse2) {
        const __m128i ones = _mm_set1_epi8(1);
        for (; k + 8 <= n; k += 8) {
            const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 4 * k));
            const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 4 * k + 16));
            const uint32_t is_one =
                static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(a, ones))) |
                static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(b, ones))) << 16;
            if (is_one & is_one >> 1 & is_one >> 2 & 0x11111111u) break;
        }
    }
#else
    (void)sse2;
#endif
    while (k < n && !is_run_marker(p + 4 * k)) ++k;
    return k;
}

template <bool Store>
Status decode_old(ByteCursor& in, int length, uint8_t* out, ScanlineEncoding* encoding) {
    if (Store) std::memcpy(out, in.data(), 4);
    in.advance(4);
    int i = 1;
    int shift = 0;
    const bool sse2 = use_sse2();
    while (i < length) {
        const size_t want = std::min<size_t>(kInputChunk, static_cast<size_t>(length - i) * 4);
        const size_t available = in.ensure(want) & ~size_t(3);
        if (available < 4) return truncated(in, "a scanline");
        const uint8_t* p = in.data();
        const uint8_t* const end = p + available;
        while (p < end && i < length) {
            // Plain pixels up to the next marker, as one copy.
            const size_t plain = pixels_before_marker(
                p, std::min(static_cast<size_t>(end - p) / 4, static_cast<size_t>(length - i)),
                sse2);
            if (plain > 0) {
                if (Store) std::memcpy(out + static_cast<size_t>(i) * 4, p, plain * 4);
                p += plain * 4;
                i += static_cast<int>(plain);
                shift = 0;
                continue;
            }
            // A marker: repeat the previous pixel.
            // Beyond 24 bits of shift any non-zero count exceeds every scanline.
            const int64_t count = shift > 24 ? (p[3] ? length : 0) : int64_t(p[3]) << shift;
            const int n = static_cast<int>(std::min<int64_t>(count, length - i));
            if (Store) {
                uint8_t* dst = out + static_cast<size_t>(i) * 4;
                for (int k = 0; k < n; ++k) std::memcpy(dst + k * 4, dst - 4, 4);
            }
            i += n;
            shift += 8;
            if (encoding) *encoding = ScanlineEncoding::OldRle;
            p += 4;
        }
        in.advance(static_cast<size_t>(p - in.data()));
    }
    return {};
}

bool starts_new_rle(const uint8_t* p) { return p[0] == 2 && p[1] == 2 && p[2] < 128; }

// Interleave four planes into 4-byte pixels.
void interleave(const uint8_t* planes, size_t stride, int length, uint8_t* out) {
    for (int i = 0; i < length; ++i)
        for (int c = 0; c < 4; ++c) out[i * 4 + c] = planes[stride * c + static_cast<size_t>(i)];
}

}  // namespace

Status decode_scanline4_planes(ByteCursor& in, int length, uint8_t* planes, size_t plane_stride,
                               bool* planar, ScanlineEncoding* encoding) {
    *planar = false;
    if (length <= 0) return {};
    if (in.ensure(4) < 4) return truncated(in, "a scanline");
    if (starts_new_rle(in.data())) {
        if (encoding) *encoding = ScanlineEncoding::NewRle;
        *planar = true;
        return decode_new_rle<true>(in, length, planes, plane_stride);
    }
    if (encoding) *encoding = ScanlineEncoding::Flat;  // until a run marker says otherwise
    return decode_old<true>(in, length, planes, encoding);
}

Status decode_scanline4(ByteCursor& in, int length, uint8_t* out, ScanlineEncoding* encoding) {
    if (length <= 0) return {};
    if (in.ensure(4) < 4) return truncated(in, "a scanline");
    if (!starts_new_rle(in.data())) {
        if (encoding) *encoding = ScanlineEncoding::Flat;
        return decode_old<true>(in, length, out, encoding);
    }
    if (encoding) *encoding = ScanlineEncoding::NewRle;
    const size_t stride = static_cast<size_t>(length) + kPlaneSlack;
    thread_local std::vector<uint8_t> planes;  // kept between calls: one call per scanline
    planes.resize(stride * 4);
    RADIANCE_TRY(decode_new_rle<true>(in, length, planes.data(), stride));
    interleave(planes.data(), stride, length, out);
    return {};
}

Status skip_scanline4(ByteCursor& in, int length) {
    if (length <= 0) return {};
    if (in.ensure(4) < 4) return truncated(in, "a scanline");
    if (starts_new_rle(in.data())) return decode_new_rle<false>(in, length, nullptr, 0);
    return decode_old<false>(in, length, nullptr, nullptr);
}

Status skip_rle_component(ByteCursor& in, int length) {
    return decode_component<false>(in, length, 0, nullptr);
}

Status decode_scanline_flat(ByteCursor& in, int length, int bytes_per_pixel, uint8_t* out) {
    size_t remaining = static_cast<size_t>(length) * static_cast<size_t>(bytes_per_pixel);
    while (remaining > 0) {  // in pieces: never ask the cursor for more than the file may hold
        const size_t want = std::min(remaining, kInputChunk);
        if (in.ensure(want) < want) return truncated(in, "a scanline");
        if (out) {
            std::memcpy(out, in.data(), want);
            out += want;
        }
        in.advance(want);
        remaining -= want;
    }
    return {};
}

}  // namespace radiance
