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
    if (offset >= base_ && offset <= base_ + static_cast<int64_t>(end_)) {
        pos_ = static_cast<size_t>(offset - base_);
        return;
    }
    base_ = offset;
    pos_ = end_ = 0;
    buf_ = storage_.get();
    at_end_ = false;
    io_status_ = Status();
}

size_t ByteCursor::refill(size_t n) {
    if (at_end_ || !io_status_.ok() || source_->contiguous()) return end_ - pos_;
    // Keep the unread tail, then read enough for n bytes (at least a window's worth, unless the
    // source has less left).
    const size_t tail = end_ - pos_;
    base_ += static_cast<int64_t>(pos_);
    size_t want = std::max(n, window_bytes_);
    const int64_t size = source_->size();
    if (size >= 0) {
        const int64_t left = std::max<int64_t>(0, size - base_);
        want = std::max(n, static_cast<size_t>(std::min<int64_t>(left, int64_t(want))));
    }
    if (capacity_ < want) {
        std::unique_ptr<uint8_t[]> bigger(new uint8_t[want]);
        if (tail) std::memcpy(bigger.get(), buf_ + pos_, tail);
        storage_ = std::move(bigger);
        capacity_ = want;
    } else if (tail) {
        std::memmove(storage_.get(), buf_ + pos_, tail);
    }
    buf_ = storage_.get();
    pos_ = 0;
    end_ = tail;
    size_t got = 0;
    io_status_ = source_->read_at(base_ + static_cast<int64_t>(tail), storage_.get() + tail,
                                  want - tail, &got);
    // Bytes that came with a failure are not trusted (a file that changed while they were read).
    if (io_status_.ok()) end_ += got;
    // A short read is the end of the data; so is the end of a source of known size, which may
    // have grown since (a file being written), but what was added is no part of this picture.
    at_end_ = got < want - tail || (size >= 0 && base_ + static_cast<int64_t>(end_) >= size);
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
