// SPDX-License-Identifier: Apache-2.0
// A source whose reads fail part way (a disk error, a network drop behind an IOProxy): the reader
// reports that failure, with the source's name, wherever in the file it happens and on one thread
// or several; it never passes it off as truncation or as success.
#include <gtest/gtest.h>

#include <cstring>

#include "hostile_util.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance::hostile {
namespace {

std::vector<uint8_t> picture(int width, int height) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "memory");
    Resolution res;
    res.xres = width;
    res.yres = height;
    std::unique_ptr<PictureWriter> w;
    EXPECT_TRUE(
        PictureWriter::open(sink.get(), InfoHeader(), {ColourModel::Rgb, 3}, res, {}, &w).ok());
    std::vector<float> px(static_cast<size_t>(width) * height * 3);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<float>(i % 101) * 0.25f;
    EXPECT_TRUE(w->write_scanlines(height, px.data()).ok());
    EXPECT_TRUE(w->finish().ok());
    return bytes;
}

std::shared_ptr<const ByteSource> failing_after(const std::vector<uint8_t>* bytes, int64_t limit) {
    return callback_source(
        [bytes, limit](int64_t offset, void* dst, size_t n, size_t* got) {
            const int64_t size = static_cast<int64_t>(bytes->size());
            // Fail any read that would deliver a byte at or past `limit`.
            if (std::min(offset + static_cast<int64_t>(n), size) > limit)
                return Status::failure(ErrorKind::Io, "simulated disk error").at_offset(offset);
            const size_t start = static_cast<size_t>(std::min(offset, size));
            *got = std::min(n, bytes->size() - start);
            if (*got) std::memcpy(dst, bytes->data() + start, *got);
            return Status();
        },
        static_cast<int64_t>(bytes->size()), "flaky.hdr");
}

TEST(IoErrors, AFailingReadIsReportedWhereverItHappens) {
    const std::vector<uint8_t> bytes = picture(300, 200);
    const int64_t size = static_cast<int64_t>(bytes.size());
    for (int64_t limit : {int64_t(0), int64_t(5), int64_t(40), size / 3, size / 2, size - 1}) {
        for (int threads : {1, 2}) {
            ReaderOptions options;
            options.threads = threads;
            options.min_pixels_per_thread = 0;  // a small picture, threaded anyway
            const Status s = read_whole(failing_after(&bytes, limit), options);
            ASSERT_FALSE(s.ok()) << "limit " << limit;
            EXPECT_EQ(s.error().kind, ErrorKind::Io) << s.describe();
            EXPECT_EQ(s.error().source, "flaky.hdr") << s.describe();
            EXPECT_NE(s.describe().find("simulated disk error"), std::string::npos) << s.describe();
        }
    }
    ReaderOptions options;
    EXPECT_TRUE(read_whole(failing_after(&bytes, size), options).ok());
}

}  // namespace
}  // namespace radiance::hostile
