// SPDX-License-Identifier: Apache-2.0
// The radiance-io subcommands. Each lives in its own file and is listed once in main.cpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace radiance::cli {

using Args = std::vector<std::string>;  // the words after the subcommand name

// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the input was bad or an operation failed
constexpr int kExitUsage = 2;    // the command line was wrong

struct Command {
    const char* name;
    const char* usage;    // one line: arguments after the name
    const char* summary;  // one line: what it does
    int (*run)(const Args& args);
};

// Print "radiance-io: message" to stderr and return the exit code (kExitFailure by default).
int fail(const std::string& message, int code = kExitFailure);
// After a failed write: remove what was written to `path` if it is a regular file, so nothing
// partial is left looking complete. Devices and pipes (/dev/full, /dev/stdout) are left alone.
void remove_partial_output(const std::string& path);

// A non-negative decimal count (thread numbers and the like).
bool parse_count(const std::string& text, int* out);

// Print the usage line of the named command to stderr; returns kExitUsage.
int usage_error(const char* command_name, const std::string& message);

// info --json: objects keep their keys in the order written.
using Json = nlohmann::ordered_json;
void print_json(const Json& j);

int run_info(const Args& args);
int run_decode(const Args& args);
int run_encode(const Args& args);
int run_colourspace(const Args& args);
// Octrees (cmd_octree_*.cpp): info on a file identify() calls an octree, and copy.
int run_octree_info(const Args& args);
int run_octree_copy(const Args& args);
#ifdef RADIANCE_HAVE_OCIO
int run_ocio_config(const Args& args);
#endif

}  // namespace radiance::cli
