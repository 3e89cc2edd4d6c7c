// SPDX-License-Identifier: Apache-2.0
// The same bytes as a non-contiguous source: the decoders then go through the cursor's windowed
// refill path instead of walking memory, so a target can check that both paths agree.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"

namespace radiance::fuzz {

inline std::unique_ptr<ByteSource> windowed_source(const uint8_t* data, size_t size,
                                                   std::string name) {
    return callback_source(
        [data, size](int64_t offset, void* dst, size_t n, size_t* got) {
            const size_t start = std::min(size, static_cast<size_t>(offset));
            *got = std::min(n, size - start);
            if (*got) std::memcpy(dst, data + start, *got);
            return Status();
        },
        static_cast<int64_t>(size), std::move(name));
}

}  // namespace radiance::fuzz
