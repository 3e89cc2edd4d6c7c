// SPDX-License-Identifier: Apache-2.0
// The wavelengths of Radiance's spectral data (spectral pictures, spectral matrices).
//
// WAVELENGTH_SPLITS gives four wavelengths in nm, longest first: the range's long end, the
// red/green and green/blue splits, the short end. NCOMP equal bands divide the range from the long
// end to the short end, band 0 the longest.
#pragma once

#include <array>
#include <vector>

#include "radiance/info_header.hpp"

namespace radiance {

// The header's WAVELENGTH_SPLITS, or Radiance's default without one (kDefaultWavelengthSplits,
// in info_header.hpp).
std::array<double, 4> wavelength_splits_of(const InfoHeader& header);

// The centre wavelength of each of `bands` bands, in stored order (band 0 first); none for
// bands <= 0.
std::vector<double> band_centres(int bands, const std::array<double, 4>& splits);

}  // namespace radiance
