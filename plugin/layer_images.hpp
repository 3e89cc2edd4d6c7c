// SPDX-License-Identifier: Apache-2.0
// Radiance's render layers and matrices as OpenImageIO images, for RadianceInput.
//
// Each kind becomes one image of the stored raster (scanlines as rows, "Orientation" saying how to
// display it, as for pictures) with channels a compositor knows: depth "Z", normals "N.X N.Y N.Z",
// identifiers one uint32 channel "ID" with the name table in rad:Identifiers, z-buffers "Z", and
// matrices NCOLS x NROWS with one channel per component (R,G,B; Y for one; spectral bands named as
// for pictures otherwise). plugin/README.md lists the metadata.
#pragma once

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/executor.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/limits.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance_plugin {

// The open-time hints that concern layers (see radiance_input.cpp for their names).
struct LayerHints {
    bool world_positions = false;    // depth maps: P.X P.Y P.Z from depth and VIEW instead of Z
    std::string zbuffer_resolution;  // z-buffers: a resolution line ("-Y 480 +X 640")
    std::string zbuffer_picture;     // z-buffers: the picture rendered with it
    radiance::RasterLimits limits;
    // As for pictures: the reads' thread count (thread_count()) and OIIO's pool for the helpers.
    int threads = 1;
    std::shared_ptr<radiance::Executor> executor;
};

class LayerImage {
public:
    virtual ~LayerImage() = default;
    const OIIO::ImageSpec& spec() const { return spec_; }
    // Rows [begin, end) of the spec, in its format, all channels. Several threads may read at once.
    virtual radiance::Status read_rows(int begin, int end, void* out) const = 0;

protected:
    OIIO::ImageSpec spec_;
};

// Whether files of this kind open as a LayerImage (depth, normal and identifier maps, matrices).
bool is_layer_kind(radiance::FileKind kind);

// A file identified as `kind` (is_layer_kind).
radiance::Status open_layer_image(std::shared_ptr<const radiance::ByteSource> source,
                                  radiance::FileKind kind, const LayerHints& hints,
                                  std::unique_ptr<LayerImage>* out);

// Z-buffers have no header, so nothing in them says what they are: a file is taken for one by its
// name (".zbf", any case) or the hints, and must hold 4 bytes for each pixel of its size.
bool is_zbuffer_name(const std::string& path);
// Its size: the zbuffer_resolution hint, else the resolution of the zbuffer_picture hint's picture,
// else that of the picture of the same name beside `path` (radiance::find_zbuffer_picture).
radiance::Status zbuffer_resolution(const std::string& path, const LayerHints& hints,
                                    radiance::Resolution* out);
radiance::Status open_zbuffer_image(std::shared_ptr<const radiance::ByteSource> source,
                                    const std::string& path, const LayerHints& hints,
                                    std::unique_ptr<LayerImage>* out);

}  // namespace radiance_plugin
