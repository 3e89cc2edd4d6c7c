// SPDX-License-Identifier: Apache-2.0
// The one table between a Radiance information header and an OpenImageIO ImageSpec.
//
// Each row handles one piece of metadata in both directions: reading fills ImageSpec attributes
// from the header, writing rebuilds the header from the attributes. Standard OIIO/OpenEXR names
// are used wherever one exists; the rest carry the prefix "rad:", which is not a format name, so
// OIIO's OpenEXR writer keeps them (it drops "radiance:" and "Radiance:" once this plugin is
// catalogued). The names are listed in plugin/README.md.
//
// Writing starts from the original header lines when the spec still has them ("rad:Header", set
// by the reader) and changes only the variables whose attributes no longer agree with those lines,
// so a .hdr -> .exr -> .hdr round trip gives back the header line for line.
#pragma once

#include <OpenImageIO/imageio.h>

#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance_plugin {

// Attribute names this plugin defines (the standard ones are spelled inline in the table).
namespace attr {
constexpr const char* kHeader = "rad:Header";        // every header line, '\n'-separated
constexpr const char* kHistory = "rad:History";      // the command lines and unknown variables
constexpr const char* kWarnings = "rad:Warnings";    // what the header reader ignored, and why
constexpr const char* kFormat = "rad:Format";        // FORMAT= value, e.g. "32-bit_rle_xyze"
constexpr const char* kExposure = "rad:EXPOSURE";    // float, product of the EXPOSURE lines
constexpr const char* kColorcorr = "rad:COLORCORR";  // float[3], per-channel product
constexpr const char* kView = "rad:VIEW";            // the view options, as after "VIEW="
constexpr const char* kProjection = "rad:ViewProjection";          // "perspective", "parallel", ...
constexpr const char* kFieldOfView = "rad:FieldOfView";            // float[2]: -vh, -vv
constexpr const char* kFrame = "rad:FRAME";                        // int
constexpr const char* kResolutionStyle = "rad:ResolutionStyle";    // "right", "left", "compact"
constexpr const char* kWavelengthSplits = "rad:WavelengthSplits";  // float[4], nm
constexpr const char* kBandCentres = "rad:BandCentres";            // float[N], nm
// Render layers and matrices.
constexpr const char* kLayer = "rad:Layer";  // "depth", "normal", "identifier", "zbuffer", "matrix"
constexpr const char* kRefdepth = "rad:REFDEPTH";              // as written, e.g. "1/meter"
constexpr const char* kReferenceDepth = "rad:ReferenceDepth";  // float, its number
constexpr const char* kDepthUnit = "rad:DepthUnit";            // what follows '/', e.g. "meter"
constexpr const char* kIdentifiers = "rad:Identifiers";        // string[N]: index i names the i-th
}  // namespace attr

// What the table reads and writes besides the ImageSpec: the header, the pixel format and the
// EXIF orientation of the stored raster.
struct PictureMetadata {
    radiance::InfoHeader header;
    radiance::PixelFormat format;
    int orientation = 1;
    // How the resolution line was spaced, so a picture written back gets the same line.
    radiance::ResolutionStyle resolution_style = radiance::ResolutionStyle::RightAligned;
};

// Reading: set the attributes of `spec` from the picture's metadata.
void metadata_to_spec(const PictureMetadata& picture, OIIO::ImageSpec* spec);

// Reading a render layer or matrix: the attributes that do not concern colour (orientation, view,
// dates, place, frame, the header lines), from its header and the EXIF orientation of its raster.
void header_metadata_to_spec(const radiance::InfoHeader& header, int orientation,
                             OIIO::ImageSpec* spec);

// Writing a render layer: the header (the rows that concern no colour, and no colour lines) and
// the EXIF orientation from `spec`.
radiance::Status spec_to_layer_header(const OIIO::ImageSpec& spec, radiance::InfoHeader* header,
                                      int* orientation);

// Writing: header and orientation from `spec`; picture->format must already be chosen.
radiance::Status spec_to_metadata(const OIIO::ImageSpec& spec, PictureMetadata* picture);

}  // namespace radiance_plugin
