// Channel names for Radiance spectral pictures: one channel per band, named by its centre.
//
// Radiance divides the range WAVELENGTH_SPLITS[0] .. WAVELENGTH_SPLITS[3] (long to short) into
// NCOMP equal bands, stored in that order. Channel i is named "S<centre>nm" with the centre rounded
// to whole nanometres ("S747nm"); when rounding would make two names equal the band index is
// added ("B00_747nm"). A '.' is never used because OpenEXR reads it as a layer separator.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace radiance_plugin {

// The splits Radiance assumes when a spectral picture has no WAVELENGTH_SPLITS line.
constexpr std::array<double, 4> kDefaultWavelengthSplits{780, 588, 480, 380};

std::vector<double> band_centres(int bands, const std::array<double, 4>& splits);
std::vector<std::string> spectral_channel_names(const std::vector<double>& centres);

}  // namespace radiance_plugin
