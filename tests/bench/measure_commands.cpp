// SPDX-License-Identifier: Apache-2.0
// decode, encode and header: the timed subcommands.
#include <vector>

#include "accuracy.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "earlier_output.hpp"
#include "library_paths.hpp"
#include "oiio_paths.hpp"
#include "verify.hpp"

namespace bench {
namespace {

struct Common {
    PathSpec path;
    RepeatPolicy policy;
    int threads = 1;
};

bool read_common(const Options& options, Common* out, std::string* error) {
    if (!parse_path_spec(options, &out->path, error) ||
        !read_repeat_policy(options, &out->policy, error) ||
        !options.integer("threads", 1, &out->threads, error))
        return false;
    oiio_use_threads(out->threads);
    return true;
}

void add_times(const std::vector<double>& times, int64_t rss_start, JsonLine* json) {
    json->add("times", times).add("rss_start_kib", rss_start).add("rss_peak_kib", peak_rss_kib());
}

}  // namespace

int run_decode(const Options& options) {
    Common common;
    std::string error;
    if (!read_common(options, &common, &error)) return usage_failure("decode", error);
    const std::string input = options.text("input");
    JsonLine json;
    json.add("input_bytes", file_bytes(input));
    int width = 0, height = 0;
    if (!probe_picture(common.path, input, &width, &height, &error))
        return report_failure(&json, error);
    json.add("width", width).add("height", height);

    std::vector<float> out = warmed_buffer(static_cast<size_t>(width) * height * 3);
    const int64_t rss_start = peak_rss_kib();
    const std::vector<double> times = time_runs(
        common.policy,
        [&](std::string* e) {
            return decode_picture(common.path, input, common.threads, out.data(), out.size(), e);
        },
        &error);
    if (times.empty()) return report_failure(&json, error);
    add_times(times, rss_start, &json);

    if (options.has("save")) {
        FloatImage decoded{width, height, std::move(out)};
        if (!save_raw_rgb(options.text("save"), decoded, &error))
            return report_failure(&json, error);
        out = std::move(decoded.rgb);
    }
    if (options.has("exact")) {
        FloatImage exact;
        if (!load_raw_rgb(options.text("exact"), width, height, &exact, &error))
            return report_failure(&json, error);
        add_error_stats(brightest_channel_error(exact.rgb.data(), out.data(), exact.pixel_count()),
                        &json);
    }
    return report_success(&json);
}

int run_encode(const Options& options) {
    Common common;
    std::string error;
    int width = 0, height = 0;
    if (!read_common(options, &common, &error) || !options.integer("width", 0, &width, &error) ||
        !options.integer("height", 0, &height, &error))
        return usage_failure("encode", error);
    if (common.path.library && common.path.decode_mode != radiance::DecodeMode::Radiance)
        return usage_failure("encode", "the library encodes with --path lib");
    const std::string output = options.text("output");
    JsonLine json;
    FloatImage exact;
    if (!load_raw_rgb(options.text("exact"), width, height, &exact, &error))
        return report_failure(&json, error);
    json.add("width", width).add("height", height);

    const int64_t rss_start = peak_rss_kib();
    const std::vector<double> times = time_runs(
        common.policy,
        [&](std::string* e) {
            return common.path.library
                       ? library_encode(exact, common.threads, output, e)
                       : oiio_encode(common.path.oiio, exact, common.threads, output, e);
        },
        &error, [&] { remove_earlier_output(output.c_str()); });
    if (times.empty()) return report_failure(&json, error);
    add_times(times, rss_start, &json);
    json.add("output_bytes", file_bytes(output));
    if (options.has("no-verify")) return report_success(&json);
    if (!verify_encoded(exact, output, common.path.is_openexr(), options.text("reference"), &json,
                        &error))
        return report_failure(&json, error);
    return report_success(&json);
}

int run_header(const Options& options) {
    Common common;
    std::string error;
    if (!read_common(options, &common, &error)) return usage_failure("header", error);
    const std::string input = options.text("input");
    JsonLine json;
    json.add("input_bytes", file_bytes(input));
    const int64_t rss_start = peak_rss_kib();
    const std::vector<double> times = time_runs(
        common.policy,
        [&](std::string* e) {
            return common.path.library ? library_open_header(input, e)
                                       : oiio_open_header(common.path.oiio, input, e);
        },
        &error);
    if (times.empty()) return report_failure(&json, error);
    add_times(times, rss_start, &json);
    return report_success(&json);
}

}  // namespace bench
