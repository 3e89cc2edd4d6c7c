// SPDX-License-Identifier: Apache-2.0
#include "oiio_paths.hpp"

#include <OpenImageIO/imageio.h>

namespace bench {
namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

std::unique_ptr<ImageInput> create_input(const OiioTarget& target, std::string* error) {
    auto in = ImageInput::create(target.format);
    if (!in)
        *error =
            "OpenImageIO has no reader named \"" + target.format +
            "\" (for the plugin, OIIO_LIBRARY_PATH must name its directory): " + OIIO::geterror();
    return in;
}

// Open and check it is an RGB picture: the benchmark compares 3-channel float rasters.
bool open_rgb(ImageInput& in, const std::string& path, ImageSpec* spec, std::string* error) {
    if (!in.open(path, *spec)) {
        *error = path + ": " + in.geterror();
        return false;
    }
    if (spec->nchannels < 3) {
        *error = path + ": has " + std::to_string(spec->nchannels) + " channels, not RGB";
        return false;
    }
    return true;
}

}  // namespace

void oiio_use_threads(int threads) {
    OIIO::attribute("threads", threads);
    OIIO::attribute("exr_threads", threads);
}

bool oiio_probe(const OiioTarget& target, const std::string& path, int* width, int* height,
                std::string* error) {
    auto in = create_input(target, error);
    if (!in) return false;
    ImageSpec spec;
    if (!open_rgb(*in, path, &spec, error)) return false;
    *width = spec.width;
    *height = spec.height;
    return true;
}

bool oiio_decode(const OiioTarget& target, const std::string& path, int threads, float* out,
                 size_t floats, std::string* error) {
    auto in = create_input(target, error);
    if (!in) return false;
    in->threads(threads);
    ImageSpec spec;
    if (!open_rgb(*in, path, &spec, error)) return false;
    if (static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) * 3 != floats) {
        *error = path + ": picture size changed between runs";
        return false;
    }
    if (!in->read_image(0, 0, 0, 3, TypeDesc::FLOAT, out)) {
        *error = path + ": " + in->geterror();
        return false;
    }
    in->close();
    return true;
}

bool oiio_encode(const OiioTarget& target, const FloatImage& image, int threads,
                 const std::string& path, std::string* error) {
    auto out = ImageOutput::create(target.format);
    if (!out) {
        *error = "OpenImageIO has no writer named \"" + target.format + "\": " + OIIO::geterror();
        return false;
    }
    out->threads(threads);
    ImageSpec spec(image.width, image.height, 3, target.half ? TypeDesc::HALF : TypeDesc::FLOAT);
    if (!target.compression.empty()) spec.attribute("compression", target.compression);
    if (!out->open(path, spec) || !out->write_image(TypeDesc::FLOAT, image.rgb.data()) ||
        !out->close()) {
        *error = path + ": " + out->geterror();
        return false;
    }
    return true;
}

bool oiio_open_header(const OiioTarget& target, const std::string& path, std::string* error) {
    auto in = create_input(target, error);
    if (!in) return false;
    ImageSpec spec;
    if (!in->open(path, spec)) {
        *error = path + ": " + in->geterror();
        return false;
    }
    in->close();
    return true;
}

}  // namespace bench
