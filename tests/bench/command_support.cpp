// SPDX-License-Identifier: Apache-2.0
#include "command_support.hpp"

#include <sys/stat.h>

#include <cstdio>

#include "library_paths.hpp"

namespace bench {

int report_success(JsonLine* json) {
    json->add("ok", true);
    std::printf("%s\n", json->str().c_str());
    return 0;
}

int report_failure(JsonLine* json, const std::string& error) {
    json->add("ok", false).add("error", error);
    std::printf("%s\n", json->str().c_str());
    return 1;
}

int usage_failure(const char* command, const std::string& error) {
    std::fprintf(stderr, "radiance-bench %s: %s\n", command, error.c_str());
    return 2;
}

bool read_repeat_policy(const Options& options, RepeatPolicy* out, std::string* error) {
    return options.integer("min-runs", out->min_runs, &out->min_runs, error) &&
           options.real("min-seconds", out->min_seconds, &out->min_seconds, error);
}

int64_t file_bytes(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 ? static_cast<int64_t>(st.st_size) : -1;
}

bool probe_picture(const PathSpec& path, const std::string& file, int* width, int* height,
                   std::string* error) {
    return path.library ? library_probe(file, width, height, error)
                        : oiio_probe(path.oiio, file, width, height, error);
}

bool decode_picture(const PathSpec& path, const std::string& file, int threads, float* out,
                    size_t floats, std::string* error) {
    return path.library ? library_decode(file, threads, path.decode_mode, out, floats, error)
                        : oiio_decode(path.oiio, file, threads, out, floats, error);
}

}  // namespace bench
