// SPDX-License-Identifier: Apache-2.0
// Scanline records (spec A.4): the worked RLE example byte for byte, old RLE with multi-byte
// counts, the new-RLE corner cases Radiance accepts or rejects, and the MINELEN boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "radiance/scanline_codec.hpp"
#include "scanline_bytes.hpp"

namespace radiance {
namespace {

using namespace radiance::test;

ByteVector encode4(const ByteVector& pixels, int min_rle = kDefaultMinRleLength) {
    ByteVector out;
    encode_scanline4(pixels.data(), static_cast<int>(pixels.size() / 4), min_rle, &out);
    return out;
}

ByteVector encode_component(const ByteVector& values) {
    ByteVector out;
    encode_rle_component(values.data(), static_cast<int>(values.size()), 1, &out);
    return out;
}

TEST(ScanlineEncode, WorkedExampleRle20Row0) {
    EXPECT_EQ(encode4(rle20_row0_pixels()), rle20_row0_encoded());
}

TEST(ScanlineDecode, WorkedExampleRle20Row0) {
    const ByteVector rec = concat({rle20_row0_encoded(), {0xaa, 0xbb}});
    DecodeResult r = decode_one(rec, 20);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.encoding, ScanlineEncoding::NewRle);
    EXPECT_EQ(r.pixels, rle20_row0_pixels());
    EXPECT_EQ(r.end_offset, static_cast<int64_t>(rle20_row0_encoded().size()));
}

TEST(ScanlineEncode, ComponentRules) {
    // Runs of at least 4 become run codes; runs over 127 split.
    EXPECT_EQ(encode_component(ByteVector(300, 9)), (ByteVector{0xff, 9, 0xff, 9, 0xae, 9}));
    EXPECT_EQ(encode_component(ByteVector(4, 9)), (ByteVector{0x84, 9}));
    // Short runs of 2-3 are runs only before a long run or at the end of the line.
    EXPECT_EQ(encode_component({5, 5, 5}), (ByteVector{0x83, 5}));
    EXPECT_EQ(encode_component({7, 7}), (ByteVector{0x82, 7}));
    EXPECT_EQ(encode_component({1, 1, 2, 2, 2, 2}), (ByteVector{0x82, 1, 0x84, 2}));
    EXPECT_EQ(encode_component({1, 2, 3, 3, 3, 3}), (ByteVector{0x02, 1, 2, 0x84, 3}));
    EXPECT_EQ(encode_component({1, 1, 2}), (ByteVector{0x03, 1, 1, 2}));
    EXPECT_EQ(encode_component({1, 2}), (ByteVector{0x02, 1, 2}));
    EXPECT_EQ(encode_component({4}), (ByteVector{0x01, 4}));
    // Literal chunks hold at most 128 bytes.
    ByteVector ramp;
    for (int i = 0; i < 130; ++i) ramp.push_back(static_cast<uint8_t>(i));
    ByteVector want = {0x80};
    want.insert(want.end(), ramp.begin(), ramp.begin() + 128);
    want.insert(want.end(), {0x02, 128, 129});
    EXPECT_EQ(encode_component(ramp), want);
    // Stride: every fourth byte.
    const ByteVector px = {3, 0, 0, 0, 3, 0, 0, 0, 3, 0, 0, 0, 3, 0, 0, 0};
    ByteVector out;
    encode_rle_component(px.data(), 4, 4, &out);
    EXPECT_EQ(out, (ByteVector{0x84, 3}));
}

// Radiance's component writer exactly as the spec states it (A.4, steps a-d), with its
// jump-by-run search: slow and literal, for comparison with the library's searches.
ByteVector spec_encode_component(const ByteVector& v) {
    const int len = static_cast<int>(v.size());
    auto run_at = [&](int at) {
        int cnt = 1;
        while (cnt < 127 && at + cnt < len && v[at + cnt] == v[at]) ++cnt;
        return cnt;
    };
    ByteVector out;
    int j = 0;
    while (j < len) {
        int beg = j, cnt = 0;
        while (beg < len) {
            cnt = run_at(beg);
            if (cnt >= 4) break;
            beg += cnt;
        }
        if (beg >= len) cnt = 0;
        const int gap = beg - j;
        if (gap == 2 || gap == 3) {
            bool same = true;
            for (int k = j + 1; k < beg; ++k) same = same && v[k] == v[j];
            if (same) {
                out.insert(out.end(), {static_cast<uint8_t>(128 + gap), v[j]});
                j = beg;
            }
        }
        while (j < beg) {
            const int n = std::min(beg - j, 128);
            out.push_back(static_cast<uint8_t>(n));
            out.insert(out.end(), v.begin() + j, v.begin() + j + n);
            j += n;
        }
        if (cnt < 4) break;
        out.insert(out.end(), {static_cast<uint8_t>(128 + cnt), v[beg]});
        j = beg + cnt;
    }
    return out;
}

// The library marks equal neighbours in 64-bit words (compared 16 or 32 at a time), lists the
// stretches of 4 or more from them, and copies literals of up to 128 whole; its edges are
// stretches that start or end at word and comparison boundaries, the 127-value cap and its
// multiples, gaps near 128 and plane ends: runs of every length near 1-5, 28-36, 60-66, 124-131
// and 252-256 at every offset, in planes of many lengths up to the longest RLE scanline.
TEST(ScanlineEncode, ComponentMatchesTheSpecAlgorithm) {
    std::mt19937 rng(20261214);
    const int lengths[] = {1,  2,   3,   4,   5,   16,  17,  31,  32,   33,   34,   35,   63,   64,
                           65, 127, 128, 129, 130, 255, 256, 300, 1000, 4096, 4097, 4127, 32767};
    const int run_lengths[] = {1,   2,   3,   4,   5,   28,  29,  30,  31,  32,  33,  34,
                               35,  36,  60,  61,  62,  63,  64,  65,  66,  124, 125, 126,
                               127, 128, 129, 130, 131, 252, 253, 254, 255, 256};
    size_t planes = 0, bad = 0;
    for (int len : lengths) {
        for (int trial = 0; trial < 200; ++trial, ++planes) {
            ByteVector v;
            uint8_t value = static_cast<uint8_t>(rng());
            // Every other plane is mostly values of 1-3 repeats, so literals run past 128.
            const bool literal_heavy = trial % 2 == 1;
            while (static_cast<int>(v.size()) < len) {
                const size_t choices =
                    literal_heavy && rng() % 16 ? 3 : sizeof run_lengths / sizeof *run_lengths;
                const int run = run_lengths[rng() % choices];
                // Mostly a new value each segment, sometimes the same one (runs that merge).
                if (rng() % 4) value = static_cast<uint8_t>(value + 1 + rng() % 3);
                for (int k = 0; k < run && static_cast<int>(v.size()) < len; ++k)
                    v.push_back(value);
            }
            const ByteVector want = spec_encode_component(v);
            if (encode_component(v) != want && bad++ < 5)
                ADD_FAILURE() << "plane of " << len << " values, trial " << trial;
        }
    }
    EXPECT_EQ(bad, 0u) << "of " << planes << " planes";
}

TEST(ScanlineEncode, MinelenBoundaryFlatBelowSeventeen) {
    for (int len : {1, 7, 8, 16}) {
        ByteVector px = repeat_pixel({0x80, 0x40, 0x20, 0x81}, len);
        EXPECT_EQ(encode4(px), px) << len << " is written flat";
    }
    ByteVector px17 = repeat_pixel({0x80, 0x40, 0x20, 0x81}, 17);
    EXPECT_EQ(encode4(px17),
              (ByteVector{2, 2, 0, 17, 0x91, 0x80, 0x91, 0x40, 0x91, 0x20, 0x91, 0x81}));
    // Old readers' MINELEN of 8.
    ByteVector px8 = repeat_pixel({0x80, 0x40, 0x20, 0x81}, 8);
    EXPECT_EQ(encode4(px8, 8),
              (ByteVector{2, 2, 0, 8, 0x88, 0x80, 0x88, 0x40, 0x88, 0x20, 0x88, 0x81}));
    EXPECT_EQ(encode4(repeat_pixel({1, 2, 3, 4}, 7), 8), repeat_pixel({1, 2, 3, 4}, 7));
}

TEST(ScanlineEncode, LongestRleAndFlatAbove) {
    ByteVector px = repeat_pixel({0x80, 0x80, 0x80, 0x80}, 32767);
    ByteVector rle = encode4(px);
    ASSERT_GE(rle.size(), 4u);
    EXPECT_EQ((ByteVector{rle[0], rle[1], rle[2], rle[3]}), (ByteVector{2, 2, 0x7f, 0xff}));
    ByteVector wide = repeat_pixel({0x80, 0x80, 0x80, 0x80}, 32768);
    EXPECT_EQ(encode4(wide), wide);
    ByteVector wider = repeat_pixel({0x80, 0x80, 0x80, 0x80}, 33000);
    EXPECT_EQ(encode4(wider), wider);
}

TEST(ScanlineCodec, RandomScanlinesRoundTrip) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const int len = 1 + static_cast<int>(rng() % 700);
        ByteVector px;
        for (int i = 0; i < len; ++i) {
            // Runs and noise mixed, the way rendered images look; keep the normalisation rule
            // (a mantissa >= 128) so the first pixel cannot look like a marker.
            if (!px.empty() && rng() % 3 == 0) {
                px.insert(px.end(), px.end() - 4, px.end());
                continue;
            }
            px.insert(px.end(),
                      {static_cast<uint8_t>(128 + rng() % 128), static_cast<uint8_t>(rng() % 4),
                       static_cast<uint8_t>(rng()), static_cast<uint8_t>(120 + rng() % 4)});
        }
        for (int min_rle : {8, 17}) {
            DecodeResult r = decode_one(encode4(px, min_rle), len);
            ASSERT_TRUE(r.status.ok()) << r.status.describe();
            EXPECT_EQ(r.pixels, px) << "length " << len;
        }
    }
}

TEST(ScanlineDecode, FlatRecord) {
    ByteVector px = concat({{0x80, 0x40, 0x20, 0x81}, {0x10, 0xc0, 0x00, 0x90}, {0, 0, 0, 0}});
    DecodeResult r = decode_one(px, 3);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, px);
    EXPECT_EQ(r.end_offset, 12);
}

TEST(ScanlineDecode, OldRleFromTheSpecSample) {
    // samples/oldrle.hdr, row 0: A + (1,1,1,0x2b) + (1,1,1,0x01) = 1 + 43 + 256 = 300 copies.
    const ByteVector a = {0x80, 0x40, 0x20, 0x81};
    DecodeResult r0 = decode_one(concat({a, {1, 1, 1, 0x2b}, {1, 1, 1, 0x01}}), 300);
    ASSERT_TRUE(r0.status.ok()) << r0.status.describe();
    EXPECT_EQ(r0.encoding, ScanlineEncoding::OldRle);
    EXPECT_EQ(r0.pixels, repeat_pixel(a, 300));
    EXPECT_EQ(r0.end_offset, 12);
    // Row 1: 4 + 3 + 293 pixels.
    const ByteVector b = {0xc8, 0x64, 0x32, 0x82}, c = {0x0a, 0x14, 0xff, 0x78}, z = {0, 0, 0, 0};
    DecodeResult r1 = decode_one(
        concat({b, {1, 1, 1, 3}, c, {1, 1, 1, 2}, z, {1, 1, 1, 0x24}, {1, 1, 1, 1}}), 300);
    ASSERT_TRUE(r1.status.ok()) << r1.status.describe();
    EXPECT_EQ(r1.pixels, concat({repeat_pixel(b, 4), repeat_pixel(c, 3), repeat_pixel(z, 293)}));
}

TEST(ScanlineDecode, OldRleZeroMarkerStillShifts) {
    const ByteVector a = {0x90, 0x10, 0x10, 0x80};
    // (1,1,1,0),(1,1,1,1): 0 + 1*256 = 256 repeats after the literal.
    DecodeResult r = decode_one(concat({a, {1, 1, 1, 0}, {1, 1, 1, 1}}), 257);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, repeat_pixel(a, 257));
    // Three markers: 2 + 0*256 + 1*65536.
    DecodeResult big = decode_one(concat({a, {1, 1, 1, 2}, {1, 1, 1, 0}, {1, 1, 1, 1}}), 65539);
    ASSERT_TRUE(big.status.ok()) << big.status.describe();
    EXPECT_EQ(big.pixels, repeat_pixel(a, 65539));
}

TEST(ScanlineDecode, OldRleLiteralResetsTheShift) {
    const ByteVector a = {0x90, 0x10, 0x10, 0x80}, b = {0xa0, 0x20, 0x20, 0x80};
    DecodeResult r = decode_one(concat({a, {1, 1, 1, 2}, b, {1, 1, 1, 3}}), 7);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, concat({repeat_pixel(a, 3), repeat_pixel(b, 4)}));
}

TEST(ScanlineDecode, OldRleRepeatsPastTheEndAreDropped) {
    const ByteVector a = {0x90, 0x10, 0x10, 0x80}, next = {0xb0, 0, 0, 0x80};
    const ByteVector rec = concat({a, {1, 1, 1, 200}, next});
    DecodeResult r = decode_one(rec, 5);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, repeat_pixel(a, 5));
    EXPECT_EQ(r.end_offset, 8) << "the next scanline starts right after the marker";
}

TEST(ScanlineDecode, OldRleMarkerAtEveryPositionAmongDecoys) {
    // Long flat stretches are tested several pixels at a time: a marker must be found wherever
    // it falls, and bytes of 1 that do not start a pixel's three mantissas must not count. Each
    // scanline: distinct pixels, some of them decoys, and at `at` a marker (1,1,1,3), or two
    // markers (1,1,1,2),(1,1,1,1) meaning 2 + 256 repeats.
    auto pixel = [](int k) -> ByteVector {
        switch (k % 5) {
            case 1: return {1, 1, 0, 1};  // two ones, then not
            case 2: return {0, 1, 1, 1};  // three ones, but not from the pixel's start
            case 3: return {7, 9, 1, 1};  // with the next pixel's (1, 1, ...) no marker either
            default: return {static_cast<uint8_t>(10 + k % 200), 1, 1, 0x80};
        }
    };
    for (const bool two_markers : {false, true}) {
        for (int at = 1; at < 40; ++at) {
            const int plain_after = 45;
            const int repeats = two_markers ? 2 + 256 : 3;
            const int length = at + repeats + plain_after;
            std::vector<ByteVector> record, want;
            for (int k = 0; k < at; ++k) record.push_back(pixel(k)), want.push_back(pixel(k));
            record.push_back({1, 1, 1, static_cast<uint8_t>(two_markers ? 2 : 3)});
            if (two_markers) record.push_back({1, 1, 1, 1});
            for (int k = 0; k < repeats; ++k) want.push_back(pixel(at - 1));
            for (int k = 0; k < plain_after; ++k)
                record.push_back(pixel(at + k)), want.push_back(pixel(at + k));
            ByteVector bytes, expected;
            for (const ByteVector& px : record) bytes.insert(bytes.end(), px.begin(), px.end());
            for (const ByteVector& px : want) expected.insert(expected.end(), px.begin(), px.end());
            DecodeResult r = decode_one(bytes, length);
            ASSERT_TRUE(r.status.ok()) << r.status.describe();
            EXPECT_EQ(r.encoding, ScanlineEncoding::OldRle) << "marker at " << at;
            EXPECT_EQ(r.pixels, expected) << "marker at " << at << (two_markers ? ", two" : "");
            EXPECT_EQ(r.end_offset, static_cast<int64_t>(bytes.size()));
        }
    }
}

TEST(ScanlineDecode, LongFlatScanlineWithDecoysIsCopied) {
    // No marker anywhere, but bytes of 1 everywhere else: the scanline is its bytes.
    ByteVector px;
    for (int k = 0; k < 1000; ++k) {
        const ByteVector p = k % 2 ? ByteVector{0, 1, 1, 1} : ByteVector{1, 1, 2, 1};
        px.insert(px.end(), p.begin(), p.end());
    }
    DecodeResult r = decode_one(px, 1000);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.encoding, ScanlineEncoding::Flat);
    EXPECT_EQ(r.pixels, px);
    EXPECT_EQ(r.end_offset, 4000);
}

TEST(ScanlineDecode, OldRleStopsAtTheMarkerThatFillsTheScanline) {
    // pvalue reads no further once the scanline is full: the second marker of the count
    // 9 + 1*256 is the next scanline's (literal) first pixel.
    const ByteVector a = {0x90, 0x10, 0x10, 0x80};
    DecodeResult r = decode_one(concat({a, {1, 1, 1, 9}, {1, 1, 1, 1}}), 5);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, repeat_pixel(a, 5));
    EXPECT_EQ(r.end_offset, 8);
}

TEST(ScanlineDecode, FirstPixelIsNeverARepeatMarker) {
    const ByteVector m = {1, 1, 1, 5};
    DecodeResult r = decode_one(concat({m, {1, 1, 1, 2}}), 3);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, repeat_pixel(m, 3));
}

TEST(ScanlineDecode, MarkerWithHighLengthByteIsALiteralPixel) {
    // 02 02 b2 with b2 >= 128 is not a new-RLE marker.
    const ByteVector px = concat({{2, 2, 0x80, 0x10}, {0x80, 0, 0, 0x81}});
    DecodeResult r = decode_one(px, 2);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, px);
}

TEST(ScanlineDecode, NewRleAcceptsCodesZeroAnd129) {
    // Length 3, each stream: code 0 (nothing), code 129 (run of 1), literal 2.
    ByteVector rec = {2, 2, 0, 3};
    for (uint8_t v : ByteVector{0x80, 0x40, 0x20, 0x81})
        rec.insert(rec.end(), {0x00, 0x81, v, 0x02, v, v});
    DecodeResult r = decode_one(rec, 3);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.pixels, repeat_pixel({0x80, 0x40, 0x20, 0x81}, 3));
    EXPECT_EQ(r.end_offset, static_cast<int64_t>(rec.size()));
}

TEST(ScanlineDecode, NewRleOverrunsAndMismatchAreErrors) {
    auto expect_error = [](const ByteVector& rec, int len, ErrorKind kind, const char* what) {
        DecodeResult r = decode_one(rec, len);
        EXPECT_FALSE(r.status.ok()) << what;
        if (r.status.ok()) return;
        EXPECT_EQ(r.status.error().kind, kind) << what << ": " << r.status.describe();
        EXPECT_GE(r.status.error().offset, 0) << what << ": " << r.status.describe();
        EXPECT_LE(r.status.error().offset, static_cast<int64_t>(rec.size())) << what;
    };
    expect_error({2, 2, 0, 5, 0x84, 1}, 4, ErrorKind::BadScanline, "length mismatch");
    expect_error({2, 2, 0, 4, 0x85, 1}, 4, ErrorKind::BadScanline, "run overrun");
    expect_error({2, 2, 0, 4, 0x82, 1, 0x03, 1, 2, 3}, 4, ErrorKind::BadScanline,
                 "literal overrun");
    expect_error({2, 2, 0, 4, 0x84, 1, 0x84}, 4, ErrorKind::Truncated, "EOF inside a stream");
    expect_error({2, 2, 0}, 4, ErrorKind::Truncated, "EOF inside the marker");
    expect_error({0x80, 0x40, 0x20, 0x81, 0x80}, 2, ErrorKind::Truncated, "EOF in flat data");
    expect_error({0x80, 0x40, 0x20, 0x81, 1, 1}, 5, ErrorKind::Truncated, "EOF in a marker");
}

TEST(ScanlineDecode, SkipFindsTheSameEndAsDecode) {
    const ByteVector records =
        concat({rle20_row0_encoded(), concat({{0x80, 0x40, 0x20, 0x81}, {1, 1, 1, 19}}),
                repeat_pixel({0x90, 1, 2, 0x80}, 20)});
    auto src = memory_source(records.data(), records.size(), "three");
    ByteCursor skip(*src, 0), dec(*src, 0);
    ByteVector px(80);
    for (int s = 0; s < 3; ++s) {
        ASSERT_TRUE(skip_scanline4(skip, 20).ok());
        ASSERT_TRUE(decode_scanline4(dec, 20, px.data()).ok());
        EXPECT_EQ(skip.offset(), dec.offset()) << s;
    }
    EXPECT_EQ(skip.offset(), static_cast<int64_t>(records.size()));
}

TEST(ScanlineDecode, SpectralFlat) {
    ByteVector rec;
    for (int i = 0; i < 3 * 7; ++i) rec.push_back(static_cast<uint8_t>(i + 1));
    auto src = memory_source(rec.data(), rec.size(), "spec");
    ByteCursor cursor(*src, 0);
    ByteVector out(21);
    ASSERT_TRUE(decode_scanline_flat(cursor, 3, 7, out.data()).ok());
    EXPECT_EQ(out, rec);
    ByteCursor short_cursor(*src, 0);
    ByteVector more(28);
    Status s = decode_scanline_flat(short_cursor, 4, 7, more.data());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated);
}

TEST(ByteCursor, SmallWindowOverANonContiguousSource) {
    ByteVector data(10000);
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 7);
    auto src = callback_source(
        [&](int64_t off, void* dst, size_t n, size_t* got) {
            const size_t avail = off >= 10000 ? 0 : 10000 - static_cast<size_t>(off);
            *got = std::min(n, avail);
            std::memcpy(dst, data.data() + off, *got);
            return Status();
        },
        10000, "callback");
    ByteCursor c(*src, 5, 64);
    size_t pos = 5;
    while (pos < data.size()) {
        const size_t want = std::min<size_t>(50, data.size() - pos);
        ASSERT_EQ(c.ensure(want), want) << pos;
        ASSERT_EQ(std::memcmp(c.data(), data.data() + pos, want), 0) << pos;
        c.advance(want);
        pos += want;
    }
    EXPECT_EQ(c.ensure(1), 0u);
    c.seek(3);
    ASSERT_EQ(c.ensure(2), 2u);
    EXPECT_EQ(c.data()[0], data[3]);
}

}  // namespace
}  // namespace radiance
