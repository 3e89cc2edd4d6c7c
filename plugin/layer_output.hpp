// SPDX-License-Identifier: Apache-2.0
// Writing OpenImageIO images as Radiance's depth maps (.dpt) and normal maps (.nrm), for
// RadianceOutput.
//
// A file named .dpt or .nrm (any case) becomes that layer; so does any file whose image says
// rad:Layer=depth or normal (an image this plugin read, or one given the attribute). A depth map
// takes the channel named Z (or the image's only channel), a normal map the channels N.X N.Y N.Z
// (or the image's only three): other channels are what the layer does not hold, so an EXR of
// R G B Z N.X N.Y N.Z writes its depth to a .dpt and its normals to a .nrm.
#pragma once

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance_plugin {

enum class LayerKind { None, Depth, Normal };

// What `spec` written to `name` becomes: a layer, or None for a picture.
LayerKind layer_kind_for(const std::string& name, const OIIO::ImageSpec& spec);

class LayerWriter {
public:
    virtual ~LayerWriter() = default;
    // The next `count` rows of the spec, float, every channel of the spec.
    virtual radiance::Status write_rows(int count, const float* rows) = 0;
    virtual radiance::Status finish() = 0;
    virtual int rows_written() const = 0;
};

// Writes the header at once. The sink must outlive the writer.
radiance::Status open_layer_writer(radiance::ByteSink* sink, const OIIO::ImageSpec& spec,
                                   LayerKind kind, std::unique_ptr<LayerWriter>* out);

}  // namespace radiance_plugin
