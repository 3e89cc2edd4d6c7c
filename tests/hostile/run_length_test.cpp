// SPDX-License-Identifier: Apache-2.0
// Run lengths that overflow or overrun: old-style markers whose counts exceed every scanline, new
// RLE runs and literals crossing the end of their component, records claiming another length.
// Never a crash or a hang; a bad record fails with the offset of the code that broke it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "hostile_util.hpp"

namespace radiance::hostile {
namespace {

const std::vector<uint8_t> kPixelA{0x80, 0x40, 0x20, 0x81};  // (1, .5, .25) -> decodes with +0.5
const std::vector<uint8_t> kPixelB{0xc8, 0x64, 0x32, 0x82};

std::vector<uint8_t> repeat(const std::vector<uint8_t>& v, int times) {
    std::vector<uint8_t> out;
    for (int i = 0; i < times; ++i) out = out + v;
    return out;
}

TEST(RunLengths, OldMarkersBeyondThirtyTwoBitsFillTheScanlineAndStop) {
    // Eleven markers of 0 (each adds nothing but moves the count up a byte) then one of 255: a
    // count of 255 * 2^88, far past any integer type. The scanline of 20 is filled with A and the
    // rest dropped, as Radiance does; the next scanline, B then a marker of 19, reads normally.
    const std::vector<uint8_t> file = rgbe_head("-Y 2 +X 20") + kPixelA + repeat({1, 1, 1, 0}, 11) +
                                      std::vector<uint8_t>{1, 1, 1, 255} + kPixelB +
                                      std::vector<uint8_t>{1, 1, 1, 19};
    std::vector<float> px;
    const Status s = read_whole(file, "markers.hdr", {}, &px);
    ASSERT_TRUE(s.ok()) << s.describe();
    ASSERT_EQ(px.size(), 120u);
    for (int i = 0; i < 20; ++i) EXPECT_EQ(px[3 * i], 128.5f / 128) << i;
    for (int i = 20; i < 40; ++i) EXPECT_EQ(px[3 * i], 200.5f / 64) << i;
}

TEST(RunLengths, AMarkerAsTheFirstPixelIsALiteral) {
    const std::vector<uint8_t> file =
        rgbe_head("-Y 1 +X 2") + std::vector<uint8_t>{1, 1, 1, 200} + kPixelA;
    std::vector<float> px;
    ASSERT_TRUE(read_whole(file, "first.hdr", {}, &px).ok());
    EXPECT_EQ(px[0], 1.5f * std::ldexp(1.0f, 200 - 136));
}

struct BadRecord {
    const char* what;
    std::vector<uint8_t> record;  // for a scanline of 20
    ErrorKind kind;
    int64_t offset_in_record;  // where the error must point
};

void PrintTo(const BadRecord& c, std::ostream* os) { *os << c.what; }

class BadRecords : public ::testing::TestWithParam<BadRecord> {};

// The records are shorter than any whole scanline of 20 pixels (8 bytes), which open refuses when
// the source's size is known: read them from a source that does not say its size, so the
// decoder meets them.
std::shared_ptr<const ByteSource> without_size(const std::vector<uint8_t>& bytes) {
    return callback_source(
        [&bytes](int64_t offset, void* dst, size_t n, size_t* got) {
            const size_t start = std::min(bytes.size(), static_cast<size_t>(offset));
            *got = std::min(n, bytes.size() - start);
            if (*got) std::memcpy(dst, bytes.data() + start, *got);
            return Status();
        },
        -1, "bad.hdr");
}

TEST_P(BadRecords, FailAtTheOffendingCode) {
    const BadRecord& c = GetParam();
    const std::vector<uint8_t> head = rgbe_head("-Y 1 +X 20");
    const std::vector<uint8_t> file = head + c.record;
    const Status s = read_whole(without_size(file), ReaderOptions());
    ASSERT_FALSE(s.ok()) << c.what;
    EXPECT_EQ(s.error().kind, c.kind) << s.describe();
    EXPECT_EQ(s.error().offset, static_cast<int64_t>(head.size()) + c.offset_in_record)
        << s.describe();
    EXPECT_EQ(s.error().scanline, 0);
    expect_located(s, "bad.hdr", static_cast<int64_t>(file.size()));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRecords,
    ::testing::Values(
        BadRecord{
            "run of 127 in a scanline of 20", {2, 2, 0, 20, 255, 7}, ErrorKind::BadScanline, 4},
        BadRecord{
            "run of 21 after a literal of 0", {2, 2, 0, 20, 0, 0x95, 7}, ErrorKind::BadScanline, 5},
        BadRecord{"literal of 128", {2, 2, 0, 20, 128, 1, 2, 3}, ErrorKind::BadScanline, 4},
        BadRecord{"second component overruns",
                  {2, 2, 0, 20, 0x94, 1, 0x90, 2, 0x85, 3},
                  ErrorKind::BadScanline,
                  8},
        BadRecord{"record claims 21 pixels", {2, 2, 0, 21, 0x95, 1}, ErrorKind::BadScanline, 0},
        BadRecord{"record claims 32767 pixels", {2, 2, 0x7f, 0xff}, ErrorKind::BadScanline, 0},
        BadRecord{"run value missing", {2, 2, 0, 20, 0x94}, ErrorKind::Truncated, 4},
        BadRecord{"literal cut short", {2, 2, 0, 20, 20, 1, 2}, ErrorKind::Truncated, 5}));

TEST(RunLengths, EndlessZeroLengthLiteralsEndAtTheData) {
    // Code 0 is a legal literal of nothing; a megabyte of them must simply run out, not spin.
    const std::vector<uint8_t> file = rgbe_head("-Y 1 +X 20") + std::vector<uint8_t>{2, 2, 0, 20} +
                                      std::vector<uint8_t>(1 << 20, 0);
    const Status s = read_whole(file, "zeros.hdr");
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    EXPECT_EQ(s.error().offset, static_cast<int64_t>(file.size()));
}

}  // namespace
}  // namespace radiance::hostile
