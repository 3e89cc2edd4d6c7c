// SPDX-License-Identifier: Apache-2.0
// The octree file's binary primitives read from a ByteCursor, each failure naming the file, the
// byte offset where the item started and what was being read.
#pragma once

#include <cstdint>
#include <string>

#include "octree_binary.hpp"
#include "radiance/byte_cursor.hpp"
#include "radiance/status.hpp"

namespace radiance::detail {

// Octree parsers read through 64 KiB windows: a load that stops early (bounds, header) fetches
// little more than it uses.
constexpr size_t kOctreeWindowBytes = 1 << 16;

class OctreeInput {
public:
    OctreeInput(const ByteSource& source, int64_t offset, size_t max_string_bytes)
        : cursor_(source, offset, kOctreeWindowBytes), max_string_(max_string_bytes) {}

    ByteCursor& cursor() { return cursor_; }
    int64_t offset() const { return cursor_.offset(); }
    int object_size = 4;

    // A `size`-byte signed integer; false at the end of the data (no Status on the hot path).
    bool next_int(int size, int64_t* out) {
        if (const uint8_t* bytes = cursor_.take(static_cast<size_t>(size))) {
            *out = decode_octree_int(bytes, size);
            return true;
        }
        return next_int_slowly(size, out);
    }
    // The same with an error: end of data is "truncated octree (what)".
    Status read_int(int size, const char* what, int64_t* out);
    Status read_object(const char* what, int64_t* out) { return read_int(object_size, what, out); }
    // A NUL-terminated string.
    Status read_string(const char* what, std::string* out);
    Status read_real(const char* what, double* out);
    // Skip n bytes that must be there.
    Status skip(uint64_t n, const char* what);

    Status truncated(const char* what, int64_t started_at) const;
    Status damaged(const std::string& message, int64_t at) const {
        return cursor_.error(ErrorKind::BadOctree, message, at);
    }

private:
    bool next_int_slowly(int size, int64_t* out);

    ByteCursor cursor_;
    size_t max_string_;
};

}  // namespace radiance::detail
