// SPDX-License-Identifier: Apache-2.0
// radiance-io: read, write and inspect Radiance pictures and octrees from the command line.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <new>

#include <sys/stat.h>

#include "commands.hpp"
#include "radiance/version.hpp"

namespace radiance::cli {
namespace {

const Command kCommands[] = {
    {"info", "FILE [--json]", "describe a picture or octree: format, size, orientation, header",
     run_info},
    {"decode", "PICTURE OUT.f32 [--no-offset] [--threads N]",
     "write the pixels as little-endian float32 in file order (as pvalue -h -H -df does)",
     run_decode},
    {"encode",
     "IN.f32 WIDTH HEIGHT OUT.hdr [--xyze | --spectral N] [--resolution \"-Y +X\"] "
     "[--min-rle N] [--threads N] [--header LINE]...",
     "write float32 pixels (file order) as a Radiance picture", run_encode},
    {"colourspace", "PICTURE | RX RY GX GY BX BY WX WY",
     "the OCIO colour space name and the RGB->XYZ / Rec.709 matrices of a picture's primaries",
     run_colourspace},
    {"octree-copy", "IN.oct OUT.oct [--frozen] [--prune]",
     "copy an octree as oconv writes it; --frozen embeds its scene, --prune drops unused modifiers",
     run_octree_copy},
#ifdef RADIANCE_HAVE_OCIO
    {"ocio-config",
     "[--base CONFIG] [--add NAME | --add-picture PICTURE | --add-primaries RX..WY]... [-o OUT]",
     "write the project's OCIO config, or CONFIG extended with Radiance's colour spaces",
     run_ocio_config},
#endif
};

const Command* find_command(const char* name) {
    for (const Command& c : kCommands)
        if (std::strcmp(c.name, name) == 0) return &c;
    return nullptr;
}

void print_usage(std::FILE* to) {
    std::fprintf(to,
                 "usage: radiance-io COMMAND ARGS...\n       radiance-io --version\n\ncommands:\n");
    for (const Command& c : kCommands)
        std::fprintf(to, "  %s %s\n      %s\n", c.name, c.usage, c.summary);
}

}  // namespace

int fail(const std::string& message, int code) {
    std::fprintf(stderr, "radiance-io: %s\n", message.c_str());
    return code;
}

void remove_partial_output(const std::string& path) {
    struct stat st {};
    if (lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(path.c_str());
}

bool parse_count(const std::string& text, int* out) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || v < 0 || v > 4096) return false;
    *out = static_cast<int>(v);
    return true;
}

int usage_error(const char* command_name, const std::string& message) {
    const Command* c = find_command(command_name);
    std::fprintf(stderr, "radiance-io %s: %s\nusage: radiance-io %s %s\n", command_name,
                 message.c_str(), command_name, c ? c->usage : "");
    return kExitUsage;
}

}  // namespace radiance::cli

int main(int argc, char** argv) {
    using namespace radiance::cli;
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        print_usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? kExitUsage : kExitOk;
    }
    if (std::strcmp(argv[1], "--version") == 0) {
        std::printf("radiance-io %s\n", radiance::version());
        return kExitOk;
    }
    const Command* command = find_command(argv[1]);
    if (!command) {
        print_usage(stderr);
        return fail(std::string("unknown command \"") + argv[1] + "\"", kExitUsage);
    }
    // A reader that has gone away (`radiance-io decode x.hdr - | head`) should give a write error
    // ("Broken pipe") and exit status 1, not a silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    const Args args(argv + 2, argv + argc);
    try {
        return command->run(args);
    } catch (const std::bad_alloc&) {
        std::string line = std::string(argv[1]);
        for (const std::string& a : args) line += " " + a;
        return fail(line + ": out of memory");
    }
}
