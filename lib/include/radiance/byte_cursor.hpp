// SPDX-License-Identifier: Apache-2.0
// A forward reader over a positional ByteSource, shared by the picture and octree parsers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance {

// A forward reader over a ByteSource. Over a contiguous source it walks the memory directly;
// otherwise it keeps a window of the source, refilled with positional reads (never larger than
// what the source has left, so a small file gets a small buffer).
class ByteCursor {
public:
    ByteCursor(const ByteSource& source, int64_t offset, size_t window_bytes = kDefaultWindow);
    static constexpr size_t kDefaultWindow = size_t(256) << 10;

    int64_t offset() const { return base_ + static_cast<int64_t>(pos_); }
    // Make n bytes available at data(); returns how many are (fewer than n only at the end of the
    // data or after an I/O error, which status() then holds).
    size_t ensure(size_t n) { return end_ - pos_ >= n ? n : refill(n); }
    const uint8_t* data() const { return buf_ + pos_; }
    void advance(size_t n) { pos_ += n; }
    // Move to an absolute offset; the bytes in the window stay if it holds the offset.
    void seek(int64_t offset);
    const Status& status() const { return io_status_; }
    const ByteSource& source() const { return *source_; }
    const std::string& name() const { return source_->name(); }

    // Byte-wise conveniences for the parsers of text and small binary fields.
    // The next byte, advancing past it; -1 at the end of the data (or after an I/O error).
    int next() {
        if (ensure(1) < 1) return -1;
        return buf_[pos_++];
    }
    int peek() { return ensure(1) < 1 ? -1 : buf_[pos_]; }
    // n bytes in place, advancing past them; nullptr if the data ends first.
    const uint8_t* take(size_t n) {
        if (ensure(n) < n) return nullptr;
        const uint8_t* at = buf_ + pos_;
        pos_ += n;
        return at;
    }
    // Bytes left after the current offset, or -1 if the source cannot tell.
    int64_t remaining() const;
    // A failure of the given kind at `at` (default: the current offset) in this source; an I/O
    // error met on the way takes precedence, being the real cause.
    Status error(ErrorKind kind, const std::string& message, int64_t at = -1) const;

private:
    size_t refill(size_t n);

    const ByteSource* source_;
    const uint8_t* buf_ = nullptr;  // window start (the source's memory when contiguous)
    size_t pos_ = 0;                // cursor within the window
    size_t end_ = 0;                // bytes valid in the window
    int64_t base_ = 0;              // source offset of buf_[0]
    size_t window_bytes_;
    std::unique_ptr<uint8_t[]> storage_;  // left uninitialised: only what is read is used
    size_t capacity_ = 0;
    bool at_end_ = false;  // the window reaches the end of the data: refilling finds nothing more
    Status io_status_;
};

}  // namespace radiance
