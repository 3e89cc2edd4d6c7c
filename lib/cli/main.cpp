// SPDX-License-Identifier: Apache-2.0
// radiance-io: read, write and inspect Radiance pictures, octrees, render layers and matrices from
// the command line.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>

#include <sys/stat.h>

#include "commands.hpp"
#include "radiance/version.hpp"

namespace radiance::cli {

int fail(const std::string& message, int code) {
    std::fprintf(stderr, "radiance-io: %s\n", message.c_str());
    return code;
}

void remove_partial_output(const std::string& path) {
    struct stat st {};
    if (lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(path.c_str());
}

CLI::Validator decimal(long min, long max) {
    const std::string range = max == INT32_MAX ? "at least " + std::to_string(min)
                                               : std::to_string(min) + " to " + std::to_string(max);
    return CLI::Validator(
        [min, max, range](std::string& text) -> std::string {
            char* end = nullptr;
            const long v = std::strtol(text.c_str(), &end, 10);
            if (text.empty() || *end || v < min || v > max)
                return "takes a whole number, " + range + ", not \"" + text + "\"";
            text = std::to_string(v);
            return {};
        },
        range);
}

int usage_error(const char* command_name, const std::string& message) {
    const std::string program =
        command_name ? std::string("radiance-io ") + command_name : std::string("radiance-io");
    std::fprintf(stderr, "%s: %s\nRun \"%s --help\" for its usage.\n", program.c_str(),
                 message.c_str(), program.c_str());
    return kExitUsage;
}

namespace {

// CLI11 reports a missing argument before a word it does not know; the unknown word is the likelier
// mistake, so it is the one named.
std::string parse_error_message(const CLI::App& parser, const CLI::ParseError& e) {
    const std::vector<std::string> unknown = parser.remaining();
    if (unknown.empty()) return e.what();
    const std::string& word = unknown.front();
    return (word.size() > 1 && word[0] == '-' ? "unknown option " : "unexpected argument ") + word;
}

}  // namespace
}  // namespace radiance::cli

int main(int argc, char** argv) {
    using namespace radiance::cli;
    CLI::App program(
        "Read, write and inspect Radiance pictures, octrees, render layers and matrices.",
        "radiance-io");
    program.set_version_flag("--version", std::string("radiance-io ") + radiance::version(),
                             "Print the version and exit");
    program.require_subcommand(1);
    // An option given twice takes its last value (--header collects them all).
    program.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    const Command commands[] = {
        info_command(program),        decode_command(program),      encode_command(program),
        colourspace_command(program), octree_copy_command(program),
#ifdef RADIANCE_HAVE_OCIO
        ocio_config_command(program),
#endif
    };
    // After the commands, which would otherwise inherit them. --help-all is what the manual page is
    // made from (lib/cli/CMakeLists.txt), so it holds every command's arguments and options.
    program.set_help_all_flag("--help-all", "Print the help of every command and exit");
    program.footer("Run \"radiance-io COMMAND --help\" for a command's arguments and options.");
    if (argc < 2) {
        std::cerr << program.help();
        return kExitUsage;
    }
    try {
        program.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return program.exit(e);  // --help, --version: on stdout
        const std::vector<CLI::App*> chosen = program.get_subcommands();
        if (!chosen.empty())
            return usage_error(chosen[0]->get_name().c_str(), parse_error_message(*chosen[0], e));
        if (argv[1][0] != '-')
            return usage_error(nullptr, std::string("unknown command \"") + argv[1] + "\"");
        return usage_error(nullptr, parse_error_message(program, e));
    }
    // A reader that has gone away (`radiance-io decode x.hdr - | head`) should give a write error
    // ("Broken pipe") and exit status 1, not a silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    const Args words(argv + 2, argv + argc);
    for (const Command& command : commands) {
        if (!command.parser->parsed()) continue;
        try {
            return command.run(words);
        } catch (const std::bad_alloc&) {
            std::string line = command.parser->get_name();
            for (const std::string& w : words) line += " " + w;
            return fail(line + ": out of memory");
        }
    }
    return kExitUsage;  // require_subcommand(1) leaves no way here
}
