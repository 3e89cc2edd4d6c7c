// SPDX-License-Identifier: Apache-2.0
// Parse a header held in a string, the way every header test needs it.
#pragma once

#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"

namespace radiance::test {

inline Status parse_header_text(const std::string& text, InfoHeader* out, int64_t* end = nullptr,
                                const HeaderLimits& limits = {}) {
    auto src = memory_source(text.data(), text.size(), "header.hdr");
    int64_t end_offset = -1;
    Status s = read_info_header(*src, 0, out, &end_offset, limits);
    if (end) *end = end_offset;
    return s;
}

inline InfoHeader header_of(const std::string& text) {
    InfoHeader h;
    Status s = parse_header_text(text, &h);
    if (!s.ok()) ADD_FAILURE() << "header did not parse: " << s.describe();
    return h;
}

}  // namespace radiance::test
