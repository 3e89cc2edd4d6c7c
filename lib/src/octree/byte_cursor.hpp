// Sequential reading over a positional ByteSource, for the octree and scene-text parsers: a small
// window refilled with read_at (or the source's own bytes when it holds them in memory), so a
// parser that stops early reads no more than it used plus one window.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance::detail {

class ByteCursor {
public:
    ByteCursor(const ByteSource& source, int64_t offset);

    const std::string& name() const { return source_.name(); }
    int64_t offset() const { return offset_; }
    // Bytes left after the current offset, or -1 if the source cannot tell.
    int64_t remaining() const;

    // The next byte (advancing), or -1 at the end of the data. An I/O failure also gives -1 and is
    // kept in io_status().
    int next() {
        if (pos_ == end_ && !refill()) return -1;
        ++offset_;
        return *pos_++;
    }
    int peek() {
        if (pos_ == end_ && !refill()) return -1;
        return *pos_;
    }
    // n bytes in place when the window holds them (advancing past them); nullptr otherwise, and
    // the caller reads them one at a time. The fast path of the binary readers.
    const uint8_t* take(size_t n) {
        if (static_cast<size_t>(end_ - pos_) < n) return nullptr;
        const uint8_t* at = pos_;
        pos_ += n;
        offset_ += static_cast<int64_t>(n);
        return at;
    }
    const Status& io_status() const { return io_status_; }

    // A failure of the given kind at `at` (default: the current offset) in this source.
    Status error(ErrorKind kind, const std::string& message, int64_t at = -1) const;

private:
    bool refill();

    const ByteSource& source_;
    int64_t size_;              // the source's size, or -1
    const uint8_t* pos_ = nullptr;
    const uint8_t* end_ = nullptr;
    int64_t offset_;            // offset of *pos_
    bool contiguous_ = false;   // the whole source was mapped at construction
    std::vector<uint8_t> window_;
    Status io_status_;
};

}  // namespace radiance::detail
