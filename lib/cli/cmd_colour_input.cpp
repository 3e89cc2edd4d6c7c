// SPDX-License-Identifier: Apache-2.0
#include "cmd_colour_input.hpp"

#include <cmath>
#include <cstdlib>

#include "radiance/picture_reader.hpp"
#include "radiance/pixel_values.hpp"

namespace radiance::cli {

Status picture_chromaticities(const std::string& path, Chromaticities* out) {
    std::unique_ptr<PictureReader> reader;
    RADIANCE_TRY(PictureReader::open_file(path, ReaderOptions{}, &reader));
    const auto chromaticities = pixel_chromaticities(reader->format(), reader->header());
    if (!chromaticities)
        return Status::failure(
                   ErrorKind::Unsupported,
                   "a spectral picture has no RGB colour space; convert it to RGB first")
            .in_source(path);
    *out = *chromaticities;
    return {};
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
