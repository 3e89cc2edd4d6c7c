// SPDX-License-Identifier: Apache-2.0
#include "radiance/byte_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace radiance {
namespace {

Status os_error(const std::string& name, const char* what) {
    return Status::failure(ErrorKind::Io, std::string(what) + ": " + std::strerror(errno))
        .in_source(name);
}

Status read_out_of_range(const std::string& name, int64_t offset) {
    return Status::failure(ErrorKind::InvalidArgument, "read at a negative offset")
        .in_source(name)
        .at_offset(offset);
}

// Bytes in memory: a caller's buffer or an owned vector. `keep_alive` owns the bytes when the
// source does (it frees the vector when the source goes).
class MemorySource final : public ByteSource {
public:
    MemorySource(const uint8_t* data, size_t size, std::string name,
                 std::shared_ptr<const void> keep_alive = nullptr)
        : data_(data), size_(size), name_(std::move(name)), keep_alive_(std::move(keep_alive)) {}
    const std::string& name() const override { return name_; }
    int64_t size() const override { return static_cast<int64_t>(size_); }
    Status read_at(int64_t offset, void* dst, size_t n, size_t* got) const override {
        if (offset < 0) return read_out_of_range(name_, offset);
        const size_t start = std::min(size_, static_cast<size_t>(offset));
        *got = std::min(n, size_ - start);
        if (*got) std::memcpy(dst, data_ + start, *got);
        return {};
    }
    const uint8_t* contiguous() const override { return data_; }

private:
    const uint8_t* data_;
    size_t size_;
    std::string name_;
    std::shared_ptr<const void> keep_alive_;
};

// A regular file, read with pread into the caller's buffers, never memory-mapped: a file that
// shrinks or is rewritten while open would make a mapping's next access kill the process with
// SIGBUS. Every read from the disk also checks that the file's size and modification time are
// still those it had at open, so bytes of a file truncated or rewritten in place since (a renderer
// writing its output again) are an error, not pixels of another picture. A file replaced by another
// under its name (written elsewhere, then renamed) is not this file: reading it goes on as before.
//
// The file's first kHeadBytes are read once, at open, and kept: identification, the header reader
// and the resolution line all look there, and a small picture lies there whole, so opening one
// costs open, one read (checked by a second fstat) and close beyond the fstat of open. Those bytes
// are the file as it was opened, so serving them later breaks no rule above.
class FileSource final : public ByteSource {
public:
    static constexpr size_t kHeadBytes = 8192;

    FileSource(int fd, const struct stat& at_open, std::string name)
        : fd_(fd),
          size_(static_cast<int64_t>(at_open.st_size)),
          modified_(at_open.st_mtim),
          name_(std::move(name)) {}
    ~FileSource() override { close(fd_); }
    const std::string& name() const override { return name_; }
    int64_t size() const override { return size_; }

    // Reads the head; called once, before the source is shared.
    Status read_head() {
        head_.resize(static_cast<size_t>(std::min<int64_t>(size_, int64_t(kHeadBytes))));
        size_t got = 0;
        RADIANCE_TRY(read_from_disk(0, head_.data(), head_.size(), &got));
        head_.resize(got);
        return {};
    }

    Status read_at(int64_t offset, void* dst, size_t n, size_t* got) const override {
        if (offset < 0) return read_out_of_range(name_, offset);
        size_t from_head = 0;
        if (offset < static_cast<int64_t>(head_.size())) {
            from_head = std::min(n, head_.size() - static_cast<size_t>(offset));
            std::memcpy(dst, head_.data() + offset, from_head);
        }
        *got = from_head;
        const int64_t next = offset + static_cast<int64_t>(from_head);
        if (from_head == n || next >= size_) return {};
        size_t more = 0;
        Status s =
            read_from_disk(next, static_cast<uint8_t*>(dst) + from_head, n - from_head, &more);
        *got += more;
        return s;
    }

private:
    // Stops at the size the file had at open: bytes past it belong to a change (which
    // unchanged() reports), not to the file this source opened.
    Status read_from_disk(int64_t offset, uint8_t* dst, size_t n, size_t* got) const {
        const size_t wanted =
            static_cast<size_t>(std::clamp<int64_t>(size_ - offset, 0, static_cast<int64_t>(n)));
        size_t done = 0;
        while (done < wanted) {
            const ssize_t r = pread(fd_, dst + done, wanted - done,
                                    static_cast<off_t>(offset + static_cast<int64_t>(done)));
            if (r < 0) {
                if (errno == EINTR) continue;
                *got = done;
                return os_error(name_, "read failed").at_offset(offset + int64_t(done));
            }
            if (r == 0) break;
            done += static_cast<size_t>(r);
        }
        *got = done;
        return unchanged();
    }

    // A writer updates the modification time before it changes any byte, so a read that saw
    // changed bytes sees the new time here. The failure carries no offset: the reader adds that
    // of the scanline it was reading.
    Status unchanged() const {
        struct stat now {};
        if (fstat(fd_, &now) != 0) return os_error(name_, "cannot stat");
        if (now.st_size == size_ && now.st_mtim.tv_sec == modified_.tv_sec &&
            now.st_mtim.tv_nsec == modified_.tv_nsec)
            return {};
        return Status::failure(now.st_size < size_ ? ErrorKind::Truncated : ErrorKind::Io,
                               "the file changed while open (" + std::to_string(size_) +
                                   " bytes then, " + std::to_string(now.st_size) + " now)")
            .in_source(name_);
    }

    int fd_;
    int64_t size_;
    struct timespec modified_;
    std::string name_;
    std::vector<uint8_t> head_;
};

class CallbackSource final : public ByteSource {
public:
    CallbackSource(ReadAtFunction read_at, int64_t size, std::string name)
        : read_at_(std::move(read_at)), size_(size), name_(std::move(name)) {}
    const std::string& name() const override { return name_; }
    int64_t size() const override { return size_; }
    Status read_at(int64_t offset, void* dst, size_t n, size_t* got) const override {
        if (offset < 0) return read_out_of_range(name_, offset);
        *got = 0;
        return read_at_(offset, dst, n, got).in_source(name_);
    }

private:
    ReadAtFunction read_at_;
    int64_t size_;
    std::string name_;
};

// Sinks collect small writes in a buffer and hand it on in large pieces.
class BufferedSink : public ByteSink {
public:
    explicit BufferedSink(std::string name) : name_(std::move(name)) { buffer_.reserve(kBuffer); }
    const std::string& name() const override { return name_; }
    Status write(const void* src, size_t n) override {
        if (!failed_.ok()) return failed_;
        const auto* p = static_cast<const uint8_t*>(src);
        // Large pieces (a writer's batch of scanlines) go out as they are, not through a copy.
        if (buffer_.size() + n > kBuffer || n >= kDirect) {
            RADIANCE_TRY(flush_buffer());
            if (n >= kDirect) return record(put(p, n));
        }
        buffer_.insert(buffer_.end(), p, p + n);
        return {};
    }
    Status finish() override {
        if (!failed_.ok()) return failed_;
        RADIANCE_TRY(flush_buffer());
        return record(close_target());
    }

protected:
    // Hand n bytes to the destination, all or an error.
    virtual Status put(const uint8_t* p, size_t n) = 0;
    virtual Status close_target() { return {}; }
    const std::string name_;

private:
    static constexpr size_t kBuffer = 1 << 20;
    static constexpr size_t kDirect = 64 << 10;
    Status flush_buffer() {
        if (buffer_.empty()) return {};
        Status s = put(buffer_.data(), buffer_.size());
        buffer_.clear();
        return record(std::move(s));
    }
    Status record(Status s) {
        if (!s.ok()) failed_ = s;
        return s;
    }
    std::vector<uint8_t> buffer_;
    Status failed_;
};

class FdSink : public BufferedSink {
public:
    FdSink(int fd, std::string name, bool owns)
        : BufferedSink(std::move(name)), fd_(fd), owns_(owns) {}
    ~FdSink() override {
        if (owns_ && fd_ >= 0) close(fd_);
    }

protected:
    Status put(const uint8_t* p, size_t n) override {
        while (n > 0) {
            const ssize_t w = ::write(fd_, p, n);
            if (w < 0) {
                if (errno == EINTR) continue;
                return os_error(name_, "write failed");
            }
            p += w;
            n -= static_cast<size_t>(w);
        }
        return {};
    }
    Status close_target() override {
        if (!owns_) return {};
        const int fd = fd_;
        fd_ = -1;
        // close() is where some file systems (NFS, quotas) finally report a failed write.
        if (close(fd) != 0) return os_error(name_, "close failed");
        return {};
    }

private:
    int fd_;
    bool owns_;
};

class MemorySink final : public ByteSink {
public:
    MemorySink(std::vector<uint8_t>* bytes, std::string name)
        : bytes_(bytes), name_(std::move(name)) {}
    const std::string& name() const override { return name_; }
    Status write(const void* src, size_t n) override {
        const auto* p = static_cast<const uint8_t*>(src);
        bytes_->insert(bytes_->end(), p, p + n);
        return {};
    }
    Status finish() override { return {}; }

private:
    std::vector<uint8_t>* bytes_;
    std::string name_;
};

class CallbackSink final : public BufferedSink {
public:
    CallbackSink(WriteFunction write, std::string name)
        : BufferedSink(std::move(name)), write_(std::move(write)) {}

protected:
    Status put(const uint8_t* p, size_t n) override {
        const size_t taken = write_(p, n);
        if (taken != n)
            return Status::failure(ErrorKind::Io, "write failed (" + std::to_string(taken) +
                                                      " of " + std::to_string(n) + " bytes taken)")
                .in_source(name_);
        return {};
    }

private:
    WriteFunction write_;
};

}  // namespace

Status open_file_source(const std::string& path, std::unique_ptr<ByteSource>* out) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return os_error(path, "cannot open");
    struct stat st {};
    if (fstat(fd, &st) != 0) {
        Status s = os_error(path, "cannot stat");
        close(fd);
        return s;
    }
    if (S_ISDIR(st.st_mode)) {
        close(fd);
        return Status::failure(ErrorKind::Io, "is a directory").in_source(path);
    }
    if (!S_ISREG(st.st_mode)) {  // a pipe or device: read it whole, bounded
        Status s = read_stream_source(fd, path, size_t(1) << 32, out);
        close(fd);
        return s;
    }
    auto file = std::make_unique<FileSource>(fd, st, path);
    RADIANCE_TRY(file->read_head());
    *out = std::move(file);
    return {};
}

std::unique_ptr<ByteSource> memory_source(const void* data, size_t size, std::string name) {
    return std::make_unique<MemorySource>(static_cast<const uint8_t*>(data), size, std::move(name));
}

std::unique_ptr<ByteSource> owned_memory_source(std::vector<uint8_t> bytes, std::string name) {
    auto owned = std::make_shared<const std::vector<uint8_t>>(std::move(bytes));
    return std::make_unique<MemorySource>(owned->data(), owned->size(), std::move(name), owned);
}

Status read_stream_source(int fd, std::string name, size_t max_bytes,
                          std::unique_ptr<ByteSource>* out) {
    std::vector<uint8_t> bytes;
    size_t used = 0;
    for (;;) {
        if (bytes.size() - used < (1 << 16))
            bytes.resize(std::max<size_t>(bytes.size() * 2, 1 << 20));
        const ssize_t r = read(fd, bytes.data() + used, bytes.size() - used);
        if (r < 0) {
            if (errno == EINTR) continue;
            return os_error(name, "read failed").at_offset(static_cast<int64_t>(used));
        }
        if (r == 0) break;
        used += static_cast<size_t>(r);
        if (used > max_bytes)
            return Status::failure(ErrorKind::TooLarge,
                                   "stream larger than " + std::to_string(max_bytes) + " bytes")
                .in_source(name);
    }
    bytes.resize(used);
    *out = owned_memory_source(std::move(bytes), std::move(name));
    return {};
}

std::unique_ptr<ByteSource> callback_source(ReadAtFunction read_at, int64_t size,
                                            std::string name) {
    return std::make_unique<CallbackSource>(std::move(read_at), size, std::move(name));
}

Status open_file_sink(const std::string& path, std::unique_ptr<ByteSink>* out) {
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) return os_error(path, "cannot create");
    *out = std::make_unique<FdSink>(fd, path, true);
    return {};
}

std::unique_ptr<ByteSink> fd_sink(int fd, std::string name) {
    return std::make_unique<FdSink>(fd, std::move(name), false);
}

std::unique_ptr<ByteSink> memory_sink(std::vector<uint8_t>* bytes, std::string name) {
    return std::make_unique<MemorySink>(bytes, std::move(name));
}

std::unique_ptr<ByteSink> callback_sink(WriteFunction write, std::string name) {
    return std::make_unique<CallbackSink>(std::move(write), std::move(name));
}

}  // namespace radiance
