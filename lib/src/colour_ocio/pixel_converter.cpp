// SPDX-License-Identifier: Apache-2.0
#include <cstdlib>

#include "ocio_colour_space.hpp"
#include "radiance/colour_ocio.hpp"
#include "radiance/colour_space.hpp"

namespace radiance {

using namespace ocio_detail;

struct PixelConverter::Processor {
    OCIO::ConstCPUProcessorRcPtr cpu;
};

PixelConverter::~PixelConverter() = default;

namespace {

std::string config_to_use(const std::string& requested) {
    if (!requested.empty()) return requested;
    const char* env = std::getenv("OCIO");
    return env ? env : "";
}

// The source space's name in `config`, adding the picture's space to it when missing.
Status source_space(OCIO::ConstConfigRcPtr* config, const Chromaticities& from, std::string* name) {
    const auto definition = colour_space_definition_for(from);
    if (!definition)
        return Status::failure(ErrorKind::InvalidArgument,
                               "the picture's chromaticities define no colour space");
    for (const std::string& candidate : {colour_space_for_primaries(from), definition->name}) {
        if ((*config)->getColorSpace(candidate.c_str())) {
            *name = candidate;
            return {};
        }
    }
    auto edited = editable_copy(*config);
    Anchor anchor;
    RADIANCE_TRY(find_anchor(*edited, &anchor));
    edited->addColorSpace(make_colour_space(*definition, anchor, *edited));
    *config = edited;
    *name = definition->name;
    return {};
}

std::optional<Chromaticities> known_primaries(const OCIO::ColorSpace& space) {
    std::vector<std::string> names{space.getName()};
    for (size_t i = 0; i < space.getNumAliases(); ++i) names.push_back(space.getAlias(i));
    return primaries_of_space_named(names);
}

}  // namespace

Status PixelConverter::create(const std::string& config_name, const Chromaticities& from,
                              const std::string& to, std::unique_ptr<PixelConverter>* out) {
    const std::string path = config_to_use(config_name);
    const std::string what = path.empty() ? "radiance config" : path;
    return guard_ocio(what, [&]() -> Status {
        OCIO::ConstConfigRcPtr config;
        RADIANCE_TRY(load_config(path, &config));
        auto target = config->getColorSpace(to.c_str());
        if (!target)
            return Status::failure(ErrorKind::InvalidArgument,
                                   "no colour space '" + to + "' in the config")
                .in_source(what);
        std::string source;
        RADIANCE_TRY(source_space(&config, from, &source).in_source(what));
        std::unique_ptr<PixelConverter> converter(new PixelConverter);
        converter->processor_ = std::make_shared<const Processor>(
            Processor{config->getProcessor(source.c_str(), to.c_str())->getDefaultCPUProcessor()});
        converter->target_name_ = target->getName();
        converter->target_primaries_ = known_primaries(*target);
        *out = std::move(converter);
        return {};
    });
}

std::vector<std::string> config_colour_space_names(const std::string& config_name,
                                                   const std::string& name) {
    const std::string path = config_to_use(config_name);
    std::vector<std::string> names;
    const Status s = guard_ocio(path, [&]() -> Status {
        OCIO::ConstConfigRcPtr config;
        RADIANCE_TRY(load_config(path, &config));
        const auto space = config->getColorSpace(name.c_str());  // roles and aliases too
        if (!space || space->isData()) return {};
        names.push_back(space->getName());
        for (size_t i = 0; i < space->getNumAliases(); ++i) names.push_back(space->getAlias(i));
        return {};
    });
    return s.ok() ? names : std::vector<std::string>();
}

void PixelConverter::apply(float* pixels, int64_t pixel_count, int channels) const {
    if (channels < 3 || pixel_count <= 0) return;
    OCIO::PackedImageDesc image(pixels, static_cast<long>(pixel_count), 1,
                                OCIO::CHANNEL_ORDERING_RGB, OCIO::BIT_DEPTH_F32, sizeof(float),
                                static_cast<ptrdiff_t>(channels * sizeof(float)), OCIO::AutoStride);
    processor_->cpu->apply(image);
}

}  // namespace radiance
