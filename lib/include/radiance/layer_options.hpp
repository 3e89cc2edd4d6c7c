// SPDX-License-Identifier: Apache-2.0
// Options shared by the readers and writers of Radiance's render layers: encoded depth (.dpt),
// encoded normals (.nrm), identifier maps (.idx) and raw z-buffers (.zbf).
#pragma once

#include <cstdint>
#include <memory>

#include "radiance/executor.hpp"
#include "radiance/limits.hpp"
#include "radiance/resolution.hpp"

namespace radiance {

struct LayerReaderOptions {
    // The same guards as for pictures.
    RasterLimits limits;
    // Threads for multi-scanline reads, the caller's included; 0 means one per hardware thread.
    // As for pictures (ReaderOptions): the helpers come from `executor`, null meaning the pool
    // the library shares across the process (started on first use, never more threads than the
    // largest count any read asked for; no reader owns one). A read's values are the same
    // whatever the count and whatever the executor does with its tasks; more threads cost a
    // task handed to the executor per helper and, for a source that is not in memory or mapped,
    // a buffer of 64 KiB at most per thread.
    int threads = 1;
    std::shared_ptr<Executor> executor;
    // ... but no more than one per this many pixels read: waking a helper costs the same however
    // little it then decodes, and a smaller share does not repay it (pictures' default too).
    int64_t min_pixels_per_thread = int64_t(1) << 18;
};

struct LayerWriterOptions {
    // The spacing of the resolution line; Radiance's encoders write RightAligned.
    ResolutionStyle resolution_style = ResolutionStyle::RightAligned;
};

}  // namespace radiance
