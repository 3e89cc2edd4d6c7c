// SPDX-License-Identifier: Apache-2.0
#include "radiance/spectral_bands.hpp"

namespace radiance {

std::array<double, 4> wavelength_splits_of(const InfoHeader& header) {
    return header.wavelength_splits().value_or(kDefaultWavelengthSplits);
}

std::vector<double> band_centres(int bands, const std::array<double, 4>& splits) {
    std::vector<double> centres;
    if (bands <= 0) return centres;
    const double step = (splits[3] - splits[0]) / bands;
    for (int i = 0; i < bands; ++i) centres.push_back(splits[0] + (i + 0.5) * step);
    return centres;
}

}  // namespace radiance
