// SPDX-License-Identifier: Apache-2.0
// Which channels of an image a Radiance picture stores, and which ones it has to leave out.
//
// A picture holds three colour channels (RGB or CIE XYZ) or 4 to 24 spectral bands, nothing else.
// Like OIIO's own writer path for formats with three channels ("saving only R,G,B"), the writer
// keeps the colour channels of a richer image and leaves out the rest (alpha, depth, AOVs), and
// names what it left out; an image with fewer than three usable channels is refused.
#pragma once

#include <OpenImageIO/imageio.h>

#include <optional>
#include <string>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "radiance/status.hpp"
#include "spectral_layout.hpp"

namespace radiance_plugin {

struct ChannelSelection {
    radiance::PixelFormat format;
    // The spec's channel for each stored channel, in stored order (R G B, X Y Z, or the bands from
    // the longest wavelength on, Radiance's order).
    std::vector<int> stored;
    // The names of the spec's channels that are not stored, in the spec's order.
    std::vector<std::string> dropped;
    // Set when the channels are named as spectral bands (spectral_layout.hpp).
    std::optional<SpectralBands> named_bands;

    // True when `stored` is every channel of a spec of `nchannels` channels in its own order.
    bool stores_all_in_order(int nchannels) const;
};

// The channels to store, by this rule:
// - channels named as spectral bands: those bands (spectral_bands_of says which names and what
//   it refuses), longest wavelength first;
// - unnamed spectral bands (the spec has rad:WavelengthSplits or rad:Format=Radiance_spectra, and
//   4 to 24 channels other than alpha): those, as they come;
// - otherwise R, G, B when the spec has channels of those names, else X, Y, Z, else the first
//   three channels other than alpha; XYZ when the chromaticities are the XYZ set (or, without
//   chromaticities, rad:Format says XYZE, or the channels were X, Y, Z).
// Fails, naming `where` (the file and subimage) and what to do instead, when no such channels
// exist (one or two channels, a spectral spec with more than 24 bands).
radiance::Status select_channels(const OIIO::ImageSpec& spec, const std::string& where,
                                 ChannelSelection* out);

// "R, G, B": names joined for a message.
std::string channel_list(const std::vector<std::string>& names);

}  // namespace radiance_plugin
