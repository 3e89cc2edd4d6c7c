// SPDX-License-Identifier: Apache-2.0
// What the subcommands share: reporting, repetition options, and dispatch on the path.
#pragma once

#include <cstdint>
#include <string>

#include "json_line.hpp"
#include "options.hpp"
#include "path_spec.hpp"
#include "timing.hpp"

namespace bench {

// Print the JSON line with "ok": true/false (and the error) and return the exit status.
int report_success(JsonLine* json);
int report_failure(JsonLine* json, const std::string& error);
// A malformed command line: message on standard error, exit status 2.
int usage_failure(const char* command, const std::string& error);

bool read_repeat_policy(const Options& options, RepeatPolicy* out, std::string* error);
int64_t file_bytes(const std::string& path);  // -1 when it cannot be read

// Picture size as the path itself sees it.
bool probe_picture(const PathSpec& path, const std::string& file, int* width, int* height,
                   std::string* error);
// One whole-file decode into out (width * height * 3 floats).
bool decode_picture(const PathSpec& path, const std::string& file, int threads, float* out,
                    size_t floats, std::string* error);

}  // namespace bench
