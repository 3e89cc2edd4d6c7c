// SPDX-License-Identifier: Apache-2.0
#include <cstring>

#include "radiance/file_kind.hpp"
#include "radiance/pixel_codec.hpp"

namespace radiance {

const char* PixelFormat::format_name() const {
    switch (model) {
        case ColourModel::Rgb: return kRgbeFormat;
        case ColourModel::Xyz: return kXyzeFormat;
        case ColourModel::Spectral: return kSpectralFormat;
    }
    return "";
}

Status pixel_format_from_header(const InfoHeader& header, PixelFormat* out) {
    const std::string& name = header.format();
    PixelFormat f;
    if (!header.has_format() || name == kRgbeFormat) {
        f = {ColourModel::Rgb, 3};  // Radiance takes a missing FORMAT as RGBE
    } else if (name == kXyzeFormat) {
        f = {ColourModel::Xyz, 3};
    } else if (name == kSpectralFormat || name == kSpectralFormatDevelopment) {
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
    } else if (const auto kind = kind_of_format(name)) {
        return Status::failure(ErrorKind::BadFormat, "not a Radiance picture (FORMAT=" + name +
                                                         ": " + describe_kind(*kind) + ")");
    } else {
        return Status::failure(ErrorKind::BadFormat,
                               "unknown FORMAT=" + name + " (not a Radiance picture)");
    }
    *out = f;
    return {};
}

}  // namespace radiance
