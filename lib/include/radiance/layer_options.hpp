// SPDX-License-Identifier: Apache-2.0
// Options shared by the readers and writers of Radiance's render layers: encoded depth (.dpt),
// encoded normals (.nrm), identifier maps (.idx) and raw z-buffers (.zbf).
#pragma once

#include "radiance/limits.hpp"
#include "radiance/resolution.hpp"

namespace radiance {

struct LayerReaderOptions {
    // The same guards as for pictures.
    RasterLimits limits;
};

struct LayerWriterOptions {
    // The spacing of the resolution line; Radiance's encoders write RightAligned.
    ResolutionStyle resolution_style = ResolutionStyle::RightAligned;
};

}  // namespace radiance
