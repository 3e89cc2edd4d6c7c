// SPDX-License-Identifier: Apache-2.0
// Byte sources and sinks: positional reads that are short only at the end, sinks whose failures
// are sticky and reported, and errors that name the file.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

std::string read_all(const ByteSource& src, int64_t offset, size_t n, size_t* got) {
    std::string buf(n, '\0');
    Status s = src.read_at(offset, &buf[0], n, got);
    EXPECT_TRUE(s.ok()) << s.describe();
    buf.resize(*got);
    return buf;
}

TEST(MemorySource, ReadsAtAnyOffsetAndIsShortOnlyAtTheEnd) {
    const std::string data = "0123456789";
    auto src = memory_source(data.data(), data.size(), "mem");
    EXPECT_EQ(src->name(), "mem");
    EXPECT_EQ(src->size(), 10);
    size_t got = 0;
    EXPECT_EQ(read_all(*src, 3, 4, &got), "3456");
    EXPECT_EQ(read_all(*src, 8, 5, &got), "89");
    EXPECT_EQ(read_all(*src, 10, 5, &got), "");
    EXPECT_EQ(read_all(*src, 0, 10, &got), data);
    ASSERT_NE(src->contiguous(), nullptr);
    EXPECT_EQ(std::memcmp(src->contiguous(), data.data(), data.size()), 0);
}

TEST(MemorySource, OwnedBytesStayValid) {
    auto src = owned_memory_source(std::vector<uint8_t>{1, 2, 3}, "owned");
    uint8_t b[3] = {};
    size_t got = 0;
    ASSERT_TRUE(src->read_at(0, b, 3, &got).ok());
    EXPECT_EQ(got, 3u);
    EXPECT_EQ(b[2], 3);
}

TEST(CallbackSource, PassesReadsThrough) {
    const std::string data = "abcdef";
    int64_t last_offset = -1;
    auto src = callback_source(
        [&](int64_t offset, void* dst, size_t n, size_t* got) {
            last_offset = offset;
            size_t avail = offset >= static_cast<int64_t>(data.size())
                               ? 0
                               : data.size() - static_cast<size_t>(offset);
            *got = n < avail ? n : avail;
            std::memcpy(dst, data.data() + offset, *got);
            return Status();
        },
        static_cast<int64_t>(data.size()), "cb");
    size_t got = 0;
    EXPECT_EQ(read_all(*src, 2, 3, &got), "cde");
    EXPECT_EQ(last_offset, 2);
    EXPECT_EQ(src->size(), 6);
    EXPECT_EQ(src->name(), "cb");
}

TEST(MemorySink, AppendsEverything) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out");
    ASSERT_TRUE(sink->write("ab", 2).ok());
    ASSERT_TRUE(sink->write("cde", 3).ok());
    ASSERT_TRUE(sink->finish().ok());
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "abcde");
}

TEST(CallbackSink, ShortWriteIsAnErrorAndSticky) {
    size_t taken = 0;
    auto sink = callback_sink(
        [&](const void*, size_t n) -> size_t {
            if (taken + n > 4) return 0;  // the "disk" holds 4 bytes
            taken += n;
            return n;
        },
        "full-disk");
    EXPECT_TRUE(sink->write("ab", 2).ok());
    // The sink may buffer; the failure must show up by finish() at the latest, and stay.
    Status w = sink->write("cdefgh", 6);
    Status f = sink->finish();
    EXPECT_TRUE(!w.ok() || !f.ok());
    EXPECT_FALSE(f.ok()) << "finish must report the lost bytes";
    EXPECT_NE(f.describe().find("full-disk"), std::string::npos) << f.describe();
    EXPECT_FALSE(sink->write("x", 1).ok()) << "a failure is sticky";
}

TEST(FileSourceAndSink, RoundTripAndMissingFileIsNamed) {
    char path[] = "/tmp/radiance_byte_io_XXXXXX";
    int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    close(fd);
    {
        std::unique_ptr<ByteSink> sink;
        ASSERT_TRUE(open_file_sink(path, &sink).ok());
        ASSERT_TRUE(sink->write("hello radiance", 14).ok());
        ASSERT_TRUE(sink->finish().ok());
    }
    std::unique_ptr<ByteSource> src;
    ASSERT_TRUE(open_file_source(path, &src).ok());
    EXPECT_EQ(src->size(), 14);
    size_t got = 0;
    EXPECT_EQ(read_all(*src, 6, 100, &got), "radiance");
    std::remove(path);

    std::unique_ptr<ByteSource> missing;
    Status s = open_file_source("/nonexistent/dir/pic.hdr", &missing);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.describe().find("/nonexistent/dir/pic.hdr"), std::string::npos) << s.describe();
}

// Reads anywhere in a file give its bytes: within the first few KiB (which the source keeps from
// open), across their end and past them, and short only at the file's end.
TEST(FileSource, ReadsGiveTheFileBytesAtEveryOffset) {
    char path[] = "/tmp/radiance_byte_io_XXXXXX";
    const int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    std::string data(20011, '\0');
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>(i % 251);
    ASSERT_EQ(write(fd, data.data(), data.size()), static_cast<ssize_t>(data.size()));
    close(fd);
    std::unique_ptr<ByteSource> src;
    ASSERT_TRUE(open_file_source(path, &src).ok());
    for (int64_t offset : {0, 1, 4000, 8000, 8191, 8192, 8193, 12000, 19990, 20011, 30000})
        for (size_t n : {size_t(1), size_t(100), size_t(5000), size_t(30000)}) {
            SCOPED_TRACE("offset " + std::to_string(offset) + ", " + std::to_string(n) + " bytes");
            size_t got = 0;
            const size_t start = std::min(data.size(), static_cast<size_t>(offset));
            EXPECT_EQ(read_all(*src, offset, n, &got), data.substr(start, n));
        }
    std::remove(path);
}

// Whether this process has `path` mapped, from the kernel's list of its mappings.
bool is_mapped(const std::string& path) {
    std::FILE* maps = std::fopen("/proc/self/maps", "r");
    if (!maps) return false;
    char line[4096];
    bool found = false;
    while (!found && std::fgets(line, sizeof line, maps))
        found = std::strstr(line, path.c_str()) != nullptr;
    std::fclose(maps);
    return found;
}

// A file is never mapped (a mapped file that shrinks kills the process at its next access), and a
// read from the disk after the file has changed under the source fails, naming the file.
TEST(FileSource, NeverMappedAndChangesAreErrors) {
    RADIANCE_REQUIRE_REFERENCE(is_mapped("[stack]"), "/proc/self/maps");
    char path[] = "/tmp/radiance_no_map_XXXXXX";
    const int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    const std::string data(100000, 'r');
    ASSERT_EQ(write(fd, data.data(), data.size()), static_cast<ssize_t>(data.size()));
    close(fd);
    struct timespec long_ago[2] = {{0, UTIME_OMIT}, {1000000000, 0}};
    ASSERT_EQ(utimensat(AT_FDCWD, path, long_ago, 0), 0);  // so the change below shows
    std::unique_ptr<ByteSource> src;
    ASSERT_TRUE(open_file_source(path, &src).ok());
    EXPECT_EQ(src->contiguous(), nullptr);
    size_t got = 0;
    EXPECT_EQ(read_all(*src, 99990, 100, &got), std::string(10, 'r'));
    EXPECT_FALSE(is_mapped(path));
    ASSERT_EQ(truncate(path, 50000), 0);
    std::string buf(100, '\0');
    Status s = src->read_at(60000, buf.data(), buf.size(), &got);
    ASSERT_FALSE(s.ok()) << "a read of bytes the file no longer has";
    EXPECT_NE(s.describe().find(path), std::string::npos) << s.describe();
    s = src->read_at(20000, buf.data(), buf.size(), &got);
    EXPECT_FALSE(s.ok()) << "a read of a file changed since it was opened";
    // The first bytes were read at open and are kept: they are the file as it was then.
    s = src->read_at(0, buf.data(), buf.size(), &got);
    ASSERT_TRUE(s.ok()) << s.describe();
    EXPECT_EQ(buf, std::string(100, 'r'));
    std::remove(path);
}

TEST(FileSink, UnwritablePathIsAnError) {
    std::unique_ptr<ByteSink> sink;
    Status s = open_file_sink("/nonexistent/dir/out.hdr", &sink);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.describe().find("/nonexistent/dir/out.hdr"), std::string::npos);
}

TEST(FileSink, FullDeviceIsReportedByWriteOrFinish) {
    RADIANCE_REQUIRE_REFERENCE(access("/dev/full", W_OK) == 0, "a writable /dev/full");
    std::unique_ptr<ByteSink> sink;
    ASSERT_TRUE(open_file_sink("/dev/full", &sink).ok());
    std::vector<uint8_t> block(1 << 16, 7);
    Status w = sink->write(block.data(), block.size());
    Status f = sink->finish();
    EXPECT_FALSE(w.ok() && f.ok()) << "a write to /dev/full must fail somewhere";
    EXPECT_FALSE(f.ok());
}

TEST(StreamSource, ReadsAPipeAndRefusesTooMuch) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    ASSERT_EQ(write(fds[1], "0123456789", 10), 10);
    close(fds[1]);
    std::unique_ptr<ByteSource> src;
    ASSERT_TRUE(read_stream_source(fds[0], "stdin", 100, &src).ok());
    close(fds[0]);
    EXPECT_EQ(src->size(), 10);

    ASSERT_EQ(pipe(fds), 0);
    ASSERT_EQ(write(fds[1], "0123456789", 10), 10);
    close(fds[1]);
    std::unique_ptr<ByteSource> small;
    Status s = read_stream_source(fds[0], "stdin", 5, &small);
    close(fds[0]);
    EXPECT_FALSE(s.ok());
}

}  // namespace
}  // namespace radiance
