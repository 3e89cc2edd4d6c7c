// SPDX-License-Identifier: Apache-2.0
// The resident memory one call takes, measured inside one long-lived process. Linux keeps a
// resident-set high-water mark per process (VmHWM), and writing 5 to /proc/self/clear_refs resets
// it to the current resident set; so reset, call, read gives that call's own peak.
#pragma once

#include <cstdint>
#include <functional>

namespace bench {

struct ResidentMemory {
    int64_t peak_kib = -1;   // the process's high-water mark during the call (-1: unknown)
    int64_t extra_kib = -1;  // what the call added to the resident set it started from
};

// Memory the allocator keeps from earlier calls is handed back first (malloc_trim), so a call that
// would reuse it is charged for it as a fresh process would be.
ResidentMemory measure_resident(const std::function<void()>& call);

}  // namespace bench
