// SPDX-License-Identifier: Apache-2.0
// The radiance-io subcommands. Each lives in its own file, where it declares its arguments to the
// program's CLI11 parser, and is listed once in main.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

namespace radiance::cli {

using Args = std::vector<std::string>;  // the words after the subcommand name

// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the input was bad or an operation failed
constexpr int kExitUsage = 2;    // the command line was wrong

// A subcommand: its parser, a subcommand of the program's, and what runs it once the command line
// has parsed. `run` gets the words after the name, for the history line a written file records.
struct Command {
    CLI::App* parser;
    std::function<int(const Args& words)> run;
};

Command info_command(CLI::App& program);
Command decode_command(CLI::App& program);
Command encode_command(CLI::App& program);
Command colourspace_command(CLI::App& program);
Command octree_copy_command(CLI::App& program);
#ifdef RADIANCE_HAVE_OCIO
Command ocio_config_command(CLI::App& program);
#endif

// info on a file identify() calls an octree (cmd_octree_info.cpp).
int run_octree_info(const std::string& path, bool json);

// info --json: objects keep their keys in the order written.
using Json = nlohmann::ordered_json;
void print_json(const Json& j);

// Print "radiance-io: message" to stderr and return the exit code (kExitFailure by default).
int fail(const std::string& message, int code = kExitFailure);
// After a failed write: remove what was written to `path` if it is a regular file, so nothing
// partial is left looking complete. Devices and pipes (/dev/full, /dev/stdout) are left alone.
void remove_partial_output(const std::string& path);

// For an integer option or argument: a decimal number in [min, max], rewritten in plain form for
// CLI11, which on its own would read "010" as octal and "0x10" as hexadecimal.
CLI::Validator decimal(long min, long max);

// A command line that parsed but makes no sense: "radiance-io COMMAND: message" and where to find
// the usage, on stderr; returns kExitUsage. A null command is the program itself.
int usage_error(const char* command_name, const std::string& message);

}  // namespace radiance::cli
