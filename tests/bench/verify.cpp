// SPDX-License-Identifier: Apache-2.0
#include "verify.hpp"

#include <cstring>
#include <vector>

#include "library_paths.hpp"
#include "oiio_paths.hpp"
#include "radiance/pixel_codec.hpp"

namespace bench {
namespace {

bool same_size(const FloatImage& exact, int width, int height, const std::string& path,
               std::string* error) {
    if (width == exact.width && height == exact.height) return true;
    *error = path + ": is " + std::to_string(width) + "x" + std::to_string(height) + ", expected " +
             std::to_string(exact.width) + "x" + std::to_string(exact.height);
    return false;
}

int64_t differing_pixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int64_t n = 0;
    for (size_t i = 0; i + 4 <= a.size(); i += 4) n += std::memcmp(&a[i], &b[i], 4) != 0;
    return n;
}

}  // namespace

void add_error_stats(const ErrorStats& stats, JsonLine* json) {
    json->add("err_max", stats.max_abs_relative)
        .add("err_mean", stats.mean_abs_relative)
        .add("err_bias", stats.bias)
        .add("err_pixels", stats.pixels)
        .add("err_black", stats.black);
}

bool verify_encoded(const FloatImage& exact, const std::string& path, bool is_openexr,
                    const std::string& reference, JsonLine* json, std::string* error) {
    std::vector<float> decoded(exact.rgb.size());
    if (is_openexr) {
        int width = 0, height = 0;
        if (!oiio_probe({"openexr", "", false}, path, &width, &height, error) ||
            !same_size(exact, width, height, path, error) ||
            !oiio_decode({"openexr", "", false}, path, 1, decoded.data(), decoded.size(), error))
            return false;
    } else {
        int width = 0, height = 0;
        std::vector<uint8_t> rgbe;
        if (!library_read_rgbe(path, &width, &height, &rgbe, error) ||
            !same_size(exact, width, height, path, error))
            return false;
        radiance::decode_pixels(rgbe.data(), exact.pixel_count(), 3, decoded.data(),
                                radiance::DecodeMode::Radiance);
        if (!reference.empty()) {
            int ref_width = 0, ref_height = 0;
            std::vector<uint8_t> ref;
            if (!library_read_rgbe(reference, &ref_width, &ref_height, &ref, error) ||
                !same_size(exact, ref_width, ref_height, reference, error))
                return false;
            json->add("pixels_differing_from_reference", differing_pixels(rgbe, ref));
            std::vector<uint8_t> records, ref_records;
            if (!library_read_scanline_records(path, &records, error) ||
                !library_read_scanline_records(reference, &ref_records, error))
                return false;
            json->add("records_identical_to_reference", records == ref_records);
        }
    }
    add_error_stats(brightest_channel_error(exact.rgb.data(), decoded.data(), exact.pixel_count()),
                    json);
    return true;
}

}  // namespace bench
