// SPDX-License-Identifier: Apache-2.0
// The plugin inside a host's process: a file truncated, rewritten or replaced under an open
// ImageInput or an ImageCache gives an error naming the file (or the pixels it held), never a
// signal; and however many inputs and outputs are open and used, the plugin adds no thread to
// the process beyond OIIO's own pool, which OIIO's "threads" attribute sizes.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/thread.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "radiance_oiio/register_format.hpp"
#include "thread_count.hpp"

namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// Declared before any test touches OIIO, as a program would in main().
const bool registered = (radiance_oiio::register_format(), true);

constexpr int kWidth = 1024, kHeight = 512;  // enough pixels for two threads a read

// Pixels with runs and noise; `seed` makes another picture.
std::vector<float> pixels_of(uint32_t seed, int width = kWidth, int height = kHeight) {
    std::vector<float> px(size_t(width) * size_t(height) * 3);
    uint32_t state = seed;
    for (size_t i = 0; i < px.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        px[i] = (i / 48) % 2 ? float(seed) : float(state >> 8) / float(1 << 20);
    }
    return px;
}

class TempDir {
public:
    TempDir() {
        char pattern[] = "/tmp/radiance-host-test-XXXXXX";
        path_ = mkdtemp(pattern);
    }
    ~TempDir() { OIIO::Filesystem::remove_all(path_); }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

// A picture written through the plugin, dated an hour ago so that a change made next gets a
// modification time of its own however coarse the file system's clock.
void write_picture(const std::string& path, uint32_t seed, int height = kHeight) {
    auto out = ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_STREQ(out->format_name(), "radiance");
    const std::vector<float> px = pixels_of(seed, kWidth, height);
    ASSERT_TRUE(out->open(path, ImageSpec(kWidth, height, 3, TypeDesc::FLOAT)) &&
                out->write_image(TypeDesc::FLOAT, px.data()) && out->close())
        << out->geterror();
}

void age(const std::string& path) {
    struct timespec times[2] = {{0, UTIME_OMIT}, {0, 0}};
    times[1].tv_sec = time(nullptr) - 3600;
    ASSERT_EQ(utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

std::vector<float> read_fresh(const std::string& path) {
    auto in = ImageInput::open(path);
    EXPECT_TRUE(in) << OIIO::geterror();
    std::vector<float> px(size_t(kWidth) * kHeight * 3);
    if (in) {
        EXPECT_TRUE(in->read_image(0, 0, 0, 3, TypeDesc::FLOAT, px.data())) << in->geterror();
    }
    return px;
}

enum class Change { TruncatedToHalf, TruncatedToNothing, Rewritten, RewrittenLarger, Replaced };
const Change kChanges[] = {Change::TruncatedToHalf, Change::TruncatedToNothing, Change::Rewritten,
                           Change::RewrittenLarger, Change::Replaced};

const char* name_of(Change c) {
    switch (c) {
        case Change::TruncatedToHalf: return "truncated to half";
        case Change::TruncatedToNothing: return "truncated to nothing";
        case Change::Rewritten: return "rewritten";
        case Change::RewrittenLarger: return "rewritten larger";
        case Change::Replaced: break;
    }
    return "replaced";
}

void apply(Change c, const std::string& path) {
    switch (c) {
        case Change::TruncatedToHalf: {
            struct stat st {};
            ASSERT_EQ(stat(path.c_str(), &st), 0);
            ASSERT_EQ(truncate(path.c_str(), st.st_size / 2), 0);
            return;
        }
        case Change::TruncatedToNothing: ASSERT_EQ(truncate(path.c_str(), 0), 0); return;
        case Change::Rewritten: write_picture(path, 9); return;
        case Change::RewrittenLarger: write_picture(path, 9, 2 * kHeight); return;
        case Change::Replaced: break;
    }
    // Written elsewhere and renamed over it, as careful writers do.
    const std::string other = path + ".tmp.hdr";
    write_picture(other, 9);
    ASSERT_EQ(std::rename(other.c_str(), path.c_str()), 0);
}

// Through ImageInput, on one and two threads, the change made before any pixel is read or
// between two reads: each later read gives the old pixels or fails naming the file.
TEST(HostSafety, FileChangedUnderAnOpenInput) {
    TempDir dir;
    const std::string path = dir.file("picture.hdr");
    for (Change change : kChanges)
        for (int threads : {1, 2})
            for (bool read_first : {false, true}) {
                SCOPED_TRACE(std::string(name_of(change)) + ", " + std::to_string(threads) +
                             " threads, read first: " + std::to_string(read_first));
                write_picture(path, 1);
                age(path);
                const std::vector<float> old = read_fresh(path);
                auto in = ImageInput::create(path);
                ASSERT_TRUE(in);
                in->threads(threads);
                ImageSpec spec;
                ASSERT_TRUE(in->open(path, spec)) << in->geterror();
                const size_t row = size_t(kWidth) * 3;
                std::vector<float> px(row * kHeight, -1.0f);
                if (read_first) {
                    ASSERT_TRUE(in->read_scanlines(0, 0, 0, kHeight / 2, 0, 0, 3, TypeDesc::FLOAT,
                                                   px.data()))
                        << in->geterror();
                }
                apply(change, path);
                for (auto [begin, end] : {std::pair{kHeight / 2, kHeight}, std::pair{0, kHeight}}) {
                    std::fill(px.begin(), px.end(), -1.0f);
                    if (in->read_scanlines(0, 0, begin, end, 0, 0, 3, TypeDesc::FLOAT, px.data())) {
                        EXPECT_TRUE(std::equal(px.begin(),
                                               px.begin() + ptrdiff_t(row) * (end - begin),
                                               old.begin() + ptrdiff_t(row) * begin))
                            << "rows " << begin << ".." << end << " are not the old pixels";
                    } else {
                        const std::string error = in->geterror();
                        EXPECT_NE(error.find(path), std::string::npos) << error;
                        EXPECT_NE(error.find("scanline"), std::string::npos) << error;
                    }
                }
                if (change == Change::Replaced) {
                    // The input holds the file it opened: nothing is missing.
                    EXPECT_TRUE(in->read_image(0, 0, 0, 3, TypeDesc::FLOAT, px.data()))
                        << in->geterror();
                    EXPECT_EQ(px, old);
                }
                in->close();
            }
}

// The first kHeight rows of what the file holds now, read by a new input; empty when that fails.
std::vector<float> current_rows(const std::string& path) {
    auto in = ImageInput::open(path);
    std::vector<float> px(size_t(kWidth) * kHeight * 3);
    if (!in || in->spec().width != kWidth || in->spec().height < kHeight ||
        !in->read_scanlines(0, 0, 0, kHeight, 0, 0, 3, TypeDesc::FLOAT, px.data()))
        return {};
    return px;
}

// Through an ImageCache that has the file open (it keeps files open between reads) and holds
// far less than the picture, so pixels are read again: pixels asked for after the change are
// the old ones or an error; after invalidate(), the cache opens the file again and gives what
// it holds now, or the old pixels, or an error.
TEST(HostSafety, FileChangedUnderAnImageCache) {
    TempDir dir;
    const std::string path = dir.file("cached.hdr");
    for (Change change : kChanges) {
        SCOPED_TRACE(name_of(change));
        write_picture(path, 1);
        age(path);
        const std::vector<float> old = read_fresh(path);
        auto cache = OIIO::ImageCache::create(false);  // a shared_ptr from OIIO 3.0
        cache->attribute("max_memory_MB", 1.0f);
        cache->attribute("autotile", 64);
        const OIIO::ustring name(path);
        std::vector<float> px(old.size());
        ASSERT_TRUE(cache->get_pixels(name, 0, 0, 0, kWidth, 0, kHeight / 2, 0, 1, TypeDesc::FLOAT,
                                      px.data()))
            << cache->geterror();
        apply(change, path);
        const std::vector<float> now = current_rows(path);
        for (bool invalidated : {false, true}) {
            SCOPED_TRACE(invalidated ? "invalidated" : "as cached");
            if (invalidated) cache->invalidate(name);
            std::fill(px.begin(), px.end(), -1.0f);
            if (cache->get_pixels(name, 0, 0, 0, kWidth, 0, kHeight, 0, 1, TypeDesc::FLOAT,
                                  px.data())) {
                EXPECT_TRUE(px == old || (invalidated && !now.empty() && px == now));
            } else {
                EXPECT_NE(cache->geterror().find(path), std::string::npos) << cache->geterror();
            }
        }
        OIIO::ImageCache::destroy(cache);
    }
}

// ---- threads ----

using radiance::test::thread_count;

// 64 open inputs, each read whole, and 16 open outputs, each half written, at OIIO "threads"
// 1, 2 and 8: the process has no more threads than it started with plus OIIO's pool at that
// size (threads - 1 workers), however many files are open.
TEST(HostSafety, ThreadsStayThoseOfOiiosPool) {
    const int start = thread_count();
    ASSERT_GT(start, 0) << "no /proc/self/task here";
    TempDir dir;
    const std::string path = dir.file("threads.hdr");
    write_picture(path, 1);
    const std::vector<float> old = read_fresh(path);
    for (int threads : {1, 2, 8}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        OIIO::attribute("threads", threads);
        EXPECT_EQ(OIIO::default_thread_pool()->size(), threads - 1);
        const int bound = start + threads - 1;
        // A pool that shrinks lets the threads it drops end in their own time.
        ASSERT_LE(radiance::test::thread_count_settled(bound), bound);
        std::vector<std::unique_ptr<ImageInput>> inputs;
        std::vector<float> px(old.size());
        for (int i = 0; i < 64; ++i) {
            inputs.push_back(ImageInput::open(path));
            ASSERT_TRUE(inputs.back()) << OIIO::geterror();
            ASSERT_TRUE(inputs.back()->read_image(0, 0, 0, 3, TypeDesc::FLOAT, px.data()));
            EXPECT_EQ(px, old);
        }
        std::vector<std::unique_ptr<ImageOutput>> outputs;
        for (int i = 0; i < 16; ++i) {
            const std::string out = dir.file("out" + std::to_string(i) + ".hdr");
            outputs.push_back(ImageOutput::create(out));
            ASSERT_TRUE(outputs.back());
            ASSERT_TRUE(outputs.back()->open(out, ImageSpec(kWidth, kHeight, 3, TypeDesc::FLOAT)));
            ASSERT_TRUE(
                outputs.back()->write_scanlines(0, kHeight / 2, 0, TypeDesc::FLOAT, old.data()));
        }
        EXPECT_LE(thread_count(), bound) << "with 64 inputs and 16 outputs open";
        for (auto& out : outputs) {
            ASSERT_TRUE(out->write_scanlines(kHeight / 2, kHeight, 0, TypeDesc::FLOAT,
                                             old.data() + old.size() / 2));
            ASSERT_TRUE(out->close()) << out->geterror();
        }
        outputs.clear();
        inputs.clear();
        EXPECT_LE(thread_count(), bound) << "all closed";
        EXPECT_EQ(read_fresh(dir.file("out0.hdr")), old);
    }
}

}  // namespace
