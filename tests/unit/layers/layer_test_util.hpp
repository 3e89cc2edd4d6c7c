// SPDX-License-Identifier: Apache-2.0
// Maps assembled byte by byte, as the format spec lays them out, for the layer tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"

namespace radiance::test {

// Big-endian bytes of `value`, `bytes` long.
inline std::string be(uint32_t value, int bytes) {
    std::string out;
    for (int i = bytes - 1; i >= 0; --i) out += static_cast<char>((value >> (8 * i)) & 0xff);
    return out;
}

inline std::shared_ptr<const ByteSource> source_of(const std::string& bytes,
                                                   const std::string& name = "map") {
    return owned_memory_source(std::vector<uint8_t>(bytes.begin(), bytes.end()), name);
}

// The bytes a memory sink collected, as a string.
inline std::string text_of(const std::vector<uint8_t>& bytes) {
    return std::string(bytes.begin(), bytes.end());
}

}  // namespace radiance::test
