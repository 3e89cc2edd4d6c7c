// SPDX-License-Identifier: Apache-2.0
// radiance-io ocio-config: write the project's OCIO config, or a user's config extended with
// Radiance's colour spaces (and those of given pictures or chromaticities).
#include <cstdio>
#include <fstream>

#include "cmd_colour_input.hpp"
#include "commands.hpp"
#include "radiance/colour_ocio.hpp"
#include "radiance/colour_space.hpp"

namespace radiance::cli {

int run_ocio_config(const Args& args) {
    OcioConfigRequest request;
    std::string output;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool has_value = i + 1 < args.size();
        if (a == "--base" && has_value) {
            request.base = args[++i];
        } else if (a == "--add" && has_value) {
            request.extra_spaces.push_back(args[++i]);
        } else if (a == "--add-picture" && has_value) {
            Chromaticities primaries{};
            Status s = picture_chromaticities(args[++i], &primaries);
            if (!s) return fail(s.describe());
            request.extra_spaces.push_back(colour_space_for_primaries(primaries));
        } else if (a == "--add-primaries") {
            Chromaticities primaries{};
            if (!parse_chromaticities(args, i + 1, &primaries))
                return usage_error("ocio-config", "--add-primaries needs eight numbers");
            i += primaries.size();
            request.extra_spaces.push_back(colour_space_for_primaries(primaries));
        } else if (a == "-o" && has_value) {
            output = args[++i];
        } else {
            return usage_error("ocio-config", "unexpected argument " + a);
        }
    }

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

}  // namespace radiance::cli
