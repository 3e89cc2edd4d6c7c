// SPDX-License-Identifier: Apache-2.0
// radiance-io ocio-config: write the project's OCIO config, or a user's config extended with
// Radiance's colour spaces (and those of given pictures or chromaticities).
#include <cstdio>
#include <fstream>
#include <memory>

#include "cmd_colour_input.hpp"
#include "commands.hpp"
#include "radiance/colour_ocio.hpp"
#include "radiance/colour_space.hpp"

namespace radiance::cli {
namespace {

// A colour space to add; additions are kept in the order the command line gives them.
struct Addition {
    enum Kind { Name, Picture, Primaries } kind;
    Args words;  // the name, the picture or the eight chromaticities
};

struct OcioConfigArgs {
    std::string base;
    std::string output;  // "" or "-": standard output
    std::vector<Addition> additions;
};

int ocio_config(const OcioConfigArgs& a) {
    OcioConfigRequest request;
    request.base = a.base;
    for (const Addition& addition : a.additions) {
        Chromaticities primaries{};
        if (addition.kind == Addition::Name) {
            request.extra_spaces.push_back(addition.words[0]);
            continue;
        }
        if (addition.kind == Addition::Picture) {
            Status s = picture_chromaticities(addition.words[0], &primaries);
            if (!s) return fail(s.describe());
        } else if (!parse_chromaticities(addition.words, 0, &primaries)) {
            return usage_error("ocio-config", "--add-primaries needs eight numbers");
        }
        request.extra_spaces.push_back(colour_space_for_primaries(primaries));
    }
    const std::string& output = a.output;

    std::string yaml;
    Status s = generate_ocio_config(request, &yaml);
    if (!s) return fail(s.describe());
    if (output.empty() || output == "-") {
        std::fwrite(yaml.data(), 1, yaml.size(), stdout);
        return std::fflush(stdout) == 0 ? kExitOk : fail("writing standard output failed");
    }
    std::ofstream file(output, std::ios::binary);
    file << yaml;
    file.close();
    if (!file) return fail(output + ": writing the config failed");
    return kExitOk;
}

}  // namespace

Command ocio_config_command(CLI::App& program) {
    auto a = std::make_shared<OcioConfigArgs>();
    CLI::App* cmd = program.add_subcommand(
        "ocio-config",
        "Write the project's OCIO config, or CONFIG extended with Radiance's "
        "colour spaces.");
    cmd->add_option("--base", a->base, "The config to extend (a file, or ocio://NAME)")
        ->type_name("CONFIG");
    // Each addition is recorded as it is parsed, so their order is the command line's.
    auto add = [a](Addition::Kind kind) {
        return [a, kind](const Args& words) { a->additions.push_back({kind, words}); };
    };
    cmd->add_option_function<Args>("--add", add(Addition::Name),
                                   "Add one of Radiance's colour spaces by name (repeatable)")
        ->type_name("NAME")
        ->expected(1)
        ->trigger_on_parse();
    cmd->add_option_function<Args>("--add-picture", add(Addition::Picture),
                                   "Add the colour space of a picture's primaries (repeatable)")
        ->type_name("PICTURE")
        ->expected(1)
        ->trigger_on_parse();
    cmd->add_option_function<Args>(
           "--add-primaries", add(Addition::Primaries),
           "Add the colour space of eight chromaticities, RX RY GX GY BX BY WX WY (repeatable)")
        ->type_name("NUMBER")
        ->expected(8)
        ->trigger_on_parse();
    cmd->add_option("-o", a->output, "Where the config goes (default, or -: standard output)")
        ->type_name("OUT");
    return {cmd, [a](const Args&) { return ocio_config(*a); }};
}

}  // namespace radiance::cli
