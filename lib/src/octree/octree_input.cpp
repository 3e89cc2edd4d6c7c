// SPDX-License-Identifier: Apache-2.0
#include "octree_input.hpp"

namespace radiance::detail {

Status OctreeInput::truncated(const char* what, int64_t started_at) const {
    return cursor_.error(ErrorKind::Truncated, std::string("truncated octree (in ") + what + ")",
                         started_at);
}

bool OctreeInput::next_int_slowly(int size, int64_t* out) {
    uint8_t bytes[8] = {};
    for (int i = 0; i < size; ++i) {
        const int c = cursor_.next();
        if (c < 0) return false;
        bytes[i] = static_cast<uint8_t>(c);
    }
    *out = decode_octree_int(bytes, size);
    return true;
}

Status OctreeInput::read_int(int size, const char* what, int64_t* out) {
    const int64_t start = cursor_.offset();
    if (!next_int(size, out)) return truncated(what, start);
    return Status();
}

Status OctreeInput::read_string(const char* what, std::string* out) {
    const int64_t start = cursor_.offset();
    out->clear();
    for (;;) {
        const int c = cursor_.next();
        if (c < 0) return truncated(what, start);
        if (c == 0) return Status();
        if (out->size() >= max_string_)
            return damaged(std::string(what) + " longer than " + std::to_string(max_string_) +
                               " bytes (no terminating NUL)",
                           start);
        out->push_back(static_cast<char>(c));
    }
}

Status OctreeInput::read_real(const char* what, double* out) {
    const int64_t start = cursor_.offset();
    uint8_t bytes[kOctreeRealBytes];
    for (auto& byte : bytes) {
        const int c = cursor_.next();
        if (c < 0) return truncated(what, start);
        byte = static_cast<uint8_t>(c);
    }
    *out = decode_octree_real(bytes);
    return Status();
}

Status OctreeInput::skip(uint64_t n, const char* what) {
    const int64_t start = cursor_.offset();
    const int64_t left = cursor_.remaining();
    if (left >= 0 && n > static_cast<uint64_t>(left)) return truncated(what, start);
    for (uint64_t i = 0; i < n; ++i)
        if (cursor_.next() < 0) return truncated(what, start);
    return Status();
}

}  // namespace radiance::detail
