// SPDX-License-Identifier: Apache-2.0
// The reader's size limits against crafted pictures of every scanline kind (old-style runs, new
// RLE, spectral) and OpenImageIO's own bomb files: refused at open, before any large allocation,
// with the limit named; and legitimately large pictures (a 40000-pixel scanline, 8K x 8K)
// still read. Expected minimum sizes are worked out from the encodings by hand in the comments.
#include <gtest/gtest.h>

#include "allocation_probe.hpp"
#include "hostile_util.hpp"
#include "picture/picture_limits.hpp"
#include "test_support.hpp"

namespace radiance::hostile {
namespace {

constexpr size_t kSmallAllocation = 1 << 20;
const std::vector<uint8_t> kPixel{0x80, 0x40, 0x20, 0x81};

// An old-RLE scanline of `length` pixels in the fewest bytes: one literal pixel, then markers of
// 255 (each repeating 255 << 8k times) until the scanline is covered.
std::vector<uint8_t> shortest_old_rle_scanline(int64_t length) {
    std::vector<uint8_t> line = kPixel;
    for (int64_t covered = 1; covered < length; covered *= 256)
        line.insert(line.end(), {1, 1, 1, 255});
    return line;
}

std::vector<uint8_t> repeated(const std::vector<uint8_t>& head, const std::vector<uint8_t>& line,
                              int64_t times) {
    std::vector<uint8_t> out = head;
    out.reserve(head.size() + line.size() * static_cast<size_t>(times));
    for (int64_t i = 0; i < times; ++i) out.insert(out.end(), line.begin(), line.end());
    return out;
}

Status open_only(const std::vector<uint8_t>& file, const std::string& name,
                 const ReaderOptions& options = {}) {
    std::unique_ptr<PictureReader> r;
    return PictureReader::open(memory_source(file.data(), file.size(), name), options, &r);
}

void expect_refused(const Status& s, const std::string& limit) {
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    EXPECT_NE(s.describe().find(limit), std::string::npos) << s.describe();
}

TEST(SizeLimits, TheShortestScanlineOfEachKind) {
    const PixelFormat rgb;
    // 1 pixel: the literal alone. 2..256: one marker. 257..65536: two. 131072: three.
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 1), 4);
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 2), 8);
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 256), 8);
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 257), 12);
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 65536), 12);
    EXPECT_EQ(detail::min_scanline_bytes(rgb, 131072), 16);
    // Spectral scanlines are flat: NCOMP + 1 bytes a pixel.
    PixelFormat spectral;
    spectral.model = ColourModel::Spectral;
    spectral.channels = 6;
    EXPECT_EQ(detail::min_scanline_bytes(spectral, 100), 700);
    // And the shortest encodings really decode: 131072 pixels from 16 bytes.
    const std::vector<uint8_t> line = shortest_old_rle_scanline(131072);
    EXPECT_EQ(line.size(), 16u);
    std::unique_ptr<PictureReader> r;
    const std::vector<uint8_t> file = rgbe_head("-Y 1 +X 131072") + line;
    ASSERT_TRUE(
        PictureReader::open(memory_source(file.data(), file.size(), "one.hdr"), {}, &r).ok());
    std::vector<float> px(131072 * 3);
    ASSERT_TRUE(r->read_scanlines(0, 1, px.data()).ok());
    EXPECT_EQ(px[3 * 131071], 1.0f + 0.5f / 128);
}

TEST(SizeLimits, DefaultsAreOpenImageIO32s) {
    const ReaderOptions o;
    EXPECT_EQ(o.max_dimension, int64_t(1) << 20);
    EXPECT_LE(o.max_image_bytes, int64_t(32) << 30);
    EXPECT_GT(o.max_image_bytes, int64_t(1) << 30);
}

TEST(SizeLimits, OldRleBombOf131072Squared) {
    // 131072 scanlines of the shortest 131072-pixel encoding: 2 MiB holding 192 GiB of floats.
    const std::vector<uint8_t> file =
        repeated(rgbe_head("-Y 131072 +X 131072"), shortest_old_rle_scanline(131072), 131072);
    AllocationProbe probe;
    expect_refused(open_only(file, "oldrle.hdr"), "max_image_bytes");
    // With the size limit out of the way, the compression-ratio check still refuses it.
    ReaderOptions no_size_limit;
    no_size_limit.max_image_bytes = int64_t(1) << 62;
    expect_refused(open_only(file, "oldrle.hdr", no_size_limit), "max_compression_ratio");
    EXPECT_LT(probe.largest(), kSmallAllocation);
}

TEST(SizeLimits, NewRleBombWithTooFewBytes) {
    // 30000 x 30000 (10 GiB of floats, under the size limit on machines with 16 GiB or more) with
    // one real new-RLE scanline: each scanline needs 12 bytes at the least, the file has 2 KiB.
    std::vector<uint8_t> line{2, 2, 0x75, 0x30};
    for (int c = 0; c < 4; ++c)
        for (int left = 30000; left > 0; left -= 127)
            line.insert(line.end(), {static_cast<uint8_t>(128 + std::min(left, 127)), 0x80});
    const std::vector<uint8_t> file = rgbe_head("-Y 30000 +X 30000") + line;
    ReaderOptions roomy;
    roomy.max_image_bytes = int64_t(1) << 40;
    AllocationProbe probe;
    const Status s = open_only(file, "newrle.hdr", roomy);
    expect_refused(s, "need at least 12 bytes");
    EXPECT_LT(probe.largest(), kSmallAllocation);
}

TEST(SizeLimits, SpectralBombs) {
    // 24 bands on 65536 x 65536: 384 GiB of floats.
    const std::vector<uint8_t> huge =
        bytes_of("#?RADIANCE\nNCOMP=24\nFORMAT=Radiance_spectra\n\n-Y 65536 +X 65536\n");
    AllocationProbe probe;
    expect_refused(open_only(huge, "huge.hsr"), "max_image_bytes");
    // Flat scanlines of 7 bytes a pixel: 1000 x 1000 needs 7 MB, not 7 KB.
    const std::vector<uint8_t> short_data =
        bytes_of("#?RADIANCE\nNCOMP=6\nFORMAT=Radiance_spectra\n\n-Y 1000 +X 1000\n") +
        std::vector<uint8_t>(7000);
    expect_refused(open_only(short_data, "short.hsr"), "need at least 7000 bytes");
    // Over a side of 2^20.
    const std::vector<uint8_t> wide =
        bytes_of("#?RADIANCE\nNCOMP=6\nFORMAT=Radiance_spectra\n\n-Y 1 +X 1048577\n");
    expect_refused(open_only(wide, "wide.hsr"), "max_dimension");
    EXPECT_LT(probe.largest(), kSmallAllocation);
}

TEST(SizeLimits, OpenImageIOsBombFiles) {
    // OIIO's testsuite: 40000 x 40000 declared in 53 bytes; "-Y4 +X8888888" after a header that
    // starts with an empty line (refused before its size matters).
    for (const std::string name : {"oiio_bomb-40000.hdr", "oiio_crash-res.hdr"}) {
        const std::string path = corpus_file("real-world/" + name);
        RADIANCE_REQUIRE_REFERENCE(!path.empty(), test::shared_path("corpus/real-world/" + name));
        const std::vector<uint8_t> file = file_bytes(path);
        AllocationProbe probe;
        const Status s = open_only(file, name);
        EXPECT_FALSE(s.ok()) << name;
        if (name == "oiio_bomb-40000.hdr") expect_refused(s, "need at least 12 bytes");
        EXPECT_LT(probe.largest(), kSmallAllocation) << name;
    }
}

TEST(SizeLimits, LegitimateLargePicturesRead) {
    // A 40000-pixel scanline is flat (new RLE stops at 32767): 160 KB a scanline.
    const std::vector<uint8_t> flat = repeated({}, kPixel, 40000);
    const std::vector<uint8_t> wide = repeated(rgbe_head("-Y 3 +X 40000"), flat, 3);
    std::vector<float> px;
    ASSERT_TRUE(read_whole(wide, "wide.hdr", {}, &px).ok());
    EXPECT_EQ(px.size(), 3u * 40000 * 3);
    EXPECT_EQ(px.back(), 0.25f + 0.5f / 128);
    // An 8K x 8K render of one colour in new RLE, the shortest Radiance writes it: 524 bytes a
    // scanline, 768 MiB of floats. Open it and read its last scanline.
    std::vector<uint8_t> line{2, 2, 0x20, 0x00};
    for (int c = 0; c < 4; ++c)
        for (int left = 8192; left > 0; left -= 127)
            line.insert(line.end(), {static_cast<uint8_t>(128 + std::min(left, 127)), kPixel[c]});
    EXPECT_EQ(line.size(), 524u);
    const std::vector<uint8_t> render = repeated(rgbe_head("-Y 8192 +X 8192"), line, 8192);
    std::unique_ptr<PictureReader> r;
    const Status s =
        PictureReader::open(memory_source(render.data(), render.size(), "8k.hdr"), {}, &r);
    ASSERT_TRUE(s.ok()) << s.describe();
    std::vector<float> last(8192 * 3);
    ASSERT_TRUE(r->read_scanlines(8191, 8192, last.data()).ok());
    EXPECT_EQ(last[3 * 8191 + 1], 0.5f + 0.5f / 128);
}

}  // namespace
}  // namespace radiance::hostile
