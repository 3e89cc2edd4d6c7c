// SPDX-License-Identifier: Apache-2.0
// Truncation at every byte offset: a prefix of a picture either fails with a Truncated error that
// names the source and an offset inside the prefix (and the scanline, once past the resolution
// line), or, only when the prefix still holds every byte the picture uses, reads the same pixels.
// Never a success with missing pixels. Run over memory and windowed (non-contiguous) sources.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "hostile_util.hpp"
#include "radiance/picture_writer.hpp"
#include "test_support.hpp"

namespace radiance::hostile {
namespace {

std::shared_ptr<const ByteSource> windowed(const std::vector<uint8_t>* bytes, size_t size,
                                           const std::string& name) {
    return callback_source(
        [bytes, size](int64_t offset, void* dst, size_t n, size_t* got) {
            const size_t start = std::min(size, static_cast<size_t>(offset));
            *got = std::min(n, size - start);
            if (*got) std::memcpy(dst, bytes->data() + start, *got);
            return Status();
        },
        static_cast<int64_t>(size), name);
}

void check_every_prefix(const std::vector<uint8_t>& full, const std::string& name) {
    ASSERT_FALSE(full.empty());
    std::vector<float> whole;
    ASSERT_TRUE(read_whole(full, name, {}, &whole).ok());
    std::unique_ptr<PictureReader> r;
    ASSERT_TRUE(PictureReader::open(memory_source(full.data(), full.size(), name), {}, &r).ok());
    int64_t used = 0;
    ASSERT_TRUE(r->end_offset(&used).ok());

    for (size_t n = 0; n < full.size(); ++n) {
        SCOPED_TRACE(name + " cut to " + std::to_string(n) + " bytes");
        for (bool contiguous : {true, false}) {
            std::shared_ptr<const ByteSource> source =
                contiguous ? std::shared_ptr<const ByteSource>(memory_source(full.data(), n, name))
                           : windowed(&full, n, name);
            std::unique_ptr<PictureReader> cut;
            Status s = PictureReader::open(source, {}, &cut);
            const bool opened = s.ok();
            std::vector<float> px;
            if (opened) {
                px.resize(whole.size());
                s = cut->read_scanlines(0, cut->scanline_count(), px.data());
            }
            if (static_cast<int64_t>(n) >= used) {  // only bytes after the picture are gone
                ASSERT_TRUE(s.ok()) << s.describe();
                EXPECT_EQ(px, whole);
                continue;
            }
            ASSERT_FALSE(s.ok()) << "a prefix missing picture bytes read as complete";
            // Truncated, or TooLarge when open sees that the scanlines cannot fit in what is left.
            EXPECT_TRUE(s.error().kind == ErrorKind::Truncated ||
                        (!opened && s.error().kind == ErrorKind::TooLarge))
                << s.describe();
            expect_located(s, name, static_cast<int64_t>(n));
            if (opened) {
                EXPECT_GE(s.error().scanline, 0) << s.describe();
            }
        }
    }
}

TEST(Truncation, CorpusPictures) {
    const char* files[] = {"radiance-tools/rle20.hdr",     "radiance-tools/oldrle.hdr",
                           "radiance-tools/spectral6.hdr", "radiance-tools/flat20.hdr",
                           "radiance-tools/xyze20.hdr",    "radiance-tools/spectral12.hsr",
                           "radiance-tools/edge/crlf.hdr", "radiance-tools/render.hdr"};
    for (const char* f : files) {
        const std::string path = corpus_file(f);
        RADIANCE_REQUIRE_REFERENCE(!path.empty(), test::shared_path(std::string("corpus/") + f));
        check_every_prefix(file_bytes(path), f);
    }
}

// A picture made here: RLE scanlines with runs and literals, and a spectral one (flat).
std::vector<uint8_t> generated(PixelFormat format, int width, int height) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "generated");
    Resolution res;
    res.xres = width;
    res.yres = height;
    InfoHeader header;
    header.add_exposure(0.5);
    std::unique_ptr<PictureWriter> w;
    EXPECT_TRUE(PictureWriter::open(sink.get(), header, format, res, {}, &w).ok());
    std::vector<float> px(static_cast<size_t>(width) * height * format.channels);
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = (i / 7 % 3 == 0) ? 1.0f : static_cast<float>(i % 97) / 13.0f;
    EXPECT_TRUE(w->write_scanlines(height, px.data()).ok());
    EXPECT_TRUE(w->finish().ok());
    return bytes;
}

TEST(Truncation, GeneratedPictures) {
    check_every_prefix(generated({ColourModel::Rgb, 3}, 40, 12), "generated-rle.hdr");
    check_every_prefix(generated({ColourModel::Spectral, 5}, 6, 5), "generated-spectral.hsr");
}

}  // namespace
}  // namespace radiance::hostile
