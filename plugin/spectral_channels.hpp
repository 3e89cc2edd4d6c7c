// SPDX-License-Identifier: Apache-2.0
// Channel names for Radiance spectral pictures: one channel per band, named by its centre
// (radiance/spectral_bands.hpp says where the bands lie).
//
// Channel i is named "S<centre>nm" with the centre in
// whole nanometres ("S747nm"), or in tenths written with a 'p' ("S746p7nm") when whole numbers
// would make two names equal. A '.' is never used because OpenEXR reads it as a layer separator.
// OpenEXR also stores channels sorted by name, which puts the bands in the opposite order, so the
// writer orders channels named this way by wavelength again.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace radiance_plugin {

std::vector<std::string> spectral_channel_names(const std::vector<double>& centres);
// The wavelength a channel name of this scheme carries; nullopt for any other name.
std::optional<double> band_wavelength(const std::string& name);

}  // namespace radiance_plugin
