// SPDX-License-Identifier: Apache-2.0
#include "memory_probe.hpp"

#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace bench {
namespace {

// A "Name:   123 kB" line of /proc/self/status, or -1.
int64_t status_kib(const char* name) {
    std::ifstream status("/proc/self/status");
    std::string line;
    const size_t n = std::strlen(name);
    while (std::getline(status, line))
        if (line.compare(0, n, name) == 0 && line.size() > n && line[n] == ':')
            return std::stoll(line.substr(n + 1));
    return -1;
}

bool reset_high_water_mark() {
    std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool ok = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && ok;
}

}  // namespace

ResidentMemory measure_resident(const std::function<void()>& call) {
    malloc_trim(0);
    ResidentMemory m;
    const bool reset = reset_high_water_mark();
    const int64_t start = status_kib("VmRSS");
    call();
    if (!reset || start < 0) return m;
    m.peak_kib = status_kib("VmHWM");
    m.extra_kib = m.peak_kib < 0 ? -1 : m.peak_kib - start;
    return m;
}

}  // namespace bench
