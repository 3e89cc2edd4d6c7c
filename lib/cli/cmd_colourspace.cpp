// SPDX-License-Identifier: Apache-2.0
// radiance-io colourspace: the colour space name and matrices for a picture or a set of
// chromaticities, from the same generator as the OCIO config.
#include <cstdio>
#include <memory>

#include "cmd_colour_input.hpp"
#include "commands.hpp"
#include "radiance/colour_catalog.hpp"
#include "radiance/colour_matrix.hpp"
#include "radiance/colour_space.hpp"

namespace radiance::cli {
namespace {

void print_numbers(const char* key, const double* values, size_t count) {
    std::printf("%s:", key);
    for (size_t i = 0; i < count; ++i) std::printf(" %.12g", values[i]);
    std::printf("\n");
}

int colourspace(const Args& args) {
    Chromaticities primaries{};
    if (args.size() == 1) {
        Status s = picture_chromaticities(args[0], &primaries);
        if (!s) return fail(s.describe());
    } else if (args.size() != primaries.size() || !parse_chromaticities(args, 0, &primaries)) {
        return usage_error("colourspace", "need a picture or eight chromaticities");
    }

    const auto to_xyz = rgb_to_xyz(primaries);
    const auto to_xyz_d65 = rgb_to_xyz_d65(primaries);
    const auto to_rec709 = rgb_to_rgb(primaries, kRec709Primaries);
    if (!to_xyz || !to_xyz_d65 || !to_rec709)
        return fail("these chromaticities define no colour space (degenerate primaries or white)");

    // One "key: values" line each; matrices row-major for column vectors (out = M * in).
    std::printf("colourspace: %s\n", colour_space_for_primaries(primaries).c_str());
    print_numbers("primaries", primaries.data(), primaries.size());
    print_numbers("rgb_to_xyz", to_xyz->data(), 9);          // as ra_xyze, no adaptation
    print_numbers("rgb_to_xyz_d65", to_xyz_d65->data(), 9);  // Bradford, white -> D65
    print_numbers("rgb_to_lin_rec709", to_rec709->data(), 9);
    return kExitOk;
}

}  // namespace

Command colourspace_command(CLI::App& program) {
    auto words = std::make_shared<Args>();
    CLI::App* cmd = program.add_subcommand(
        "colourspace",
        "The OCIO colour space name and the RGB->XYZ / Rec.709 matrices of a "
        "picture's primaries.");
    cmd->add_option("PICTURE|PRIMARIES", *words,
                    "A picture, or its eight chromaticities: RX RY GX GY BX BY WX WY")
        ->required();
    return {cmd, [words](const Args&) { return colourspace(*words); }};
}

}  // namespace radiance::cli
