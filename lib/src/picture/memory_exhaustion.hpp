// SPDX-License-Identifier: Apache-2.0
// Internal: scratch buffers for scanlines grow with the scanline length, which the file (or the
// caller's picture) chooses within the limits. Running out of memory is reported as a failure
// like any other, never thrown to the caller or out of a worker thread.
#pragma once

#include <new>
#include <string>

#include "radiance/status.hpp"

namespace radiance {

// work() as a Status, with std::bad_alloc turned into a TooLarge failure in `source`.
template <class Work>
Status reporting_exhaustion(const std::string& source, int length, Work&& work) {
    try {
        return work();
    } catch (const std::bad_alloc&) {
        return Status::failure(ErrorKind::TooLarge, "out of memory for scanlines of " +
                                                        std::to_string(length) + " pixels")
            .in_source(source);
    }
}

}  // namespace radiance
