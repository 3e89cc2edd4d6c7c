// SPDX-License-Identifier: Apache-2.0
#include <cstring>

#include "radiance/pixel_codec.hpp"

namespace radiance {

const char* PixelFormat::format_name() const {
    switch (model) {
        case ColourModel::Rgb: return "32-bit_rle_rgbe";
        case ColourModel::Xyz: return "32-bit_rle_xyze";
        case ColourModel::Spectral: return "Radiance_spectra";
    }
    return "";
}

Status pixel_format_from_header(const InfoHeader& header, PixelFormat* out) {
    const std::string& name = header.format();
    PixelFormat f;
    if (!header.has_format() || name == "32-bit_rle_rgbe") {
        f = {ColourModel::Rgb, 3};  // Radiance takes a missing FORMAT as RGBE
    } else if (name == "32-bit_rle_xyze") {
        f = {ColourModel::Xyz, 3};
    } else if (name == "Radiance_spectra" || name == "Radiance_rle_spectra") {
        // Radiance_rle_spectra: the name used by development builds for a few days in 2023-11.
        if (!header.ncomp())
            return Status::failure(ErrorKind::BadFormat, "spectral picture without NCOMP");
        const int n = *header.ncomp();
        if (n < kMinSpectralChannels || n > kMaxSpectralChannels)
            return Status::failure(ErrorKind::BadFormat,
                                   "NCOMP=" + std::to_string(n) +
                                       " out of range (spectral pictures have " +
                                       std::to_string(kMinSpectralChannels) + " to " +
                                       std::to_string(kMaxSpectralChannels) + " components)");
        f = {ColourModel::Spectral, n};
    } else {
        return Status::failure(ErrorKind::BadFormat,
                               "unknown FORMAT=" + name + " (not a Radiance picture)");
    }
    *out = f;
    return {};
}

}  // namespace radiance
