// SPDX-License-Identifier: Apache-2.0
#include "radiance/limits.hpp"

#include <unistd.h>

#include <algorithm>

namespace radiance {

int64_t default_max_image_bytes() {
    constexpr int64_t kCap = int64_t(32) << 30;
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page_size <= 0) return kCap;
    return std::min(kCap, int64_t(pages) * int64_t(page_size));
}

}  // namespace radiance
