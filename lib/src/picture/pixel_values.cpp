// SPDX-License-Identifier: Apache-2.0
#include "radiance/pixel_values.hpp"

#include <algorithm>
#include <cfloat>

namespace radiance {

std::optional<Chromaticities> pixel_chromaticities(const PixelFormat& format,
                                                   const InfoHeader& header) {
    switch (format.model) {
        case ColourModel::Rgb: return header.primaries().value_or(kStandardPrimaries);
        case ColourModel::Xyz: return kXyzPrimaries;
        case ColourModel::Spectral: break;
    }
    return std::nullopt;
}

std::optional<double> white_luminance(const PixelFormat& format, double exposure) {
    switch (format.model) {
        case ColourModel::Rgb: return kWhiteEfficacy / exposure;
        case ColourModel::Xyz: return 1 / exposure;
        case ColourModel::Spectral: break;
    }
    return std::nullopt;
}

std::optional<double> exposure_for_white_luminance(const PixelFormat& format,
                                                   double white_luminance) {
    switch (format.model) {
        case ColourModel::Rgb: return kWhiteEfficacy / white_luminance;
        case ColourModel::Xyz: return 1 / white_luminance;
        case ColourModel::Spectral: break;
    }
    return std::nullopt;
}

std::vector<float> physical_units_factors(const PixelFormat& format, const InfoHeader& header) {
    std::vector<float> factors;
    for (int c = 0; c < format.channels; ++c) {
        const double corr =
            format.model == ColourModel::Spectral ? 1.0 : header.colorcorr()[size_t(c)];
        factors.push_back(
            static_cast<float>(std::min<double>(1 / (header.exposure() * corr), FLT_MAX)));
    }
    return factors;
}

void scale_channels(const std::vector<float>& factors, float* pixels, size_t pixel_count) {
    const size_t channels = factors.size();
    for (size_t p = 0; p < pixel_count; ++p, pixels += channels)
        for (size_t c = 0; c < channels; ++c) pixels[c] = std::min(pixels[c] * factors[c], FLT_MAX);
}

}  // namespace radiance
