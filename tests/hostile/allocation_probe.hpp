// SPDX-License-Identifier: Apache-2.0
// The largest single allocation made through operator new while a probe is active, so tests can
// show that hostile input is refused before anything large is allocated. The replacement operator
// new lives in allocation_probe.cpp, linked only into the hostile tests.
#pragma once

#include <cstddef>

namespace radiance::hostile {

class AllocationProbe {
public:
    AllocationProbe();   // starts recording (probes do not nest)
    ~AllocationProbe();  // stops
    size_t largest() const;
};

}  // namespace radiance::hostile
