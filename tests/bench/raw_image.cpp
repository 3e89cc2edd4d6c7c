// SPDX-License-Identifier: Apache-2.0
#include "raw_image.hpp"

#include <sys/resource.h>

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

bool load_raw_rgb(const std::string& path, int width, int height, FloatImage* out,
                  std::string* error) {
    if (width <= 0 || height <= 0) {
        *error = path + ": width and height must be positive";
        return false;
    }
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        *error = path + ": " + std::strerror(errno);
        return false;
    }
    out->width = width;
    out->height = height;
    out->rgb.assign(out->pixel_count() * 3, 0.0f);
    const size_t got = std::fread(out->rgb.data(), sizeof(float), out->rgb.size(), f.get());
    if (got != out->rgb.size() || std::fgetc(f.get()) != EOF) {
        *error = path + ": does not hold exactly " + std::to_string(width) + "x" +
                 std::to_string(height) + "x3 float32 values";
        return false;
    }
    return true;
}

bool save_raw_rgb(const std::string& path, const FloatImage& image, std::string* error) {
    File f(std::fopen(path.c_str(), "wb"));
    if (!f ||
        std::fwrite(image.rgb.data(), sizeof(float), image.rgb.size(), f.get()) !=
            image.rgb.size() ||
        std::fflush(f.get()) != 0) {
        *error = path + ": cannot write: " + std::strerror(errno);
        return false;
    }
    return true;
}

std::vector<float> warmed_buffer(size_t floats) {
    std::vector<float> buffer(floats);
    // A non-zero pattern, so no allocator shortcut for zeroed memory can leave pages untouched.
    std::memset(buffer.data(), 0x3f, floats * sizeof(float));
    return buffer;
}

int64_t peak_rss_kib() {
    // VmHWM belongs to this program's own address space. getrusage's ru_maxrss would not do: Linux
    // carries the parent's high-water mark into a child across fork and exec, so every child of a
    // large driver process would report at least the driver's size.
    File status(std::fopen("/proc/self/status", "r"));
    char line[256];
    while (status && std::fgets(line, sizeof line, status.get())) {
        long long kib = 0;
        if (std::sscanf(line, "VmHWM: %lld kB", &kib) == 1) return kib;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

}  // namespace bench
