// SPDX-License-Identifier: Apache-2.0
// The threads a process gains from readers and writers: none per open reader or writer, no more
// than the largest `threads` asked for however many are open and used, none at all when the
// caller passes its own executor; and reads and writes that finish, with the right pixels, when
// the executor runs tasks late, at once on the caller, or never (executor.hpp promises all).
#include <gtest/gtest.h>

#include <thread>

#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"
#include "test_executors.hpp"

namespace radiance {
namespace {

using test::DroppingExecutor;
using test::HostPool;
using test::InlineExecutor;
using test::LateExecutor;
using test::thread_count;
using test::thread_count_settled;

constexpr int kWidth = 320, kHeight = 200;

// A picture with runs and noise, written by the library's writer, and its floats as written.
struct Picture {
    std::vector<uint8_t> file;
    std::vector<float> floats;
};

const Picture& picture() {
    static const Picture p = [] {
        Picture q;
        q.floats.resize(size_t(kWidth) * kHeight * 3);
        uint32_t state = 7;
        for (size_t i = 0; i < q.floats.size(); ++i) {
            state = state * 1664525u + 1013904223u;
            // Stretches of 8 equal pixels (runs) between noisy ones.
            const size_t pixel = i / 3;
            q.floats[i] = (pixel / 8) % 3 == 0 ? 0.5f : float(state >> 8) / float(1 << 24) + 0.01f;
        }
        auto sink = memory_sink(&q.file, "threads.hdr");
        std::unique_ptr<PictureWriter> w;
        EXPECT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                        Resolution{kStandardOrientation, kWidth, kHeight}, {}, &w)
                        .ok());
        EXPECT_TRUE(w->write_scanlines(kHeight, q.floats.data()).ok());
        EXPECT_TRUE(w->finish().ok());
        // What a reader must give back: the written floats as RGBE holds them.
        std::vector<float> decoded;
        std::unique_ptr<PictureReader> r;
        EXPECT_TRUE(
            PictureReader::open(memory_source(q.file.data(), q.file.size(), "threads.hdr"), {}, &r)
                .ok());
        decoded.resize(q.floats.size());
        EXPECT_TRUE(r->read_scanlines(0, kHeight, decoded.data()).ok());
        q.floats = decoded;
        return q;
    }();
    return p;
}

ReaderOptions reader_options(int threads, std::shared_ptr<Executor> executor = nullptr) {
    ReaderOptions o;
    o.threads = threads;
    o.min_pixels_per_thread = 0;  // a small picture, threaded anyway
    o.executor = std::move(executor);
    return o;
}

// Open a reader on the picture and read it whole; the reader stays open.
std::unique_ptr<PictureReader> open_and_read(const ReaderOptions& options) {
    const Picture& p = picture();
    std::unique_ptr<PictureReader> r;
    Status s = PictureReader::open(memory_source(p.file.data(), p.file.size(), "threads.hdr"),
                                   options, &r);
    EXPECT_TRUE(s.ok()) << s.describe();
    if (!s.ok()) return nullptr;
    std::vector<float> out(p.floats.size());
    s = r->read_scanlines(0, kHeight, out.data());
    EXPECT_TRUE(s.ok()) << s.describe();
    EXPECT_EQ(out, p.floats);
    return r;
}

// A writer of the picture that has written its first half and stays open.
struct OpenWriter {
    std::vector<uint8_t> bytes;
    std::unique_ptr<ByteSink> sink;
    std::unique_ptr<PictureWriter> writer;
};

std::unique_ptr<OpenWriter> open_and_write_half(int threads,
                                                std::shared_ptr<Executor> executor = nullptr) {
    auto w = std::make_unique<OpenWriter>();
    w->sink = memory_sink(&w->bytes, "out.hdr");
    WriterOptions o;
    o.threads = threads;
    o.executor = std::move(executor);
    EXPECT_TRUE(PictureWriter::open(w->sink.get(), InfoHeader(), PixelFormat{},
                                    Resolution{kStandardOrientation, kWidth, kHeight}, o,
                                    &w->writer)
                    .ok());
    EXPECT_TRUE(w->writer->write_scanlines(kHeight / 2, picture().floats.data()).ok());
    return w;
}

// The rest of the picture: the bytes must be those of the picture written on one thread.
void finish_and_compare(OpenWriter& w) {
    const size_t half = size_t(kWidth) * (kHeight / 2) * 3;
    ASSERT_TRUE(
        w.writer->write_scanlines(kHeight - kHeight / 2, picture().floats.data() + half).ok());
    ASSERT_TRUE(w.writer->finish().ok());
    std::vector<uint8_t> one_thread;
    auto sink = memory_sink(&one_thread, "out.hdr");
    std::unique_ptr<PictureWriter> single;
    ASSERT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                    Resolution{kStandardOrientation, kWidth, kHeight}, {}, &single)
                    .ok());
    ASSERT_TRUE(single->write_scanlines(kHeight, picture().floats.data()).ok());
    ASSERT_TRUE(single->finish().ok());
    EXPECT_EQ(w.bytes, one_thread);
}

// 64 readers and 16 writers, each used with `threads` and kept open.
struct Crowd {
    std::vector<std::unique_ptr<PictureReader>> readers;
    std::vector<std::unique_ptr<OpenWriter>> writers;
};

Crowd crowd(int threads, const std::shared_ptr<Executor>& executor = nullptr) {
    Crowd c;
    for (int i = 0; i < 64; ++i)
        c.readers.push_back(open_and_read(reader_options(threads, executor)));
    for (int i = 0; i < 16; ++i) c.writers.push_back(open_and_write_half(threads, executor));
    return c;
}

TEST(ThreadUse, OpenReadersAndWritersAddNoMoreThanTheLargestThreadCount) {
    picture();
    const int before = thread_count();
    ASSERT_GT(before, 0) << "no /proc/self/task here";
    // The shared pool only grows, so from the fewest threads to the most.
    for (int threads : {1, 2, 8}) {
        Crowd c = crowd(threads);
        EXPECT_LE(thread_count(), before + threads - 1) << threads << " threads";
        for (auto& w : c.writers) finish_and_compare(*w);
        c = Crowd();
        EXPECT_LE(thread_count(), before + threads - 1) << threads << " threads, all closed";
    }
}

// Many callers at once, each with its own readers and writers, share the pool.
TEST(ThreadUse, ManyCallersShareOnePool) {
    picture();
    const int before = thread_count();
    std::vector<std::thread> callers;
    for (int t = 0; t < 8; ++t)
        callers.emplace_back([] {
            for (int k = 0; k < 10; ++k) {
                auto r = open_and_read(reader_options(4));
                auto w = open_and_write_half(4);
                finish_and_compare(*w);
            }
        });
    for (auto& c : callers) c.join();
    EXPECT_LE(thread_count_settled(before + 3), before + 3);
}

TEST(ThreadUse, AHostExecutorGetsTheHelpersAndTheLibraryStartsNoThread) {
    picture();
    auto host = std::make_shared<HostPool>();
    const int before = thread_count();
    {
        Crowd c = crowd(8, host);
        EXPECT_EQ(thread_count(), before);
        for (auto& w : c.writers) finish_and_compare(*w);
    }
    EXPECT_EQ(thread_count(), before);
    EXPECT_GT(host->submitted(), 0) << "the reads and writes asked the host for no help";
}

// Executors that never run a task, run each at once on the caller, or run them all only after
// the read or write has returned: the work is done, by the caller when no helper comes.
TEST(ThreadUse, ReadsAndWritesFinishWhateverTheExecutorDoes) {
    picture();
    const int before = thread_count();
    auto late = std::make_shared<LateExecutor>();
    for (const std::shared_ptr<Executor>& executor :
         {std::shared_ptr<Executor>(std::make_shared<DroppingExecutor>()),
          std::shared_ptr<Executor>(std::make_shared<InlineExecutor>()),
          std::shared_ptr<Executor>(late)}) {
        for (int threads : {2, 4}) {
            auto r = open_and_read(reader_options(threads, executor));
            EXPECT_TRUE(r);
            auto w = open_and_write_half(threads, executor);
            finish_and_compare(*w);
        }
    }
    late->run_all();  // tasks that start after their run has ended find nothing to do
    EXPECT_EQ(thread_count(), before);
}

}  // namespace
}  // namespace radiance
