// SPDX-License-Identifier: Apache-2.0
// The read hint's conversion with the library's PixelConverter (builds for OpenImageIO 2.4, whose
// own OpenColorIO is the one the library links).
#include "colour_conversion.hpp"
#include "radiance/colour_ocio.hpp"

namespace radiance_plugin {
namespace {

class LinkedConversion final : public ColourConversion {
public:
    explicit LinkedConversion(std::unique_ptr<radiance::PixelConverter> converter)
        : converter_(std::move(converter)) {
        target_name_ = converter_->target_name();
        target_primaries_ = converter_->target_primaries();
    }
    void apply(float* pixels, int64_t pixel_count, int channels) const override {
        converter_->apply(pixels, pixel_count, channels);
    }

private:
    std::unique_ptr<radiance::PixelConverter> converter_;
};

}  // namespace

radiance::Status make_colour_conversion(const std::string& config,
                                        const radiance::Chromaticities& from, const std::string& to,
                                        std::unique_ptr<const ColourConversion>* out) {
    std::unique_ptr<radiance::PixelConverter> converter;
    RADIANCE_TRY(radiance::PixelConverter::create(config, from, to, &converter));
    *out = std::make_unique<LinkedConversion>(std::move(converter));
    return {};
}

std::vector<std::string> active_config_names(const std::string& name) {
    return radiance::config_colour_space_names("", name);
}

}  // namespace radiance_plugin
