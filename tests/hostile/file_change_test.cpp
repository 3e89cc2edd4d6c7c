// SPDX-License-Identifier: Apache-2.0
// A picture file that changes under an open reader: truncated, rewritten in place (a renderer
// writing its output again) or replaced by another file under its name. Reading must then fail
// with an error naming the file and a scanline, or give the pixels the file held at open; never
// a signal (a memory map of a file that shrinks kills the reader with SIGBUS on its next access),
// never other pixels. One and two threads (whose reads take other paths), RLE, flat and
// spectral pictures.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "hostile_util.hpp"
#include "radiance/picture_writer.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance::hostile {
namespace {

struct Kind {
    const char* name;
    PixelFormat format;
    int width, height;
    int min_rle_length;
};

const Kind kKinds[] = {
    {"rle", PixelFormat{}, 600, 400, kDefaultMinRleLength},
    {"flat", PixelFormat{}, 600, 400, 601},  // longer than the scanlines: all flat
    {"spectral", PixelFormat{ColourModel::Spectral, 6}, 200, 100, kDefaultMinRleLength},
};

// Pixels with runs and noise; `seed` makes another picture of the same kind.
std::vector<float> pixels_of(const Kind& kind, uint32_t seed) {
    std::vector<float> px(size_t(kind.width) * kind.height * size_t(kind.format.channels));
    uint32_t state = seed;
    for (size_t i = 0; i < px.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        const size_t pixel = i / size_t(kind.format.channels);
        px[i] = (pixel / 16) % 2 ? float(seed % 7 + 1) : float(state >> 8) / float(1 << 20);
    }
    return px;
}

std::vector<uint8_t> picture_bytes(const Kind& kind, const std::vector<float>& px) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "mem");
    WriterOptions options;
    options.min_rle_length = kind.min_rle_length;
    std::unique_ptr<PictureWriter> w;
    EXPECT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), kind.format,
                                    Resolution{kStandardOrientation, kind.width, kind.height},
                                    options, &w)
                    .ok());
    EXPECT_TRUE(w->write_scanlines(kind.height, px.data()).ok());
    EXPECT_TRUE(w->finish().ok());
    return bytes;
}

void write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0) << path;
    ASSERT_EQ(write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    close(fd);
}

// A file as written some time ago: the change that follows gets a modification time of its own
// however coarse the file system's clock.
void age(const std::string& path) {
    struct timespec times[2] = {{0, UTIME_OMIT}, {0, 0}};
    times[1].tv_sec = time(nullptr) - 3600;
    ASSERT_EQ(utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

class FileChange : public ::testing::Test {
protected:
    void SetUp() override {
        char dir[] = "/tmp/radiance_change_XXXXXX";
        ASSERT_NE(mkdtemp(dir), nullptr);
        dir_ = dir;
        path_ = dir_ + "/picture.hdr";
    }
    void TearDown() override {
        std::remove(path_.c_str());
        std::remove((path_ + ".new").c_str());
        rmdir(dir_.c_str());
    }

    // The picture of `kind` written to path_ (aged), and a reader of it with `threads`.
    std::unique_ptr<PictureReader> open_picture(const Kind& kind, int threads,
                                                std::vector<float>* written) {
        const std::vector<uint8_t> bytes = picture_bytes(kind, pixels_of(kind, 1));
        write_file(path_, bytes);
        age(path_);
        // What a reader gives for those bytes, read from memory.
        EXPECT_TRUE(read_whole(bytes, "mem", {}, written).ok());
        ReaderOptions options;
        options.threads = threads;
        options.min_pixels_per_thread = 0;
        std::unique_ptr<PictureReader> r;
        const Status s = PictureReader::open_file(path_, options, &r);
        EXPECT_TRUE(s.ok()) << s.describe();
        return r;
    }

    // Rows [begin, end): ok with their pixels, or a failure that must name the file and a
    // scanline, one of the range or one before it that the reader had to parse to find it.
    Status read_rows(PictureReader& r, int begin, int end, std::vector<float>* out) {
        const size_t row = size_t(r.scanline_length()) * size_t(r.channels());
        out->assign(row * size_t(end - begin), -1.0f);
        Status s = r.read_scanlines(begin, end, out->data());
        if (!s.ok()) {
            EXPECT_EQ(s.error().source, path_) << s.describe();
            EXPECT_GE(s.error().scanline, 0) << s.describe();
            EXPECT_LT(s.error().scanline, end) << s.describe();
            EXPECT_GE(s.error().offset, 0) << s.describe();
            EXPECT_NE(s.describe().find(path_), std::string::npos) << s.describe();
            EXPECT_NE(s.describe().find("scanline"), std::string::npos) << s.describe();
        }
        return s;
    }

    // The pixels of rows [begin, end) of a whole picture's floats.
    static std::vector<float> rows_of(const std::vector<float>& all, const PictureReader& r,
                                      int begin, int end) {
        const size_t row = size_t(r.scanline_length()) * size_t(r.channels());
        return std::vector<float>(all.begin() + ptrdiff_t(row * size_t(begin)),
                                  all.begin() + ptrdiff_t(row * size_t(end)));
    }

    std::string dir_, path_;
};

TEST_F(FileChange, TruncatedAfterOpenIsAnErrorAtAScanline) {
    for (const Kind& kind : kKinds)
        for (int threads : {1, 2})
            for (double kept : {0.0, 0.01, 0.5, 0.999}) {
                SCOPED_TRACE(std::string(kind.name) + ", " + std::to_string(threads) +
                             " threads, kept " + std::to_string(kept));
                std::vector<float> written;
                auto r = open_picture(kind, threads, &written);
                ASSERT_TRUE(r);
                struct stat st {};
                ASSERT_EQ(stat(path_.c_str(), &st), 0);
                ASSERT_EQ(truncate(path_.c_str(), off_t(double(st.st_size) * kept)), 0);
                std::vector<float> got;
                EXPECT_FALSE(read_rows(*r, 0, r->scanline_count(), &got).ok());
                // Later reads fail too, or give the old pixels of bytes read before the change.
                for (auto [begin, end] :
                     {std::pair{0, 1}, std::pair{r->scanline_count() / 2, r->scanline_count()}})
                    if (read_rows(*r, begin, end, &got).ok()) {
                        EXPECT_EQ(got, rows_of(written, *r, begin, end));
                    }
            }
}

TEST_F(FileChange, TruncatedBetweenReads) {
    for (const Kind& kind : kKinds)
        for (int threads : {1, 2}) {
            SCOPED_TRACE(std::string(kind.name) + ", " + std::to_string(threads) + " threads");
            std::vector<float> written, got;
            auto r = open_picture(kind, threads, &written);
            ASSERT_TRUE(r);
            const int half = r->scanline_count() / 2;
            ASSERT_TRUE(read_rows(*r, 0, half, &got).ok());
            EXPECT_EQ(got, rows_of(written, *r, 0, half));
            struct stat st {};
            ASSERT_EQ(stat(path_.c_str(), &st), 0);
            ASSERT_EQ(truncate(path_.c_str(), st.st_size / 2), 0);
            // The second half's bytes may have been read with the first: then it reads as it was.
            for (auto [begin, end] : {std::pair{half, r->scanline_count()}, std::pair{0, half}})
                if (read_rows(*r, begin, end, &got).ok()) {
                    EXPECT_EQ(got, rows_of(written, *r, begin, end));
                }
        }
}

// Rewritten in place with another picture of the same kind (of the same size and layout, so
// every byte is readable) or a smaller or larger one: the old pixels or an error, never the new
// file's bytes read as if they were the old picture's.
TEST_F(FileChange, RewrittenInPlaceGivesTheOldPixelsOrAnError) {
    for (const Kind& kind : kKinds)
        for (int threads : {1, 2})
            for (int height : {kind.height, kind.height / 3, kind.height * 2})
                for (bool read_before : {false, true}) {
                    SCOPED_TRACE(std::string(kind.name) + ", " + std::to_string(threads) +
                                 " threads, rewritten with " + std::to_string(height) +
                                 " rows, read before: " + std::to_string(read_before));
                    std::vector<float> written, got;
                    auto r = open_picture(kind, threads, &written);
                    ASSERT_TRUE(r);
                    const int half = r->scanline_count() / 2;
                    if (read_before) {
                        ASSERT_TRUE(read_rows(*r, 0, half, &got).ok());
                    }
                    Kind other = kind;
                    other.height = height;
                    write_file(path_, picture_bytes(other, pixels_of(other, 2)));
                    for (auto [begin, end] : {std::pair{half, r->scanline_count()},
                                              std::pair{0, r->scanline_count()}}) {
                        if (read_rows(*r, begin, end, &got).ok()) {
                            EXPECT_EQ(got, rows_of(written, *r, begin, end));
                        }
                    }
                }
}

// Replaced by another file under its name, or removed: the reader holds the file it opened.
TEST_F(FileChange, ReplacedOrRemovedReadsAsItWas) {
    for (const Kind& kind : kKinds)
        for (int threads : {1, 2})
            for (bool removed : {false, true}) {
                SCOPED_TRACE(std::string(kind.name) + ", " + std::to_string(threads) +
                             (removed ? " threads, removed" : " threads, replaced"));
                std::vector<float> written, got;
                auto r = open_picture(kind, threads, &written);
                ASSERT_TRUE(r);
                const int half = r->scanline_count() / 2;
                ASSERT_TRUE(read_rows(*r, 0, half, &got).ok());
                if (removed) {
                    ASSERT_EQ(std::remove(path_.c_str()), 0);
                } else {
                    write_file(path_ + ".new", picture_bytes(kind, pixels_of(kind, 3)));
                    ASSERT_EQ(std::rename((path_ + ".new").c_str(), path_.c_str()), 0);
                }
                Status s = read_rows(*r, half, r->scanline_count(), &got);
                ASSERT_TRUE(s.ok()) << s.describe();
                EXPECT_EQ(got, rows_of(written, *r, half, r->scanline_count()));
                s = read_rows(*r, 0, r->scanline_count(), &got);
                ASSERT_TRUE(s.ok()) << s.describe();
                EXPECT_EQ(got, written);
            }
}

}  // namespace
}  // namespace radiance::hostile
