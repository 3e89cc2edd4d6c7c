// SPDX-License-Identifier: Apache-2.0
// Spectral pictures as OpenEXR's spectral layout (Fichet, Pacanowski and Wilkie, JCGT 10(3),
// 2021) has them, which pbrt-v4, colour-science and the layout's own library read and write.
//
// Reading names each band "S0.<centre>nm" (unpolarised emissive, the centre with six decimals
// and a comma, since a dot would start an OpenEXR layer) and gives spectral radiance in
// W/(m2 sr nm): Radiance's value divided by the EXPOSURE product and by the width of the
// picture's wavelength range (plugin/README.md says why that width). Writing accepts such
// channels in any order, with any decimals, exponent, SI prefix and unit (m or Hz) the layout
// allows, and stores them as Radiance's bands, longest wavelength first, with the factor undone.
// The plugin's older names ("S747nm", "S746p7nm") are accepted as well; their values were
// Radiance's own and are stored as they are.
#pragma once

#include <OpenImageIO/imageio.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "radiance/info_header.hpp"
#include "radiance/status.hpp"

namespace radiance_plugin {

// The layout's attributes.
namespace layout {
constexpr const char* kVersion = "spectralLayoutVersion";  // "1.0"
constexpr const char* kEmissiveUnits = "emissiveUnits";    // "W.m^-2.sr^-1"
constexpr const char* kExposureValue = "EV";               // float, log2 of the EXPOSURE product
}  // namespace layout

// "S0.550,000000nm" for a band centred at 550 nm.
std::string layout_channel_name(double centre_nm);

// The wavelength in nm of an unpolarised emissive channel of the layout ("S0.<number><unit>");
// nullopt for any other name.
std::optional<double> layout_wavelength(const std::string& name);

// The factor from Radiance's band values to the layout's spectral radiance.
double layout_scale(const std::array<double, 4>& splits, double exposure);

// How a spectral picture is read: its bands in the layout's unit and, with the read hint
// "radiance:spectral_preview", R, G, B channels after them as Radiance's pvalue and ra_rgbe make
// RGB of a spectrum: each the average of the bands whose centres fall between two splits (R from
// l0 to l1, G from l1 to l2, B below l2), of Radiance's values as stored, EXPOSURE included, so
// they show what Radiance displays, in the picture's primaries.
struct SpectralRead {
    int bands = 0;
    float scale = 1;                       // Radiance's value to the layout's unit
    std::vector<int> preview_channel;      // per band: 0 R, 1 G, 2 B; empty without the preview
    std::array<float, 3> preview_bands{};  // bands averaged into each preview channel
    int channels() const { return bands + (preview_channel.empty() ? 0 : 3); }
};
SpectralRead plan_spectral_read(int bands, const radiance::InfoHeader& header, bool preview);

// Reading: channel names and the layout's attributes; with the preview, its primaries too.
void describe_spectral_layout(const SpectralRead& read, const radiance::InfoHeader& header,
                              OIIO::ImageSpec* spec);

// `pixels` pixels of Radiance's values (read.bands each) to the image's (read.channels() each).
// In place when there is no preview (decoded == out).
void spectral_pixels(const SpectralRead& read, const float* decoded, size_t pixels, float* out);

// Writing: what the channels named as spectral bands become.
struct SpectralBands {
    std::vector<int> channels;       // the spec's channel of each band, longest first
    std::array<double, 4> splits{};  // WAVELENGTH_SPLITS for those centres
    std::optional<double> exposure;  // the EXPOSURE product the header gets, when the spec says
    float to_stored = 1;             // multiplies the spec's values to give Radiance's
};

// The bands of a spec whose channels are named as spectral bands; nullopt (and ok) when none is.
// Preview R, G, B and alpha channels are left out; any other channel, polarised or reflective
// components, a band count outside 4..24, and centres that are not equally spaced are refused,
// the message naming the channels or wavelengths.
radiance::Status spectral_bands_of(const OIIO::ImageSpec& spec, std::optional<SpectralBands>* out);

// The spec the metadata table sees for those bands: only the band channels, in stored order,
// with rad:WavelengthSplits and (when the spec gave one) rad:EXPOSURE.
OIIO::ImageSpec spectral_band_spec(const OIIO::ImageSpec& spec, const SpectralBands& bands);

}  // namespace radiance_plugin
