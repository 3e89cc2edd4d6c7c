// SPDX-License-Identifier: Apache-2.0
// Decompression bombs: huge dimensions in tiny files are refused at open, before anything is
// allocated for them and before any pixel byte is read, whether the source knows its size or not.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

#include "allocation_probe.hpp"
#include "hostile_util.hpp"

namespace radiance::hostile {
namespace {

constexpr size_t kSmallAllocation = 1 << 20;

// A source that does not know its size (a pipe, an IOProxy without one) and records how far it
// was read.
struct SizelessSource {
    std::vector<uint8_t> bytes;
    std::shared_ptr<std::atomic<int64_t>> furthest = std::make_shared<std::atomic<int64_t>>(0);
    std::shared_ptr<const ByteSource> source() const {
        const std::vector<uint8_t>* b = &bytes;
        auto far = furthest;
        return callback_source(
            [b, far](int64_t offset, void* dst, size_t n, size_t* got) {
                const size_t start = std::min(b->size(), static_cast<size_t>(offset));
                *got = std::min(n, b->size() - start);
                if (*got) std::memcpy(dst, b->data() + start, *got);
                int64_t end = offset + static_cast<int64_t>(*got), seen = far->load();
                while (end > seen && !far->compare_exchange_weak(seen, end)) {}
                return Status();
            },
            -1, "sizeless.hdr");
    }
};

TEST(Bombs, HugeDimensionsInATinyFileAreRefusedAtOpen) {
    const std::vector<uint8_t> file =
        rgbe_head("-Y 2000000000 +X 2000000000") + std::vector<uint8_t>(8);
    AllocationProbe probe;
    const Status s = read_whole(file, "bomb.hdr");
    EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    expect_located(s, "bomb.hdr", static_cast<int64_t>(file.size()));
    EXPECT_EQ(s.error().offset, 35);  // the resolution line
    EXPECT_LT(probe.largest(), kSmallAllocation);
}

TEST(Bombs, MoreScanlinesThanTheFileCanHoldAreRefusedAtOpen) {
    // 100 million scanlines need at least 400 MB; the file has 8 bytes of data.
    const std::vector<uint8_t> file = rgbe_head("-Y 100000000 +X 10") + std::vector<uint8_t>(8);
    AllocationProbe probe;
    const Status s = read_whole(file, "bomb.hdr");
    EXPECT_TRUE(s.error().kind == ErrorKind::Truncated || s.error().kind == ErrorKind::TooLarge)
        << s.describe();
    expect_located(s, "bomb.hdr", static_cast<int64_t>(file.size()));
    EXPECT_LT(probe.largest(), kSmallAllocation);

    // Spectral scanlines are flat, so their full size is known: 1000 x 1000 x 7 bytes.
    const std::vector<uint8_t> spectral =
        bytes_of("#?RADIANCE\nNCOMP=6\nFORMAT=Radiance_spectra\n\n-Y 1000 +X 1000\n") +
        std::vector<uint8_t>(7000);
    const Status t = read_whole(spectral, "bomb.hsr");
    EXPECT_TRUE(t.error().kind == ErrorKind::Truncated || t.error().kind == ErrorKind::TooLarge)
        << t.describe();
    expect_located(t, "bomb.hsr", static_cast<int64_t>(spectral.size()));
}

TEST(Bombs, ASizelessSourceIsHeldToTheReaderLimits) {
    SizelessSource in;
    in.bytes = rgbe_head("-Y 100000 +X 100000") + std::vector<uint8_t>(64, 0x80);
    ReaderOptions options;
    options.max_image_bytes = int64_t(12) << 24;
    AllocationProbe probe;
    const Status s = read_whole(in.source(), options);
    EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    EXPECT_EQ(s.error().source, "sizeless.hdr");
    EXPECT_LT(probe.largest(), kSmallAllocation);
    EXPECT_LE(in.furthest->load(), static_cast<int64_t>(in.bytes.size()));
}

// Old-style run markers describe 2^28 pixels in 16 bytes. Nothing about the file size can refuse
// that (it is valid data), so the reader's limits must: both of them, before any allocation.
std::vector<uint8_t> old_rle_bomb() {
    return rgbe_head("-Y 1 +X 268435456") + std::vector<uint8_t>{0x80, 0x40, 0x20, 0x81, 1,   1, 1,
                                                                 255,  1,    1,    1,    255, 1, 1,
                                                                 1,    255,  1,    1,    1,   15};
}

TEST(Bombs, OldRunMarkersCannotOutrunTheLimits) {
    const std::vector<uint8_t> file = old_rle_bomb();
    ReaderOptions pixels_limit;
    pixels_limit.max_image_bytes = int64_t(12) << 24;
    ReaderOptions line_limit;
    line_limit.max_scanline_bytes = int64_t(1) << 24;
    for (const ReaderOptions& options : {pixels_limit, line_limit}) {
        AllocationProbe probe;
        const Status s = read_whole(file, "oldrle-bomb.hdr", options);
        EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
        expect_located(s, "oldrle-bomb.hdr", static_cast<int64_t>(file.size()));
        EXPECT_LT(probe.largest(), kSmallAllocation);
    }
}

TEST(Bombs, ReadingOneScanlineOfAHugeSizelessPictureAllocatesOneScanline) {
    // 10^9 pixels pass the default limits when the size is unknown; reading the first scanline must
    // still allocate only for that scanline, and the second must fail as truncated.
    SizelessSource in;
    const std::vector<uint8_t> pixel{0x80, 0x40, 0x20, 0x81};
    in.bytes = rgbe_head("-Y 1000000 +X 1000");
    for (int i = 0; i < 1000; ++i) in.bytes.insert(in.bytes.end(), pixel.begin(), pixel.end());
    std::unique_ptr<PictureReader> r;
    ASSERT_TRUE(PictureReader::open(in.source(), {}, &r).ok());
    std::vector<float> line(3000);
    AllocationProbe probe;
    ASSERT_TRUE(r->read_scanlines(0, 1, line.data()).ok());
    EXPECT_EQ(line[0], 1.0f + 0.5f / 128);
    const Status s = r->read_scanlines(1, 2, line.data());
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    EXPECT_EQ(s.error().scanline, 1);
    EXPECT_LT(probe.largest(), size_t(4) << 20);
}

}  // namespace
}  // namespace radiance::hostile
