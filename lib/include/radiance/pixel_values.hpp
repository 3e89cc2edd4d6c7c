// SPDX-License-Identifier: Apache-2.0
// What a picture's pixel values mean: the chromaticities of its RGB or XYZ values, and how they
// relate to physical units through its EXPOSURE and COLORCORR.
//
// Radiance's renderers write radiance in W/sr/m2 per channel. A later step that scales the pixels
// (pfilt -e, for one) records its factor in an EXPOSURE line, one that scales the channels unevenly
// in a COLORCORR line, and the products of those lines undo them. Luminance is Y for XYZ pixels and
// 179 lm/W (Radiance's efficacy for its white) times the luminance-weighted sum for RGB ones.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"

namespace radiance {

// Luminous efficacy Radiance assumes for its RGB white, lm/W.
constexpr double kWhiteEfficacy = 179;

// The chromaticities of the pixels: the header's PRIMARIES (Radiance's standard primaries when it
// has none) for RGB pictures, kXyzPrimaries for XYZ pictures whatever PRIMARIES says (Radiance
// ignores it for them); nullopt for spectral pictures, whose bands have no RGB primaries.
std::optional<Chromaticities> pixel_chromaticities(const PixelFormat& format,
                                                   const InfoHeader& header);

// The luminance in cd/m2 of a pixel of value 1 (1 1 1 for RGB, Y = 1 for XYZ) in a picture with
// this EXPOSURE product: 179 / exposure for RGB, 1 / exposure for XYZ; nullopt for spectral.
std::optional<double> white_luminance(const PixelFormat& format, double exposure);
// The EXPOSURE product that gives such a white luminance (the inverse); nullopt for spectral.
std::optional<double> exposure_for_white_luminance(const PixelFormat& format,
                                                   double white_luminance);

// Per channel, what turns decoded values into physical units: 1 / (EXPOSURE product x the
// channel's COLORCORR product), EXPOSURE alone for spectral bands. A factor that would overflow
// (a tiny EXPOSURE) stops at the largest float, so black pixels stay black instead of NaN.
std::vector<float> physical_units_factors(const PixelFormat& format, const InfoHeader& header);

// Multiply each channel of `pixel_count` interleaved pixels by its factor; a product that would
// overflow stops at the largest float.
void scale_channels(const std::vector<float>& factors, float* pixels, size_t pixel_count);

}  // namespace radiance
