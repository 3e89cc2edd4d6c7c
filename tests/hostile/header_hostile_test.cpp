// SPDX-License-Identifier: Apache-2.0
// Hostile headers and resolution lines: gigantic lines, a header with no end, an endless stream,
// NUL bytes, binary first bytes, malformed resolutions. Each is refused (or read) with bounded
// memory and reads, and a refusal names the source and the offset.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

#include "allocation_probe.hpp"
#include "hostile_util.hpp"

namespace radiance::hostile {
namespace {

TEST(HostileHeader, AGiganticLineHitsTheHeaderLimit) {
    std::vector<uint8_t> file = bytes_of("#?RADIANCE\n") + std::vector<uint8_t>(3 << 20, 'a') +
                                bytes_of("\n\n-Y 1 +X 1\n") +
                                std::vector<uint8_t>{0x80, 0x80, 0x80, 0x81};
    ReaderOptions options;
    options.header_limits.max_bytes = 1 << 20;
    AllocationProbe probe;
    const Status s = read_whole(file, "long.hdr", options);
    EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    expect_located(s, "long.hdr", static_cast<int64_t>(file.size()));
    EXPECT_EQ(s.error().offset, 11);  // the start of the long line
    EXPECT_LT(probe.largest(), size_t(4) << 20);
    // Under the limit the same line is simply a (long) history line.
    options.header_limits.max_bytes = 4 << 20;
    EXPECT_TRUE(read_whole(file, "long.hdr", options).ok());
}

TEST(HostileHeader, AnEndlessStreamIsCutAtTheLimit) {
    auto read_so_far = std::make_shared<std::atomic<int64_t>>(0);
    auto endless = callback_source(
        [read_so_far](int64_t offset, void* dst, size_t n, size_t* got) {
            std::memset(dst, offset == 0 ? '#' : 'x', n);
            *got = n;
            *read_so_far += static_cast<int64_t>(n);
            return Status();
        },
        -1, "endless");
    InfoHeader h;
    int64_t end = 0;
    HeaderLimits limits;
    limits.max_bytes = 1 << 20;
    const Status s = read_info_header(*endless, 0, &h, &end, limits);
    EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    EXPECT_EQ(s.error().source, "endless");
    EXPECT_LT(read_so_far->load(), int64_t(2) << 20);
}

TEST(HostileHeader, NoEndIsTruncatedAtTheEndOfTheData) {
    const std::vector<uint8_t> file = bytes_of("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=2\n");
    const Status s = read_whole(file, "open.hdr");
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    expect_located(s, "open.hdr", static_cast<int64_t>(file.size()));
    EXPECT_EQ(s.error().offset, static_cast<int64_t>(file.size()));
}

TEST(HostileHeader, NulBytesInsideLinesAreKeptAndHarmless) {
    std::vector<uint8_t> file = bytes_of("#?RADIANCE\nA");
    file.push_back(0);
    file = file + bytes_of("B\nEXPOSURE=2");
    file.push_back(0);
    file = file + bytes_of("junk\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n") +
           std::vector<uint8_t>{0x80, 0x80, 0x80, 0x81};
    std::unique_ptr<PictureReader> r;
    const Status s =
        PictureReader::open(memory_source(file.data(), file.size(), "nul.hdr"), {}, &r);
    ASSERT_TRUE(s.ok()) << s.describe();
    ASSERT_EQ(r->header().lines().size(), 2u);
    EXPECT_EQ(r->header().lines()[0], std::string("A\0B", 3));
    EXPECT_EQ(r->header().exposure(), 2.0);  // atof stops at the NUL, as in Radiance
    std::vector<float> px(3);
    EXPECT_TRUE(r->read_scanlines(0, 1, px.data()).ok());
}

TEST(HostileHeader, BinaryFirstBytesAreNotARadianceFile) {
    for (uint8_t first : {uint8_t(0), uint8_t(0x80), uint8_t(0xff), uint8_t('\n')}) {
        std::vector<uint8_t> file{first};
        file = file + bytes_of("#?RADIANCE\n\n-Y 1 +X 1\n") + std::vector<uint8_t>(4, 0x80);
        const Status s = read_whole(file, "binary.hdr");
        EXPECT_EQ(s.error().kind, ErrorKind::BadHeader) << int(first) << " " << s.describe();
        expect_located(s, "binary.hdr", static_cast<int64_t>(file.size()));
        EXPECT_EQ(s.error().offset, 0);
    }
}

TEST(HostileHeader, MalformedResolutionLines) {
    const std::vector<std::string> bad = {
        "-Y 99999999999 +X 1",
        "-Y 0 +X 5",
        "-Y 5 -Y 5",
        "+Z 1 +X 1",
        "-Y -5 +X 5",
        "-Y 5 +X 5 junk",
        "-Y 5",
        "",
        "-Y 5 +X 5 +X 5",
        "-Y           5 +X             5"};  // longer than Radiance's 31-byte line
    for (const std::string& line : bad) {
        const std::vector<uint8_t> file = rgbe_head(line) + std::vector<uint8_t>(4096, 0x80);
        const Status s = read_whole(file, "res.hdr");
        EXPECT_EQ(s.error().kind, ErrorKind::BadResolution)
            << "\"" << line << "\": " << s.describe();
        expect_located(s, "res.hdr", static_cast<int64_t>(file.size()));
        EXPECT_EQ(s.error().offset, 35) << line;
    }
    // A resolution line with no end at all.
    const std::vector<uint8_t> cut = bytes_of("#?RADIANCE\n\n-Y 5 +X");
    const Status s = read_whole(cut, "cut.hdr");
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    expect_located(s, "cut.hdr", static_cast<int64_t>(cut.size()));
}

}  // namespace
}  // namespace radiance::hostile
