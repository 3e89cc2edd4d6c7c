// SPDX-License-Identifier: Apache-2.0
// What info and decode share for the files beyond pictures and octrees: render layers (depth,
// normals, identifiers, raw z-buffers) and matrices (cmd_layer_info.cpp).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "radiance/file_kind.hpp"
#include "radiance/matrix.hpp"
#include "radiance/status.hpp"
#include "radiance/zbuffer.hpp"

namespace radiance::cli {

// A raw z-buffer (.zbf) has no header, so its size comes from the command line or from the picture
// rendered with it, in the order the plugin's hints take them.
struct ZBufferSize {
    std::string resolution;  // a resolution line, e.g. "-Y 480 +X 640"
    std::string picture;     // a picture of the same size
    bool given() const { return !resolution.empty() || !picture.empty(); }
};
void add_zbuffer_options(CLI::App* cmd, ZBufferSize* size);

// A render layer or matrix is told by its content; a z-buffer, which has none, when a size is
// given, or when a file named .zbf holds bytes of no known kind (sized by its picture).
enum class LayerKind { None, Depth, Normal, Identifier, ZBuffer, Matrix };
LayerKind layer_kind(const std::string& path, FileKind kind, const ZBufferSize& zbuffer);

// The z-buffer at `path`, sized as ZBufferSize says; *size_from names where the size came from.
Status open_zbuffer(const std::string& path, const ZBufferSize& zbuffer,
                    std::unique_ptr<ZBufferReader>* out, std::string* size_from);

// The unit of a REFDEPTH= value: what follows its '/' ("meter" of "1/meter"); "" without one.
std::string depth_unit(const std::string& refdepth);
// "big-endian" or "little-endian" for a binary (float or double) matrix; null for the others.
const char* byte_order(const MatrixReader& reader);

int run_layer_info(const std::string& path, LayerKind kind, const ZBufferSize& zbuffer, bool json);

// decode of a layer or matrix (cmd_layer_decode.cpp): its values as little-endian 32-bit words in
// file order, written to `output` ("-": standard output).
struct LayerDecodeOptions {
    ZBufferSize zbuffer;
    bool world_positions = false;  // depth maps: x, y, z world points, as rcode_depth -p
};
int run_layer_decode(const std::string& path, LayerKind kind, const LayerDecodeOptions& options,
                     const std::string& output);

}  // namespace radiance::cli
