// SPDX-License-Identifier: Apache-2.0
// Multi-threaded reading and writing give the bytes and floats of single-threaded work, and one
// reader serves several threads at once (picture_reader.hpp promises both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <thread>

#include <unistd.h>

#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"
#include "rgbe_reference.hpp"
#include "scanline_bytes.hpp"

namespace radiance {
namespace {

using namespace radiance::test;

constexpr int kWidth = 300, kHeight = 257;

struct BigPicture {
    ByteVector file;
    ByteVector pixels;  // all scanlines' pixel bytes
};

struct Shape {
    // Every fifth row a flat record instead of new RLE (a flat row of a 300-wide picture is
    // legal: readers choose per scanline).
    bool flat_rows = true;
    // Every seventh row's red literal holds the 4 bytes that start a record (2, 2, 1, 44).
    bool record_starts_inside = false;
    // Row 10 flat and row 240's red literal holding a whole valid record: the count of record
    // starts is right, but the rows between are one off.
    bool hidden_record = false;
};

// Rows with runs and noise, in the given shape.
BigPicture big_picture(Shape shape = {}) {
    std::mt19937 rng(99);
    BigPicture p;
    const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 257 +X 300\n";
    p.file.assign(head.begin(), head.end());
    for (int s = 0; s < kHeight; ++s) {
        ByteVector row;
        for (int i = 0; i < kWidth; ++i) {
            if (i > 0 && rng() % 4 == 0) {
                row.insert(row.end(), row.end() - 4, row.end());
                continue;
            }
            row.insert(row.end(),
                       {static_cast<uint8_t>(128 + rng() % 128), static_cast<uint8_t>(rng()),
                        static_cast<uint8_t>(rng() % 8), static_cast<uint8_t>(100 + rng() % 50)});
        }
        if (shape.hidden_record && s == 240) {
            const uint8_t record[] = {2,   2,  1,   44, 255, 10, 255, 11, 174, 12,
                                      255, 13, 255, 14, 174, 15, 255, 16, 255, 17,
                                      174, 18, 255, 19, 255, 20, 174, 21};
            for (size_t i = 0; i < sizeof record; ++i) row[(40 + i) * 4] = record[i];
        }
        if (shape.record_starts_inside && s % 7 == 2) {
            const uint8_t red[] = {2, 2, 1, 44};
            for (int i = 0; i < 4; ++i) row[static_cast<size_t>(40 + i) * 4] = red[i];
            row[39 * 4] = 77;  // no run into them
            row[44 * 4] = 78;
        }
        ByteVector rec;
        if ((shape.flat_rows && s % 5 == 3) || (shape.hidden_record && s == 10)) rec = row;
        else encode_scanline4(row.data(), kWidth, kDefaultMinRleLength, &rec);
        p.file.insert(p.file.end(), rec.begin(), rec.end());
        p.pixels.insert(p.pixels.end(), row.begin(), row.end());
    }
    return p;
}

std::vector<float> expected_floats(const ByteVector& px, int begin, int end) {
    std::vector<float> out;
    const size_t first = static_cast<size_t>(begin) * kWidth * 4;
    const size_t last = static_cast<size_t>(end) * kWidth * 4;
    for (size_t i = first; i < last; i += 4)
        for (int c = 0; c < 3; ++c) out.push_back(reference_decode(px[i + c], px[i + 3]));
    return out;
}

// Where a reader's bytes come from: memory the decoders walk in place, or a source they must
// copy from (a caller's read function, a file), which the threaded reads handle differently.
enum class Source { Memory, Callback, File };
constexpr Source kSources[] = {Source::Memory, Source::Callback, Source::File};

const char* source_name(Source kind) {
    switch (kind) {
        case Source::Memory: return "memory";
        case Source::Callback: return "callback";
        case Source::File: break;
    }
    return "file";
}

std::shared_ptr<const ByteSource> source_of(const ByteVector& file, Source kind) {
    if (kind == Source::Memory) return memory_source(file.data(), file.size(), "big");
    if (kind == Source::Callback)
        return callback_source(
            [&file](int64_t offset, void* dst, size_t n, size_t* got) {
                const size_t start = std::min(file.size(), static_cast<size_t>(offset));
                *got = std::min(n, file.size() - start);
                if (*got) std::memcpy(dst, file.data() + start, *got);
                return Status();
            },
            static_cast<int64_t>(file.size()), "big");
    char path[] = "/tmp/radiance_threads_XXXXXX";
    const int fd = mkstemp(path);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(write(fd, file.data(), file.size()), static_cast<ssize_t>(file.size()));
    close(fd);
    std::unique_ptr<ByteSource> src;
    EXPECT_TRUE(open_file_source(path, &src).ok());
    unlink(path);  // the open descriptor keeps it readable
    return src;
}

std::unique_ptr<PictureReader> open_with_threads(const ByteVector& file, int threads,
                                                 Source kind = Source::Memory) {
    ReaderOptions opt;
    opt.threads = threads;
    opt.min_pixels_per_thread = 0;  // these pictures are small: thread them anyway
    std::unique_ptr<PictureReader> r;
    Status s = PictureReader::open(source_of(file, kind), opt, &r);
    EXPECT_TRUE(s.ok()) << s.describe();
    return r;
}

TEST(PictureThreads, ReaderThreadCountsAgree) {
    const BigPicture p = big_picture();
    for (Source kind : kSources)
        for (int threads : {1, 2, 4, 0}) {
            SCOPED_TRACE(source_name(kind));
            auto r = open_with_threads(p.file, threads, kind);
            ASSERT_TRUE(r);
            std::vector<float> all(static_cast<size_t>(kWidth) * kHeight * 3);
            ASSERT_TRUE(r->read_scanlines(0, kHeight, all.data()).ok()) << threads;
            EXPECT_EQ(all, expected_floats(p.pixels, 0, kHeight)) << threads << " threads";
            // A fresh reader whose first request is a large range in the middle.
            auto fresh = open_with_threads(p.file, threads, kind);
            std::vector<float> mid(static_cast<size_t>(kWidth) * 150 * 3);
            ASSERT_TRUE(fresh->read_scanlines(100, 250, mid.data()).ok());
            EXPECT_EQ(mid, expected_floats(p.pixels, 100, 250)) << threads << " threads";
            ByteVector bytes(static_cast<size_t>(kWidth) * kHeight * 4);
            ASSERT_TRUE(fresh->read_scanline_bytes(0, kHeight, bytes.data()).ok());
            EXPECT_EQ(bytes, p.pixels) << threads << " threads";
        }
}

size_t count_of(const ByteVector& file, const ByteVector& what) {
    size_t n = 0;
    auto at = file.begin();
    while ((at = std::search(at, file.end(), what.begin(), what.end())) != file.end()) {
        ++n;
        ++at;
    }
    return n;
}

// Threads may start from the bytes that begin a record (2, 2, length >> 8, length & 255); the
// same bytes inside records must not shift rows or be taken for a start, even when they begin
// a whole valid record and a flat record elsewhere makes the count come out right.
TEST(PictureThreads, RecordStartBytesInsideRecordsChangeNothing) {
    const Shape shapes[] = {{false, false, false}, {false, true, false}, {false, false, true}};
    for (const Shape& shape : shapes) {
        const BigPicture p = big_picture(shape);
        const bool inside = shape.record_starts_inside || shape.hidden_record;
        const size_t starts = count_of(p.file, {2, 2, 1, 44});
        if (shape.record_starts_inside) ASSERT_GE(starts, size_t(kHeight) + 30);
        else ASSERT_EQ(starts, size_t(kHeight));  // the hidden record's start replaces row 10's
        for (Source kind : kSources)
            for (int threads : {2, 3, 4}) {
                for (int begin : {0, 1, 120}) {
                    SCOPED_TRACE(source_name(kind));
                    auto r = open_with_threads(p.file, threads, kind);
                    ASSERT_TRUE(r);
                    std::vector<float> f(static_cast<size_t>(kWidth) * (kHeight - begin) * 3);
                    ASSERT_TRUE(r->read_scanlines(begin, kHeight, f.data()).ok()) << threads;
                    EXPECT_EQ(f, expected_floats(p.pixels, begin, kHeight))
                        << threads << " threads from " << begin << (inside ? ", look-alikes" : "");
                    // What the read learnt about where scanlines start serves the next one.
                    std::vector<float> g(static_cast<size_t>(kWidth) * 10 * 3);
                    ASSERT_TRUE(r->read_scanlines(200, 210, g.data()).ok());
                    EXPECT_EQ(g, expected_floats(p.pixels, 200, 210));
                }
            }
    }
}

TEST(PictureThreads, OneReaderManyCallers) {
    const BigPicture p = big_picture();
    auto r = open_with_threads(p.file, 1);
    ASSERT_TRUE(r);
    std::vector<std::thread> callers;
    std::vector<int> failures(6, 0);
    for (int t = 0; t < 6; ++t) {
        callers.emplace_back([&, t] {
            std::mt19937 rng(static_cast<unsigned>(t));
            for (int k = 0; k < 40; ++k) {
                int a = static_cast<int>(rng() % kHeight), b = static_cast<int>(rng() % kHeight);
                if (a > b) std::swap(a, b);
                std::vector<float> f(static_cast<size_t>(b + 1 - a) * kWidth * 3);
                if (!r->read_scanlines(a, b + 1, f.data()).ok() ||
                    f != expected_floats(p.pixels, a, b + 1))
                    ++failures[t];
            }
        });
    }
    for (auto& c : callers) c.join();
    for (int t = 0; t < 6; ++t) EXPECT_EQ(failures[t], 0) << "caller " << t;
}

TEST(PictureThreads, DamageIsReportedAtTheFirstBadScanlineWhateverTheThreadCount) {
    for (bool flat_rows : {true, false}) {
        BigPicture p = big_picture({flat_rows});
        // Find scanline 100's record (an RLE one: 100 % 5 != 3) by skipping the ones before it.
        auto src = memory_source(p.file.data(), p.file.size(), "big");
        const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 257 +X 300\n";
        ByteCursor cursor(*src, static_cast<int64_t>(head.size()));
        for (int s = 0; s < 100; ++s) ASSERT_TRUE(skip_scanline4(cursor, kWidth).ok());
        const size_t bad = static_cast<size_t>(cursor.offset());
        ASSERT_EQ(p.file[bad], 2);
        // The red stream's first codes become three runs of 127: 381 > 300 pixels, an overrun.
        p.file[bad + 4] = p.file[bad + 6] = p.file[bad + 8] = 0xff;
        p.file.resize(p.file.size() - 1000);  // and the end is cut off
        std::string reference;
        for (int threads : {1, 2, 4}) {
            auto r = open_with_threads(p.file, threads);
            ASSERT_TRUE(r);
            std::vector<float> f(static_cast<size_t>(kWidth) * kHeight * 3);
            Status s = r->read_scanlines(0, kHeight, f.data());
            ASSERT_FALSE(s.ok()) << threads;
            EXPECT_EQ(s.error().scanline, 100) << threads << ": " << s.describe();
            EXPECT_EQ(s.error().kind, ErrorKind::BadScanline) << s.describe();
            if (threads == 1) reference = s.describe();
            else EXPECT_EQ(s.describe(), reference);
            // The scanlines before the damage still read.
            ASSERT_TRUE(r->read_scanlines(0, 100, f.data()).ok()) << threads;
            EXPECT_EQ(std::vector<float>(f.begin(), f.begin() + 100 * kWidth * 3),
                      expected_floats(p.pixels, 0, 100));
        }
    }
}

TEST(PictureThreads, CallbackSourceLargerThanTheCursorWindow) {
    // Eight copies of the picture (~2 MB) behind a positional callback, so cursors must
    // refill their window mid-scanline; frames are read at their offsets, in a scrambled order.
    const BigPicture p = big_picture();
    ByteVector file;
    for (int k = 0; k < 8; ++k) file.insert(file.end(), p.file.begin(), p.file.end());
    std::shared_ptr<const ByteSource> src(callback_source(
        [&file](int64_t off, void* dst, size_t n, size_t* got) {
            const size_t avail = off >= static_cast<int64_t>(file.size())
                                     ? 0
                                     : file.size() - static_cast<size_t>(off);
            *got = std::min(n, avail);
            std::memcpy(dst, file.data() + off, *got);
            return Status();
        },
        static_cast<int64_t>(file.size()), "callback"));
    for (int threads : {1, 3}) {
        ReaderOptions opt;
        opt.threads = threads;
        opt.min_pixels_per_thread = 0;
        int64_t offset = 0;
        for (int frame = 0; frame < 8; ++frame) {
            std::unique_ptr<PictureReader> r;
            ASSERT_TRUE(PictureReader::open(src, opt, &r, offset).ok());
            for (auto [a, b] : {std::pair<int, int>{200, 257}, {0, 13}, {13, 200}, {100, 101}}) {
                std::vector<float> f(static_cast<size_t>(b - a) * kWidth * 3);
                ASSERT_TRUE(r->read_scanlines(a, b, f.data()).ok()) << frame << " " << a;
                EXPECT_EQ(f, expected_floats(p.pixels, a, b)) << "frame " << frame << " " << a;
            }
            ASSERT_TRUE(r->end_offset(&offset).ok());
        }
        EXPECT_EQ(offset, static_cast<int64_t>(file.size()));
    }
}

TEST(PictureThreads, WriterBytesDoNotDependOnThreads) {
    std::mt19937 rng(3);
    std::vector<float> pixels(static_cast<size_t>(kWidth) * kHeight * 3);
    for (size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = (i / 3) % 7 == 0 ? 0.25f
                                     : std::ldexp(static_cast<float>(rng() % 1000) / 1000.0f,
                                                  static_cast<int>(rng() % 20) - 10);
    ByteVector reference;
    for (int threads : {1, 2, 4, 0}) {
        ByteVector out;
        auto sink = memory_sink(&out, "mem");
        WriterOptions opt;
        opt.threads = threads;
        std::unique_ptr<PictureWriter> w;
        ASSERT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                        Resolution{kStandardOrientation, kWidth, kHeight}, opt, &w)
                        .ok());
        // One call with many scanlines, then the rest in small pieces.
        ASSERT_TRUE(w->write_scanlines(200, pixels.data()).ok());
        for (int s = 200; s < kHeight; s += 19) {
            const int n = std::min(19, kHeight - s);
            ASSERT_TRUE(
                w->write_scanlines(n, pixels.data() + static_cast<size_t>(s) * kWidth * 3).ok());
        }
        ASSERT_TRUE(w->finish().ok());
        if (threads == 1) reference = out;
        else EXPECT_EQ(out, reference) << threads << " threads";
    }
    // And the written picture reads back to the encoder reference's values.
    auto r = open_with_threads(reference, 2);
    ASSERT_TRUE(r);
    ByteVector bytes(static_cast<size_t>(kWidth) * kHeight * 4);
    ASSERT_TRUE(r->read_scanline_bytes(0, kHeight, bytes.data()).ok());
    for (size_t i = 0; i < static_cast<size_t>(kWidth) * kHeight; ++i) {
        uint8_t want[4];
        reference_encode(&pixels[3 * i], 3, want);
        ASSERT_EQ(ByteVector(bytes.begin() + 4 * i, bytes.begin() + 4 * i + 4),
                  ByteVector(want, want + 4))
            << i;
    }
}

}  // namespace
}  // namespace radiance
