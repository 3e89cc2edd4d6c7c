// SPDX-License-Identifier: Apache-2.0
// check and exr-to-raw: the untimed helpers the driver needs around other programs.
#include <cmath>

#include "accuracy.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "oiio_paths.hpp"
#include "verify.hpp"

namespace bench {

int run_check(const Options& options) {
    std::string error;
    int width = 0, height = 0;
    if (!options.integer("width", 0, &width, &error) ||
        !options.integer("height", 0, &height, &error))
        return usage_failure("check", error);
    JsonLine json;
    FloatImage exact;
    if (!load_raw_rgb(options.text("exact"), width, height, &exact, &error))
        return report_failure(&json, error);
    if (options.has("decoded")) {
        FloatImage decoded;
        if (!load_raw_rgb(options.text("decoded"), width, height, &decoded, &error))
            return report_failure(&json, error);
        add_error_stats(
            brightest_channel_error(exact.rgb.data(), decoded.rgb.data(), exact.pixel_count()),
            &json);
    } else if (options.has("picture")) {
        if (!verify_encoded(exact, options.text("picture"), false, options.text("reference"), &json,
                            &error))
            return report_failure(&json, error);
    } else {
        return usage_failure("check", "needs --decoded or --picture");
    }
    return report_success(&json);
}

// The photo's pixels as exact values for an RGBE encoder: the first three channels, with what RGBE
// cannot hold (negative, NaN, infinite) replaced by 0 and counted.
int run_exr_to_raw(const Options& options) {
    const std::string input = options.text("input");
    std::string error;
    JsonLine json;
    const OiioTarget exr{"openexr", "", false};
    FloatImage image;
    if (!oiio_probe(exr, input, &image.width, &image.height, &error))
        return report_failure(&json, error);
    image.rgb.assign(image.pixel_count() * 3, 0.0f);
    if (!oiio_decode(exr, input, 1, image.rgb.data(), image.rgb.size(), &error))
        return report_failure(&json, error);
    int64_t replaced = 0;
    for (float& v : image.rgb) {
        if (!(std::isfinite(v) && v >= 0)) {
            v = 0;
            ++replaced;
        }
    }
    if (!save_raw_rgb(options.text("output"), image, &error)) return report_failure(&json, error);
    json.add("width", image.width).add("height", image.height).add("replaced_values", replaced);
    return report_success(&json);
}

}  // namespace bench
