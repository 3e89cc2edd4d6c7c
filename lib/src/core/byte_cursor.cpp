// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cstring>

#include "radiance/byte_cursor.hpp"

namespace radiance {

ByteCursor::ByteCursor(const ByteSource& source, int64_t offset, size_t window_bytes)
    : source_(&source), window_bytes_(std::max<size_t>(window_bytes, 4096)) {
    seek(offset);
}

void ByteCursor::seek(int64_t offset) {
    if (const uint8_t* all = source_->contiguous()) {
        // The whole source is the window: nothing ever needs refilling.
        const int64_t size = source_->size();
        buf_ = all;
        base_ = 0;
        end_ = static_cast<size_t>(size);
        pos_ = static_cast<size_t>(std::min(std::max<int64_t>(offset, 0), size));
        if (offset > size) {  // past the end: nothing available, as with a short read
            base_ = offset - size;
        }
        return;
    }
    base_ = offset;
    pos_ = end_ = 0;
    buf_ = storage_.data();
}

size_t ByteCursor::refill(size_t n) {
    if (source_->contiguous() || !io_status_.ok()) return end_ - pos_;
    // Keep the unread tail, then read enough for n bytes (at least a window's worth).
    const size_t tail = end_ - pos_;
    const size_t want = std::max(n, window_bytes_);
    if (storage_.size() < want) {
        std::vector<uint8_t> bigger(want);
        if (tail) std::memcpy(bigger.data(), buf_ + pos_, tail);
        storage_.swap(bigger);
    } else if (tail) {
        std::memmove(storage_.data(), buf_ + pos_, tail);
    }
    base_ += static_cast<int64_t>(pos_);
    buf_ = storage_.data();
    pos_ = 0;
    end_ = tail;
    size_t got = 0;
    io_status_ = source_->read_at(base_ + static_cast<int64_t>(tail), storage_.data() + tail,
                                  storage_.size() - tail, &got);
    end_ += got;
    return std::min(n, end_);
}

int64_t ByteCursor::remaining() const {
    const int64_t size = source_->size();
    return size < 0 ? -1 : std::max<int64_t>(0, size - offset());
}

Status ByteCursor::error(ErrorKind kind, const std::string& message, int64_t at) const {
    if (!io_status_.ok()) return io_status_;
    return Status::failure(kind, message).at_offset(at >= 0 ? at : offset()).in_source(name());
}

}  // namespace radiance
