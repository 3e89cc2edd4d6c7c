// SPDX-License-Identifier: Apache-2.0
#include "cmd_colour_input.hpp"

#include <cmath>
#include <cstdlib>

#include "radiance/picture_reader.hpp"

namespace radiance::cli {

Status picture_chromaticities(const std::string& path, Chromaticities* out) {
    std::unique_ptr<PictureReader> reader;
    RADIANCE_TRY(PictureReader::open_file(path, ReaderOptions{}, &reader));
    switch (reader->format().model) {
        case ColourModel::Xyz:
            // XYZE pixels are CIE XYZ whatever PRIMARIES says (Radiance ignores it for them).
            *out = kXyzPrimaries;
            return {};
        case ColourModel::Rgb:
            *out = reader->header().primaries().value_or(kStandardPrimaries);
            return {};
        case ColourModel::Spectral: break;
    }
    return Status::failure(ErrorKind::Unsupported,
                           "a spectral picture has no RGB colour space; convert it to RGB first")
        .in_source(path);
}

bool parse_chromaticities(const Args& args, size_t first, Chromaticities* out) {
    if (args.size() < first + out->size()) return false;
    for (size_t i = 0; i < out->size(); ++i) {
        const std::string& word = args[first + i];
        char* end = nullptr;
        (*out)[i] = std::strtod(word.c_str(), &end);
        if (word.empty() || *end != '\0' || !std::isfinite((*out)[i])) return false;
    }
    return true;
}

}  // namespace radiance::cli
