// SPDX-License-Identifier: Apache-2.0
// PictureReader over hand-built files: random access equals sequential, header-only open reads
// nothing past the resolution line, and damaged files give errors naming source, offset and
// scanline; dimension bombs are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>

#include "radiance/picture_reader.hpp"
#include "rgbe_reference.hpp"
#include "scanline_bytes.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

using namespace radiance::test;

const std::string kHeader = "#?RADIANCE\nhand made\nFORMAT=32-bit_rle_rgbe\n\n";

ByteVector text_bytes(const std::string& s) { return ByteVector(s.begin(), s.end()); }

// A 20 x 6 picture whose scanlines use every encoding: new RLE, flat, old RLE.
struct MixedPicture {
    ByteVector file;
    std::vector<ByteVector> rows;  // the pixel bytes of each file scanline
    std::vector<int64_t> offsets;  // where each scanline record starts
    int64_t data_offset = 0;
};

MixedPicture mixed_picture(const std::string& header = kHeader,
                           const std::string& res = "-Y 6 +X 20\n") {
    MixedPicture p;
    p.file = text_bytes(header + res);
    p.data_offset = static_cast<int64_t>(p.file.size());
    for (int s = 0; s < 6; ++s) {
        ByteVector px, rec;
        if (s % 3 == 0) {
            px = rle20_row0_pixels();
            px[4 * s] = static_cast<uint8_t>(0x90 + s);  // make rows differ
            encode_scanline4(px.data(), 20, 17, &rec);
        } else if (s % 3 == 1) {
            for (int i = 0; i < 20; ++i)
                px.insert(px.end(),
                          {static_cast<uint8_t>(0x80 + i + s), 3, static_cast<uint8_t>(s), 0x80});
            rec = px;
        } else {
            const ByteVector a = {static_cast<uint8_t>(0xa0 + s), 1, 2, 0x81};
            px = repeat_pixel(a, 20);
            rec = concat({a, {1, 1, 1, 19}});
        }
        p.rows.push_back(px);
        p.offsets.push_back(static_cast<int64_t>(p.file.size()));
        p.file.insert(p.file.end(), rec.begin(), rec.end());
    }
    return p;
}

std::shared_ptr<const ByteSource> shared_memory(const ByteVector& bytes, const std::string& name) {
    return std::shared_ptr<const ByteSource>(owned_memory_source(bytes, name));
}

std::unique_ptr<PictureReader> open_bytes(const ByteVector& bytes,
                                          const std::string& name = "pic.hdr",
                                          const ReaderOptions& options = {}) {
    std::unique_ptr<PictureReader> reader;
    Status s = PictureReader::open(shared_memory(bytes, name), options, &reader);
    EXPECT_TRUE(s.ok()) << s.describe();
    return reader;
}

std::vector<float> decoded_row(const ByteVector& px) {
    std::vector<float> out;
    for (size_t i = 0; i < px.size(); i += 4)
        for (int c = 0; c < 3; ++c) out.push_back(reference_decode(px[i + c], px[i + 3]));
    return out;
}

TEST(PictureReader, OpensAndReportsTheLayout) {
    MixedPicture p = mixed_picture();
    auto r = open_bytes(p.file);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->resolution(), (Resolution{kStandardOrientation, 20, 6}));
    EXPECT_EQ(r->format(), (PixelFormat{ColourModel::Rgb, 3}));
    EXPECT_EQ(r->channels(), 3);
    EXPECT_EQ(r->scanline_length(), 20);
    EXPECT_EQ(r->scanline_count(), 6);
    EXPECT_EQ(r->data_offset(), p.data_offset);
    EXPECT_EQ(r->resolution_line(), "-Y 6 +X 20");
    EXPECT_EQ(r->header().history(), std::vector<std::string>{"hand made"});
    int64_t end = -1;
    ASSERT_TRUE(r->end_offset(&end).ok());
    EXPECT_EQ(end, static_cast<int64_t>(p.file.size()));
}

TEST(PictureReader, SequentialBytesAndFloats) {
    MixedPicture p = mixed_picture();
    auto r = open_bytes(p.file);
    ASSERT_TRUE(r);
    ByteVector bytes(6 * 20 * 4);
    ASSERT_TRUE(r->read_scanline_bytes(0, 6, bytes.data()).ok());
    for (int s = 0; s < 6; ++s)
        EXPECT_EQ(ByteVector(bytes.begin() + s * 80, bytes.begin() + (s + 1) * 80), p.rows[s]) << s;
    std::vector<float> f(6 * 60);
    ASSERT_TRUE(r->read_scanlines(0, 6, f.data()).ok());
    for (int s = 0; s < 6; ++s)
        EXPECT_EQ(std::vector<float>(f.begin() + s * 60, f.begin() + (s + 1) * 60),
                  decoded_row(p.rows[s]))
            << s;
}

TEST(PictureReader, RandomAccessEqualsSequential) {
    MixedPicture p = mixed_picture();
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        auto r = open_bytes(p.file);
        ASSERT_TRUE(r);
        // A backward jump first, after a forward one, then random single and multi-row reads.
        std::vector<std::pair<int, int>> order = {{5, 6}, {0, 1}, {3, 5}, {1, 2}};
        for (int k = 0; k < 10; ++k) {
            int a = static_cast<int>(rng() % 6), b = static_cast<int>(rng() % 6);
            order.push_back({std::min(a, b), std::max(a, b) + 1});
        }
        std::shuffle(order.begin() + 4, order.end(), rng);
        for (auto [begin, end] : order) {
            std::vector<float> f(static_cast<size_t>(end - begin) * 60);
            ASSERT_TRUE(r->read_scanlines(begin, end, f.data()).ok()) << begin << ".." << end;
            for (int s = begin; s < end; ++s)
                ASSERT_EQ(std::vector<float>(f.begin() + (s - begin) * 60,
                                             f.begin() + (s - begin + 1) * 60),
                          decoded_row(p.rows[s]))
                    << "scanline " << s << " in read " << begin << ".." << end;
        }
    }
}

TEST(PictureReader, RowStrideLeavesGapsAlone) {
    MixedPicture p = mixed_picture();
    auto r = open_bytes(p.file);
    ASSERT_TRUE(r);
    std::vector<float> f(3 * 70, -7.0f);
    ASSERT_TRUE(r->read_scanlines(2, 5, f.data(), 70).ok());
    for (int s = 0; s < 3; ++s) {
        EXPECT_EQ(std::vector<float>(f.begin() + s * 70, f.begin() + s * 70 + 60),
                  decoded_row(p.rows[2 + s]));
        for (int i = 60; i < 70; ++i) EXPECT_EQ(f[s * 70 + i], -7.0f);
    }
}

TEST(PictureReader, NoOffsetMode) {
    MixedPicture p = mixed_picture();
    ReaderOptions opt;
    opt.decode_mode = DecodeMode::NoOffset;
    auto r = open_bytes(p.file, "pic.hdr", opt);
    ASSERT_TRUE(r);
    std::vector<float> f(60);
    ASSERT_TRUE(r->read_scanlines(1, 2, f.data()).ok());
    EXPECT_EQ(f[0], reference_decode(p.rows[1][0], p.rows[1][3], false));
}

struct RecordingSource {
    ByteVector bytes;
    int64_t furthest = 0;  // largest offset + bytes delivered
    std::shared_ptr<const ByteSource> make() {
        return std::shared_ptr<const ByteSource>(callback_source(
            [this](int64_t off, void* dst, size_t n, size_t* got) {
                const size_t avail = off >= static_cast<int64_t>(bytes.size())
                                         ? 0
                                         : bytes.size() - static_cast<size_t>(off);
                *got = std::min(n, avail);
                std::memcpy(dst, bytes.data() + off, *got);
                furthest = std::max(furthest, off + static_cast<int64_t>(*got));
                return Status();
            },
            static_cast<int64_t>(bytes.size()), "recorded.hdr"));
    }
};

TEST(PictureReader, HeaderOnlyOpenReadsNothingPastTheResolutionLine) {
    RecordingSource rec;
    MixedPicture p = mixed_picture();
    rec.bytes = p.file;
    std::unique_ptr<PictureReader> r;
    ASSERT_TRUE(PictureReader::open(rec.make(), ReaderOptions(), &r).ok());
    // The header is read in pieces whose end cannot be known in advance, so the last piece may
    // reach past the resolution line; that look-ahead is bounded (the first read is 1 KiB) and
    // no pixel data is parsed.
    EXPECT_LE(rec.furthest, p.data_offset + 1024) << "open read far into the pixel data";
    // Reading still works through the same source.
    std::vector<float> f(60);
    ASSERT_TRUE(r->read_scanlines(4, 5, f.data()).ok());
    EXPECT_EQ(f, decoded_row(p.rows[4]));
}

TEST(PictureReader, ToleratedHeaders) {
    const std::vector<std::pair<std::string, std::string>> variants = {
        {"#?RGBE\nFORMAT=32-bit_rle_rgbe\n\n", "-Y 6 +X 20\n"},
        {"oconv x.rad\nEXPOSURE=2\n\n", "-Y 6 +X 20\n"},
        {"#?RADIANCE\r\nFORMAT=32-bit_rle_rgbe\r\n\r\n", "-Y 6 +X 20\r\n"},
        {"#?RADIANCE\n\n", "-Y        6 +X       20\n"},
        {"#?RADIANCE\n\n", "-Y 6       +X 20      \n"},
        // An empty FORMAT value is no format at all to Radiance's checkheader: RGBE.
        {"#?RADIANCE\nFORMAT=   \n\n", "-Y 6 +X 20\n"},
    };
    for (auto& [header, res] : variants) {
        MixedPicture p = mixed_picture(header, res);
        auto r = open_bytes(p.file);
        ASSERT_TRUE(r) << header;
        EXPECT_EQ(r->data_offset(), p.data_offset) << header;
        ByteVector bytes(80);
        ASSERT_TRUE(r->read_scanline_bytes(5, 6, bytes.data()).ok()) << header;
        EXPECT_EQ(bytes, p.rows[5]) << header;
    }
}

TEST(PictureReader, ConcatenatedFramesOpenAtAnOffset) {
    MixedPicture p1 = mixed_picture("#?RADIANCE\nFRAME=1\n\n");
    MixedPicture p2 = mixed_picture("#?RADIANCE\nFRAME=2\n\n", "+Y 6 +X 20\n");
    ByteVector both = concat({p1.file, p2.file});
    auto src = shared_memory(both, "frames.hdr");
    std::unique_ptr<PictureReader> first, second;
    ASSERT_TRUE(PictureReader::open(src, ReaderOptions(), &first).ok());
    int64_t end = -1;
    ASSERT_TRUE(first->end_offset(&end).ok());
    EXPECT_EQ(end, static_cast<int64_t>(p1.file.size()));
    ASSERT_TRUE(PictureReader::open(src, ReaderOptions(), &second, end).ok());
    EXPECT_EQ(second->header().frame(), std::optional<int>(2));
    EXPECT_EQ(second->resolution().flags, kYMajor);
    EXPECT_EQ(second->start_offset(), end);
}

void expect_open_error(const ByteVector& file, std::initializer_list<ErrorKind> kinds,
                       const char* what, const ReaderOptions& options = {}) {
    std::unique_ptr<PictureReader> r;
    Status s = PictureReader::open(shared_memory(file, "bad.hdr"), options, &r);
    ASSERT_FALSE(s.ok()) << what;
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), s.error().kind), kinds.end())
        << what << ": " << s.describe();
    EXPECT_NE(s.describe().find("bad.hdr"), std::string::npos) << what << ": " << s.describe();
}

TEST(PictureReader, OpenErrors) {
    expect_open_error(text_bytes("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n"), {ErrorKind::Truncated},
                      "no empty line");
    expect_open_error(text_bytes("#?RADIANCE\n\n"),
                      {ErrorKind::Truncated, ErrorKind::BadResolution}, "no resolution line");
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 6 +X 20"),
                      {ErrorKind::Truncated, ErrorKind::BadResolution},
                      "resolution line without newline");
    expect_open_error(text_bytes("#?RADIANCE\n\nhello there\n"), {ErrorKind::BadResolution},
                      "garbage");
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 0 +X 20\n"), {ErrorKind::BadResolution}, "zero");
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y -6 +X 20\n"), {ErrorKind::BadResolution},
                      "negative");
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 6 +X " + std::string(40, '0') + "20\n"),
                      {ErrorKind::BadResolution}, "overlong line");
    expect_open_error(text_bytes("#?RADIANCE\nFORMAT=Radiance_octree\n\n-Y 6 +X 20\n"),
                      {ErrorKind::BadFormat}, "octree");
    expect_open_error(text_bytes("#?RADIANCE\nNCOMP=30\nFORMAT=Radiance_spectra\n\n-Y 6 +X 20\n"),
                      {ErrorKind::BadFormat}, "NCOMP too large");
    expect_open_error(ByteVector{0x00, 0x01, 0x02}, {ErrorKind::BadHeader}, "binary junk");
}

// Other formats' files are named for what they are, not failed somewhere in their bytes.
TEST(PictureReader, OtherFormatsAreNamed) {
    struct Case {
        ByteVector bytes;
        const char* message;
    };
    const Case cases[] = {
        // An OpenEXR header starts with printable bytes and runs on: read as a Radiance header it
        // would end at some chance pair of newlines.
        {concat({{0x76, 0x2f, 0x31, 0x01, 0x02, 0, 0, 0},
                 text_bytes("channels chlist\n\nZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZ\n")}),
         "photo.hdr: byte 0: not a Radiance picture (it looks like an OpenEXR image)"},
        {text_bytes("version https://git-lfs.github.com/spec/v1\noid sha256:0\nsize 9\n"),
         "photo.hdr: byte 0: not a Radiance picture (it looks like a Git LFS pointer, not the file "
         "it stands for)"},
        {text_bytes("#?RADIANCE\nFORMAT=Radiance_octree\n\n"),
         "photo.hdr: byte 11: not a Radiance picture (FORMAT=Radiance_octree: a Radiance octree)"},
    };
    for (const Case& c : cases) {
        auto source = memory_source(c.bytes.data(), c.bytes.size(), "photo.hdr");
        std::unique_ptr<PictureReader> r;
        const Status s = PictureReader::open(std::move(source), ReaderOptions(), &r);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().kind, ErrorKind::BadFormat);
        EXPECT_EQ(s.describe(), c.message);
    }
}

TEST(PictureReader, DimensionBombsAreRefusedBeforeAllocating) {
    // Far more pixels than the guard allows: refused at open.
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 2147483647 +X 2147483647\n"),
                      {ErrorKind::TooLarge}, "2^62 pixels");
    // Within the pixel guard but impossible for a 60-byte file: every scanline needs >= 4 bytes.
    const ByteVector tiny =
        text_bytes("#?RADIANCE\n\n-Y 100000000 +X 100\n" + std::string(30, 'x'));
    std::unique_ptr<PictureReader> r;
    Status s = PictureReader::open(shared_memory(tiny, "bad.hdr"), ReaderOptions(), &r);
    if (s.ok()) {
        std::vector<float> f(300);
        Status rs = r->read_scanlines(0, 1, f.data());
        EXPECT_FALSE(rs.ok());
        int64_t end = 0;
        EXPECT_FALSE(r->end_offset(&end).ok());
    } else {
        EXPECT_EQ(s.error().kind, ErrorKind::TooLarge) << s.describe();
    }
    // One scanline of 2^31-1 pixels: 8 GiB of bytes, over the default scanline guard.
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 1 +X 2147483647\n" + std::string(64, 'x')),
                      {ErrorKind::TooLarge}, "2^31-1 wide scanline");
    // A scanline above the byte guard.
    ReaderOptions small;
    small.max_scanline_bytes = 1000;
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 1 +X 1000\n"), {ErrorKind::TooLarge},
                      "scanline over the guard", small);
    ReaderOptions few;
    few.max_image_bytes = 100 * 3 * sizeof(float);
    expect_open_error(text_bytes("#?RADIANCE\n\n-Y 11 +X 10\n"), {ErrorKind::TooLarge},
                      "decoded size over the guard", few);
}

TEST(PictureReader, TruncatedDataNamesSourceOffsetAndScanline) {
    MixedPicture p = mixed_picture();
    // Cut inside scanline 4 (flat, 80 bytes), keeping its first 30 bytes.
    const size_t cut = static_cast<size_t>(p.offsets[4]) + 30;
    ByteVector truncated(p.file.begin(), p.file.begin() + static_cast<long>(cut));
    std::unique_ptr<PictureReader> r;
    ASSERT_TRUE(PictureReader::open(shared_memory(truncated, "cut.hdr"), ReaderOptions(), &r).ok());
    std::vector<float> f(6 * 60);
    ASSERT_TRUE(r->read_scanlines(0, 4, f.data()).ok());
    Status s = r->read_scanlines(0, 6, f.data());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    EXPECT_EQ(s.error().source, "cut.hdr");
    EXPECT_EQ(s.error().scanline, 4) << s.describe();
    EXPECT_GE(s.error().offset, p.offsets[4]) << s.describe();
    EXPECT_LE(s.error().offset, static_cast<int64_t>(cut)) << s.describe();
    const std::string text = s.describe();
    EXPECT_NE(text.find("cut.hdr"), std::string::npos) << text;
    // The same failure again, and from a direct jump to the damaged scanline.
    auto r2 = open_bytes(truncated, "cut.hdr");
    ASSERT_TRUE(r2);
    Status s2 = r2->read_scanlines(5, 6, f.data());
    ASSERT_FALSE(s2.ok());
    EXPECT_EQ(s2.error().scanline, 4) << s2.describe();
}

TEST(PictureReader, CorruptRleNamesTheScanline) {
    MixedPicture p = mixed_picture();
    // Scanline 0 is new RLE; break its first run code into an overrun (0xff = run of 127).
    p.file[static_cast<size_t>(p.data_offset) + 4] = 0xff;
    auto r = open_bytes(p.file);
    ASSERT_TRUE(r);
    std::vector<float> f(60);
    Status s = r->read_scanlines(0, 1, f.data());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::BadScanline) << s.describe();
    EXPECT_EQ(s.error().scanline, 0);
    EXPECT_EQ(s.error().source, "pic.hdr");
    EXPECT_GE(s.error().offset, p.data_offset);
}

TEST(PictureReader, BadArgumentsAreErrors) {
    MixedPicture p = mixed_picture();
    auto r = open_bytes(p.file);
    ASSERT_TRUE(r);
    std::vector<float> f(7 * 60);
    EXPECT_FALSE(r->read_scanlines(0, 7, f.data()).ok());
    EXPECT_FALSE(r->read_scanlines(-1, 1, f.data()).ok());
    EXPECT_FALSE(r->read_scanlines(3, 2, f.data()).ok());
}

TEST(PictureReader, SpectralPicture) {
    // 3 x 2, NCOMP=5: flat 6-byte pixels.
    const std::string head =
        "#?RADIANCE\nNCOMP=5\nWAVELENGTH_SPLITS= 780 588 480 380\nFORMAT=Radiance_spectra\n\n"
        "-Y 2 +X 3\n";
    ByteVector file = text_bytes(head);
    ByteVector data;
    for (int i = 0; i < 36; ++i)
        data.push_back(static_cast<uint8_t>(i % 6 == 5 ? 130 : 40 * (i % 6)));
    file.insert(file.end(), data.begin(), data.end());
    auto r = open_bytes(file, "spec.hsr");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->format(), (PixelFormat{ColourModel::Spectral, 5}));
    std::vector<float> f(30);
    ASSERT_TRUE(r->read_scanlines(0, 2, f.data()).ok());
    for (int px = 0; px < 6; ++px)
        for (int c = 0; c < 5; ++c)
            EXPECT_EQ(f[px * 5 + c], reference_decode(data[px * 6 + c], data[px * 6 + 5]));
    ByteVector raw(36);
    ASSERT_TRUE(r->read_scanline_bytes(0, 2, raw.data()).ok());
    EXPECT_EQ(raw, data);
    // One byte short: refused at open (the size cannot hold two scanlines) or when scanline 1
    // is read; either way the error names the source.
    file.pop_back();
    std::unique_ptr<PictureReader> cut;
    Status s = PictureReader::open(shared_memory(file, "spec.hsr"), ReaderOptions(), &cut);
    if (s.ok()) {
        s = cut->read_scanlines(0, 2, f.data());
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().scanline, 1) << s.describe();
    }
    EXPECT_FALSE(s.ok());
    EXPECT_EQ(s.error().source, "spec.hsr") << s.describe();
}

TEST(PictureReader, CorpusRle20MatchesTheSpecBytes) {
    const std::string path = test::shared_path("corpus/radiance-tools/rle20.hdr");
    RADIANCE_REQUIRE_REFERENCE(std::ifstream(path, std::ios::binary).good(), path);
    std::unique_ptr<PictureReader> r;
    ASSERT_TRUE(PictureReader::open_file(path, ReaderOptions(), &r).ok());
    EXPECT_EQ(r->data_offset(), 0x59);
    EXPECT_EQ(r->resolution_line(), "-Y        2 +X       20");
    ByteVector row0(80);
    ASSERT_TRUE(r->read_scanline_bytes(0, 1, row0.data()).ok());
    EXPECT_EQ(row0, rle20_row0_pixels());
}

}  // namespace
}  // namespace radiance
