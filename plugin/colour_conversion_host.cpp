// SPDX-License-Identifier: Apache-2.0
// The read hint's conversion with the host's OpenColorIO, through OpenImageIO 3.x's ColorConfig:
// the OCIO inside libOpenImageIO, with its built-in configs (ocio://default, the studio config).
//
// ColorConfig cannot add a colour space to a config, so a picture whose space the config lacks
// (Radiance's RGB in ocio://default) converts in two steps: a matrix computed here from the
// chromaticities takes its pixels to an anchor space the config has (anchor_spaces(): the
// aces_interchange role, CIE XYZ-D65, linear Rec.709), then the config's own processor takes them
// from the anchor to the target.
#include <OpenImageIO/color.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <vector>

#include "colour_conversion.hpp"
#include "radiance/colour_catalog.hpp"
#include "radiance/colour_space.hpp"
#include "radiance_ocio_config.hpp"

namespace radiance_plugin {
namespace {

using radiance::ErrorKind;
using radiance::Status;
using ConfigHandle = std::shared_ptr<const OIIO::ColorConfig>;

// "2.5": the OpenColorIO inside the host's libOpenImageIO.
std::string host_ocio_version() {
    const int hex = OIIO::ColorConfig::OpenColorIO_version_hex();
    return std::to_string(hex >> 24) + "." + std::to_string((hex >> 16) & 0xff);
}

Status config_failure(const std::string& what, const std::string& message) {
    return Status::failure(
        ErrorKind::InvalidArgument,
        what + ": OpenColorIO " + host_ocio_version() + " (OpenImageIO's): " + message);
}

// ColorConfig reads a config only once it is first asked something, and only from a file or an
// ocio:// URI; ask, so that a failure shows here and the file may go.
Status load(const std::string& path, const std::string& what, ConfigHandle* out) {
    auto config = std::make_shared<OIIO::ColorConfig>(path);
    if (config->getNumColorSpaces() <= 0 || config->has_error())
        return config_failure(
            what, config->has_error() ? config->geterror() : "the config has no colour spaces");
    *out = std::move(config);
    return {};
}

// The project's config, carried in the plugin as text (plugin/ocio/radiance.ocio), through a
// private temporary file that is removed as soon as OCIO has read it.
Status load_project_config(ConfigHandle* out) {
    const char* tmpdir = std::getenv("TMPDIR");
    std::string pattern =
        std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/radiance-oiio-XXXXXX.ocio";
    std::vector<char> path(pattern.begin(), pattern.end());
    path.push_back('\0');
    const int fd = mkstemps(path.data(), 5);
    if (fd < 0)
        return Status::failure(ErrorKind::Io, pattern +
                                                  ": cannot write the project's OCIO config "
                                                  "for OpenImageIO to read: " +
                                                  std::strerror(errno));
    ::close(fd);
    std::ofstream file(path.data(), std::ios::binary);
    file.write(kRadianceOcioConfig, sizeof(kRadianceOcioConfig) - 1);
    file.close();
    Status s =
        file ? load(path.data(), "radiance config", out)
             : Status::failure(ErrorKind::Io, std::string(path.data()) +
                                                  ": writing the project's OCIO config failed");
    ::unlink(path.data());
    return s;
}

// One ColorConfig per config for the process: loading parses the whole config (the built-in ones
// are large) and a ColorConfig may be shared between threads. The map is never destroyed, so a
// reader closed during the host's exit finds it intact.
Status host_config(const std::string& path, ConfigHandle* out) {
    static std::mutex mutex;
    static auto* configs = new std::map<std::string, ConfigHandle>;
    std::lock_guard<std::mutex> lock(mutex);
    if (auto found = configs->find(path); found != configs->end()) {
        *out = found->second;
        return {};
    }
    RADIANCE_TRY(path.empty() ? load_project_config(out) : load(path, path, out));
    (*configs)[path] = *out;
    return {};
}

class HostConversion final : public ColourConversion {
public:
    // Picture -> anchor, applied before the processor; nullopt when the config has the picture's
    // own space.
    std::optional<radiance::Matrix3> matrix;
    OIIO::ColorProcessorHandle processor;  // null when the source already is the target
    ConfigHandle config;                   // keeps the processor's config alive

    void set_target(std::string name, std::optional<radiance::Chromaticities> primaries) {
        target_name_ = std::move(name);
        target_primaries_ = primaries;
    }

    void apply(float* pixels, int64_t pixel_count, int channels) const override {
        if (channels < 3 || pixel_count <= 0) return;
        if (matrix) {
            const radiance::Matrix3& m = *matrix;
            for (int64_t i = 0; i < pixel_count; ++i) {
                float* p = pixels + i * channels;
                const double r = p[0], g = p[1], b = p[2];
                p[0] = static_cast<float>(m[0] * r + m[1] * g + m[2] * b);
                p[1] = static_cast<float>(m[3] * r + m[4] * g + m[5] * b);
                p[2] = static_cast<float>(m[6] * r + m[7] * g + m[8] * b);
            }
        }
        if (!processor) return;
        // ColorProcessor::apply counts pixels in int: convert in runs it can take.
        const int64_t run = int64_t(1) << 24;
        const OIIO::stride_t pixel_stride = channels * OIIO::stride_t(sizeof(float));
        for (int64_t first = 0; first < pixel_count; first += run) {
            const int n = static_cast<int>(std::min(run, pixel_count - first));
            processor->apply(pixels + first * channels, n, 1, 3, sizeof(float), pixel_stride,
                             pixel_stride * n);
        }
    }
};

// A config may give an anchor's name to data, not colour (ColorConfig::isData is 3.1+; in 3.0 the
// names are taken for what configs use them for).
bool is_data(const OIIO::ColorConfig& config, const char* name) {
#if OIIO_VERSION >= OIIO_MAKE_VERSION(3, 1, 0)
    return config.isData(name);
#else
    (void)config;
    (void)name;
    return false;
#endif
}

// The config's name for the picture's own space (the project's config has Radiance's, and so has
// a config that radiance-io ocio-config extended); "" when it has none.
std::string own_space(const OIIO::ColorConfig& config,
                      const radiance::ColourSpaceDefinition& definition) {
    if (config.getColorSpaceIndex(definition.name) >= 0) return definition.name;
    for (const auto& alias : definition.aliases)
        if (config.getColorSpaceIndex(alias) >= 0) return alias;
    return "";
}

}  // namespace

std::vector<std::string> active_config_names(const std::string& name) {
    const char* env = std::getenv("OCIO");
    ConfigHandle handle;
    if (!host_config(env ? env : "", &handle).ok()) return {};
    const OIIO::ColorConfig& config = *handle;
    if (config.getColorSpaceIndex(name) < 0) return {};
    const std::string space(config.resolve(name));
    if (is_data(config, space.c_str())) return {};
    std::vector<std::string> names{space};
    for (const auto& alias : config.getAliases(space)) names.push_back(alias);
    return names;
}

Status make_colour_conversion(const std::string& config_name, const radiance::Chromaticities& from,
                              const std::string& to, std::unique_ptr<const ColourConversion>* out) {
    std::string path = config_name;
    if (path.empty())
        if (const char* env = std::getenv("OCIO")) path = env;
    const std::string what = path.empty() ? "radiance config" : path;
    auto conversion = std::make_unique<HostConversion>();
    RADIANCE_TRY(host_config(path, &conversion->config));
    const OIIO::ColorConfig& config = *conversion->config;
    if (config.getColorSpaceIndex(to) < 0)
        return Status::failure(ErrorKind::InvalidArgument,
                               "no colour space '" + to + "' in the config")
            .in_source(what);
    const std::string target(config.resolve(to));

    const auto definition = radiance::colour_space_definition_for(from);
    if (!definition)
        return Status::failure(ErrorKind::InvalidArgument,
                               "the picture's chromaticities define no colour space");
    std::string source = own_space(config, *definition);
    for (const radiance::AnchorSpace& anchor : radiance::anchor_spaces()) {
        if (!source.empty()) break;
        if (config.getColorSpaceIndex(anchor.name) < 0 || is_data(config, anchor.name)) continue;
        source = std::string(config.resolve(anchor.name));
        conversion->matrix = radiance::matrix_to_anchor(from, anchor);
    }
    if (source.empty())
        return Status::failure(ErrorKind::Unsupported,
                               "the config has no colour space to convert the picture's through "
                               "(it needs an aces_interchange role, lin_ciexyzd65_scene or "
                               "lin_rec709)")
            .in_source(what);
    if (std::string(config.resolve(source)) != target) {
        conversion->processor = config.createColorProcessor(source, target);
        if (!conversion->processor)
            return config_failure(what, "no conversion from '" + source + "' to '" + target +
                                            "': " + config.geterror());
    }

    std::vector<std::string> names{target};
    for (const auto& alias : config.getAliases(target)) names.push_back(alias);
    conversion->set_target(target, radiance::primaries_of_space_named(names));
    *out = std::move(conversion);
    return {};
}

}  // namespace radiance_plugin
