// Scanline decoding. One parser serves both decoding and skipping (Store = false), so the offset
// index is built by exactly the rules that decode.
#include <algorithm>
#include <cstring>
#include <string>

#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

Status truncated(const ByteCursor& in, const char* what) {
    if (!in.status().ok()) return in.status();
    return Status::failure(ErrorKind::Truncated, std::string("data ends inside ") + what)
        .at_offset(in.offset());
}

Status overrun(int64_t offset, int component, int at, int count, int length) {
    return Status::failure(ErrorKind::BadScanline,
                           "RLE overrun: component " + std::to_string(component) + " has " +
                               std::to_string(count) + " more values at pixel " + std::to_string(at) +
                               " of " + std::to_string(length))
        .at_offset(offset);
}

// One component stream of a new-RLE scanline: codes > 128 are runs of (code - 128) copies of the
// next byte, codes <= 128 are that many literal bytes; the stream holds exactly `length` values.
template <bool Store>
Status decode_component(ByteCursor& in, int length, int component, uint8_t* out) {
    int j = 0;
    while (j < length) {
        const int64_t code_offset = in.offset();
        const size_t available = in.ensure(2);
        if (available < 1) return truncated(in, "an RLE scanline");
        const uint8_t* p = in.data();
        const int code = p[0];
        if (code > 128) {
            const int run = code - 128;
            if (run > length - j) return overrun(code_offset, component, j, run, length);
            if (available < 2) return truncated(in, "an RLE run");
            if (Store) {
                const uint8_t v = p[1];
                uint8_t* dst = out + static_cast<size_t>(j) * 4 + component;
                for (int k = 0; k < run; ++k) dst[k * 4] = v;
            }
            in.advance(2);
            j += run;
        } else {
            const int count = code;
            if (count > length - j) return overrun(code_offset, component, j, count, length);
            in.advance(1);
            if (count == 0) continue;  // legal, and does nothing
            if (in.ensure(static_cast<size_t>(count)) < static_cast<size_t>(count))
                return truncated(in, "an RLE literal");
            if (Store) {
                const uint8_t* src = in.data();
                uint8_t* dst = out + static_cast<size_t>(j) * 4 + component;
                for (int k = 0; k < count; ++k) dst[k * 4] = src[k];
            }
            in.advance(static_cast<size_t>(count));
            j += count;
        }
    }
    return {};
}

template <bool Store>
Status decode_new_rle(ByteCursor& in, int length, uint8_t* out) {
    const uint8_t* marker = in.data();
    const int stated = marker[2] << 8 | marker[3];
    if (stated != length)
        return Status::failure(ErrorKind::BadScanline,
                               "scanline length mismatch: the RLE record says " +
                                   std::to_string(stated) + ", the picture " + std::to_string(length))
            .at_offset(in.offset());
    in.advance(4);
    for (int c = 0; c < 4; ++c) RADIANCE_TRY((decode_component<Store>(in, length, c, out)));
    return {};
}

// Flat pixels and old-style runs: a pixel (1,1,1,n) repeats the previous pixel n << shift times,
// where shift grows by 8 with each consecutive marker (a little-endian multi-byte count). The
// first pixel, already read, is always literal. Repeats past the end are dropped, as Radiance does.
template <bool Store>
Status decode_old(ByteCursor& in, int length, uint8_t* out, ScanlineEncoding* encoding) {
    if (Store) std::memcpy(out, in.data(), 4);
    in.advance(4);
    int i = 1;
    int shift = 0;
    while (i < length) {
        if (in.ensure(4) < 4) return truncated(in, "a scanline");
        const uint8_t* p = in.data();
        if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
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
        } else {
            if (Store) std::memcpy(out + static_cast<size_t>(i) * 4, p, 4);
            ++i;
            shift = 0;
        }
        in.advance(4);
    }
    return {};
}

template <bool Store>
Status decode4(ByteCursor& in, int length, uint8_t* out, ScanlineEncoding* encoding) {
    if (length <= 0) return {};
    if (in.ensure(4) < 4) return truncated(in, "a scanline");
    const uint8_t* p = in.data();
    if (p[0] == 2 && p[1] == 2 && p[2] < 128) {
        if (encoding) *encoding = ScanlineEncoding::NewRle;
        return decode_new_rle<Store>(in, length, out);
    }
    if (encoding) *encoding = ScanlineEncoding::Flat;  // until a run marker says otherwise
    return decode_old<Store>(in, length, out, encoding);
}

}  // namespace

Status decode_scanline4(ByteCursor& in, int length, uint8_t* out, ScanlineEncoding* encoding) {
    return decode4<true>(in, length, out, encoding);
}

Status skip_scanline4(ByteCursor& in, int length) {
    return decode4<false>(in, length, nullptr, nullptr);
}

Status decode_scanline_flat(ByteCursor& in, int length, int bytes_per_pixel, uint8_t* out) {
    size_t remaining = static_cast<size_t>(length) * static_cast<size_t>(bytes_per_pixel);
    constexpr size_t kPiece = 1 << 16;  // never ask the cursor for more than the file may hold
    while (remaining > 0) {
        const size_t want = std::min(remaining, kPiece);
        const size_t got = in.ensure(want);
        if (got < want) return truncated(in, "a scanline");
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
