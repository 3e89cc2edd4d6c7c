// SPDX-License-Identifier: Apache-2.0
// Helpers of the hostile-input tests: building picture bytes by hand, reading a whole picture, and
// checking that a failure says where it happened.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "radiance/picture_reader.hpp"

namespace radiance::hostile {

inline std::vector<uint8_t> bytes_of(const std::string& text) {
    return std::vector<uint8_t>(text.begin(), text.end());
}

inline std::vector<uint8_t> operator+(std::vector<uint8_t> a, const std::vector<uint8_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// "#?RADIANCE", FORMAT=32-bit_rle_rgbe, the empty line and the given resolution line.
inline std::vector<uint8_t> rgbe_head(const std::string& resolution) {
    return bytes_of("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + resolution + "\n");
}

// Open and read every scanline; the first failure, or success with the pixels in *pixels.
inline Status read_whole(std::shared_ptr<const ByteSource> source, const ReaderOptions& options,
                         std::vector<float>* pixels = nullptr) {
    std::unique_ptr<PictureReader> r;
    RADIANCE_TRY(PictureReader::open(std::move(source), options, &r));
    std::vector<float> px(static_cast<size_t>(r->scanline_length()) * r->scanline_count() *
                          r->channels());
    RADIANCE_TRY(r->read_scanlines(0, r->scanline_count(), px.data()));
    if (pixels) *pixels = std::move(px);
    return {};
}

inline Status read_whole(const std::vector<uint8_t>& bytes, const std::string& name,
                         const ReaderOptions& options = {}, std::vector<float>* pixels = nullptr) {
    return read_whole(memory_source(bytes.data(), bytes.size(), name), options, pixels);
}

// A failure must name the source and a byte offset inside the data, in its message too.
inline void expect_located(const Status& s, const std::string& name, int64_t size) {
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().source, name) << s.describe();
    EXPECT_GE(s.error().offset, 0) << s.describe();
    EXPECT_LE(s.error().offset, size) << s.describe();
    EXPECT_NE(s.describe().find(name), std::string::npos) << s.describe();
    EXPECT_NE(s.describe().find("byte " + std::to_string(s.error().offset)), std::string::npos)
        << s.describe();
}

// The path of a shared corpus file, or "" when it is absent.
std::string corpus_file(const std::string& relative);

std::vector<uint8_t> file_bytes(const std::string& path);

}  // namespace radiance::hostile
