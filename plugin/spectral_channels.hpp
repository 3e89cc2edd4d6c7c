// SPDX-License-Identifier: Apache-2.0
// The channel names this plugin gave Radiance's spectral bands before it used OpenEXR's spectral
// layout (spectral_layout.hpp); EXRs it wrote then still carry them, so they are still read.
// radiance/spectral_bands.hpp says where the bands lie.
//
// The older names are "S<centre>nm" with the centre in whole nanometres ("S747nm"), or in tenths
// written with a 'p' ("S746p7nm").
#pragma once

#include <optional>
#include <string>

namespace radiance_plugin {

// The wavelength a channel name of this scheme carries; nullopt for any other name.
std::optional<double> band_wavelength(const std::string& name);

}  // namespace radiance_plugin
