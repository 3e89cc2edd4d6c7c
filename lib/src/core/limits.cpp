// SPDX-License-Identifier: Apache-2.0
#include "radiance/limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace radiance {

int64_t default_max_image_bytes() {
    // Every ReaderOptions asks; the physical memory is asked of the system (a system call) once.
    static const int64_t bytes = [] {
        constexpr int64_t kCap = int64_t(32) << 30;
        const long pages = sysconf(_SC_PHYS_PAGES);
        const long page_size = sysconf(_SC_PAGESIZE);
        if (pages <= 0 || page_size <= 0) return kCap;
        return std::min(kCap, int64_t(pages) * int64_t(page_size));
    }();
    return bytes;
}

Status check_raster_limits(const RasterLimits& limits, int64_t length, int64_t count,
                           int64_t decoded_bytes, int64_t stored_bytes) {
    auto too_large = [](const std::string& why) {
        return Status::failure(ErrorKind::TooLarge, why);
    };
    for (const int64_t side : {length, count})
        if (side > limits.max_dimension)
            return too_large(std::to_string(side) + " on a side, over the limit of " +
                             std::to_string(limits.max_dimension) + " (max_dimension)");
    if (length > 0 && count > 0 && decoded_bytes > 0 &&
        length > limits.max_image_bytes / count / decoded_bytes)
        return too_large(std::to_string(length) + " x " + std::to_string(count) + " x " +
                         std::to_string(decoded_bytes) + " bytes decoded, over the limit of " +
                         std::to_string(limits.max_image_bytes) + " (max_image_bytes)");
    if (length * std::max(decoded_bytes, stored_bytes) > limits.max_scanline_bytes)
        return too_large("scanlines longer than " + std::to_string(limits.max_scanline_bytes) +
                         " bytes (max_scanline_bytes)");
    return {};
}

}  // namespace radiance
