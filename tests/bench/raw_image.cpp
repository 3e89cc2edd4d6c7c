// SPDX-License-Identifier: Apache-2.0
#include "raw_image.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace bench {
namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

std::string load_raw_rgb(const std::string& path, int width, int height, FloatImage* out) {
    if (width <= 0 || height <= 0) return path + ": width and height must be positive";
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) return path + ": " + std::strerror(errno);
    out->width = width;
    out->height = height;
    out->rgb.assign(out->pixel_count() * 3, 0.0f);
    const size_t got = std::fread(out->rgb.data(), sizeof(float), out->rgb.size(), f.get());
    if (got != out->rgb.size() || std::fgetc(f.get()) != EOF)
        return path + ": does not hold exactly " + std::to_string(width) + "x" +
               std::to_string(height) + "x3 float32 values";
    return "";
}

std::string save_raw_rgb(const std::string& path, const FloatImage& image) {
    File f(std::fopen(path.c_str(), "wb"));
    if (!f ||
        std::fwrite(image.rgb.data(), sizeof(float), image.rgb.size(), f.get()) !=
            image.rgb.size() ||
        std::fflush(f.get()) != 0)
        return path + ": cannot write: " + std::strerror(errno);
    return "";
}

std::vector<float> warmed_buffer(size_t floats) {
    std::vector<float> buffer(floats);
    // A non-zero pattern, so no allocator shortcut for zeroed memory can leave pages untouched.
    std::memset(buffer.data(), 0x3f, floats * sizeof(float));
    return buffer;
}

}  // namespace bench
