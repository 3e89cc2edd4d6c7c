#include "byte_cursor.hpp"

namespace radiance::detail {

namespace {
constexpr size_t kWindowBytes = 1 << 16;
}

ByteCursor::ByteCursor(const ByteSource& source, int64_t offset)
    : source_(source), size_(source.size()), offset_(offset) {
    const uint8_t* all = source.contiguous();
    const int64_t size = size_;
    if (all != nullptr && size >= 0) {
        contiguous_ = true;
        const int64_t start = offset < size ? offset : size;
        pos_ = all + start;
        end_ = all + size;
    }
}

int64_t ByteCursor::remaining() const {
    return size_ < 0 ? -1 : (size_ > offset_ ? size_ - offset_ : 0);
}

bool ByteCursor::refill() {
    if (contiguous_ || !io_status_.ok()) return false;
    window_.resize(kWindowBytes);
    size_t got = 0;
    Status status = source_.read_at(offset_, window_.data(), window_.size(), &got);
    if (!status.ok()) {
        io_status_ = status.at_offset(offset_).in_source(source_.name());
        return false;
    }
    if (got == 0) return false;
    pos_ = window_.data();
    end_ = pos_ + got;
    return true;
}

Status ByteCursor::error(ErrorKind kind, const std::string& message, int64_t at) const {
    if (!io_status_.ok()) return io_status_;
    Status status = Status::failure(kind, message);
    status.at_offset(at >= 0 ? at : offset_).in_source(source_.name());
    return status;
}

}  // namespace radiance::detail
