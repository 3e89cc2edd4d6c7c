// SPDX-License-Identifier: Apache-2.0
// Writer faults: a sink that takes fewer bytes than offered (a full disk seen through a callback),
// /dev/full, and a pipe whose reader has gone. The write fails loudly, the failure is sticky, and
// nothing partial is reported as a finished picture.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "radiance/picture_writer.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

struct Picture {
    PixelFormat format{ColourModel::Rgb, 3};
    Resolution res;
    std::vector<float> pixels;
    Picture(int width, int height) {
        res.xres = width;
        res.yres = height;
        pixels.resize(static_cast<size_t>(width) * height * 3);
        for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<float>(i % 251) / 7.0f;
    }
};

// Write the picture in pieces of 8 scanlines; returns the first failure (or finish()'s result).
// Checks on the way that a failure is sticky: every later call fails with the same message.
Status write_picture(ByteSink* sink, const Picture& p) {
    std::unique_ptr<PictureWriter> w;
    RADIANCE_TRY(PictureWriter::open(sink, InfoHeader(), p.format, p.res, {}, &w));
    const int lines = p.res.scanline_count();
    const size_t line_floats = static_cast<size_t>(p.res.scanline_length()) * 3;
    Status first;
    for (int y = 0; y < lines; y += 8) {
        const int n = std::min(8, lines - y);
        Status s = w->write_scanlines(n, p.pixels.data() + line_floats * y);
        if (!first.ok()) {
            EXPECT_FALSE(s.ok());
            EXPECT_EQ(s.describe(), first.describe());
        } else if (!s.ok()) {
            first = s;
        }
    }
    Status f = w->finish();
    if (!first.ok()) {
        EXPECT_FALSE(f.ok()) << "finish() succeeded after a failed write";
        return first;
    }
    if (!f.ok()) {
        EXPECT_FALSE(w->finish().ok()) << "a failed finish() succeeded the second time";
    }
    return f;
}

size_t full_size(const Picture& p) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "memory");
    EXPECT_TRUE(write_picture(sink.get(), p).ok());
    return bytes.size();
}

TEST(WriterFaults, ASinkThatStopsTakingBytesFailsTheWrite) {
    // Small (one buffer) and large (several buffers): the fault surfaces in finish() or in
    // write_scanlines() respectively, but always somewhere.
    for (const Picture& p : {Picture(64, 40), Picture(40000, 40)}) {
        const size_t total = full_size(p);
        for (size_t budget : {size_t(0), size_t(1), size_t(60), total / 2, total - 1, total}) {
            size_t taken_so_far = 0;
            auto sink = callback_sink(
                [&](const void*, size_t n) {
                    const size_t take = std::min(n, budget - std::min(budget, taken_so_far));
                    taken_so_far += take;
                    return take;
                },
                "short-sink");
            const Status s = write_picture(sink.get(), p);
            if (budget >= total) {
                EXPECT_TRUE(s.ok()) << s.describe();
                continue;
            }
            ASSERT_FALSE(s.ok()) << "budget " << budget << " of " << total << " reported success";
            EXPECT_EQ(s.error().kind, ErrorKind::Io);
            EXPECT_EQ(s.error().source, "short-sink");
        }
    }
}

TEST(WriterFaults, ASinkThatClaimsMoreThanItWasGivenIsAnError) {
    auto sink = callback_sink([](const void*, size_t n) { return n + 1; }, "liar");
    EXPECT_FALSE(write_picture(sink.get(), Picture(20, 3)).ok());
}

TEST(WriterFaults, DevFullFailsWithTheSystemsReason) {
    RADIANCE_REQUIRE_REFERENCE(access("/dev/full", W_OK) == 0, "a writable /dev/full");
    std::unique_ptr<ByteSink> sink;
    ASSERT_TRUE(open_file_sink("/dev/full", &sink).ok());
    const Status s = write_picture(sink.get(), Picture(64, 40));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().source, "/dev/full");
    EXPECT_NE(s.describe().find(std::strerror(ENOSPC)), std::string::npos) << s.describe();
}

TEST(WriterFaults, APipeWithoutAReaderFailsWithEPIPE) {
    // The library cannot choose the process's signal policy; with SIGPIPE ignored (what a program
    // that wants to report the error does), the write must fail with EPIPE rather than succeed.
    struct sigaction ignore {
    }, old{};
    ignore.sa_handler = SIG_IGN;
    ASSERT_EQ(sigaction(SIGPIPE, &ignore, &old), 0);
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    close(fds[0]);
    auto sink = fd_sink(fds[1], "pipe");
    const Status s = write_picture(sink.get(), Picture(64, 40));
    close(fds[1]);
    sigaction(SIGPIPE, &old, nullptr);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().source, "pipe");
    EXPECT_NE(s.describe().find(std::strerror(EPIPE)), std::string::npos) << s.describe();
}

TEST(WriterFaults, AnUnfinishedPictureIsNotComplete) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "memory");
    Picture p(20, 10);
    std::unique_ptr<PictureWriter> w;
    ASSERT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), p.format, p.res, {}, &w).ok());
    ASSERT_TRUE(w->write_scanlines(9, p.pixels.data()).ok());
    const Status s = w->finish();
    EXPECT_EQ(s.error().kind, ErrorKind::InvalidArgument);
    EXPECT_NE(s.describe().find("9 of 10"), std::string::npos) << s.describe();
    EXPECT_FALSE(w->write_scanlines(2, p.pixels.data()).ok());  // one too many
}

}  // namespace
}  // namespace radiance
