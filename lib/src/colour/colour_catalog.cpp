// SPDX-License-Identifier: Apache-2.0
#include "radiance/colour_catalog.hpp"

#include <algorithm>
#include <cctype>

#include "radiance/colour_space.hpp"

namespace radiance {

namespace {

const char* const kAdaptationNote =
    " Matrix computed by radiance-oiio from the chromaticities (RGB to CIE XYZ from primaries and "
    "white, then a Bradford adaptation of the white to D65, so R = G = B maps to D65).";

std::string adapted(const std::string& what) { return what + kAdaptationNote; }

std::vector<ColourSpaceDefinition> make_standard_spaces() {
    std::vector<ColourSpaceDefinition> spaces;
    spaces.push_back({"CIE XYZ-D65 - Scene-referred",
                      {"lin_ciexyzd65_scene", "cie_xyz_d65_scene"},
                      "Utility",
                      "The reference space: CIE 1931 XYZ, scene-referred, with D65 as the adopted "
                      "white (X = Y = Z is illuminant E). Colour spaces with another white are "
                      "adapted to D65 with Bradford.",
                      std::nullopt,
                      ColourEncoding::Linear});
    spaces.push_back({kRadianceRgbSpace,
                      {"radiance_rgb", "lin_radiance_rgb"},
                      "Radiance",
                      adapted("Radiance's default RGB: primaries R(0.640, 0.330) G(0.290, 0.600) "
                              "B(0.150, 0.060), equal-energy white E (1/3, 1/3), scene-linear "
                              "radiance as in RGBE pictures without PRIMARIES."),
                      kStandardPrimaries,
                      ColourEncoding::Linear});
    spaces.push_back({kRadianceXyzSpace,
                      {"radiance_xyz", "cie_xyz_e"},
                      "Radiance",
                      adapted("CIE 1931 XYZ with the equal-energy white E as neutral, as in "
                              "Radiance XYZE pictures (ra_xyze output)."),
                      kXyzPrimaries,
                      ColourEncoding::Linear});
    spaces.push_back({"Linear Rec.709 (sRGB)",
                      {"lin_rec709_scene", "lin_rec709", "lin_srgb", kLinearRec709Tag},
                      "Utility",
                      adapted("Scene-linear Rec.709 / sRGB primaries, D65 white."),
                      kRec709Primaries,
                      ColourEncoding::Linear});
    spaces.push_back({"ACEScg",
                      {"lin_ap1_scene", "lin_ap1", "ACES - ACEScg"},
                      "ACES",
                      adapted("Scene-linear ACES AP1 primaries, ACES white (0.32168, 0.33767)."),
                      kAp1Primaries,
                      ColourEncoding::Linear});
    spaces.push_back({"ACES2065-1",
                      {"lin_ap0_scene", "lin_ap0", "aces2065_1", "ACES - ACES2065-1"},
                      "ACES",
                      adapted("Scene-linear ACES AP0 primaries, ACES white (0.32168, 0.33767)."),
                      kAp0Primaries,
                      ColourEncoding::Linear});
    spaces.push_back({"sRGB - Texture",
                      {"srgb_rec709_scene", "srgb_tx", "srgb_texture", "sRGB"},
                      "Utility",
                      adapted("Rec.709 / sRGB primaries, D65 white, encoded with the sRGB "
                              "piecewise curve (IEC 61966-2-1); values above 1 are kept."),
                      kRec709Primaries,
                      ColourEncoding::SrgbCurve});
    return spaces;
}

bool iequal(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

ColourSpaceDefinition generated_definition(const Chromaticities& p) {
    std::string coordinates = "R(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ") G(" +
                              std::to_string(p[2]) + ", " + std::to_string(p[3]) + ") B(" +
                              std::to_string(p[4]) + ", " + std::to_string(p[5]) + ") W(" +
                              std::to_string(p[6]) + ", " + std::to_string(p[7]) + ")";
    return {generated_colour_space_name(p),
            {},
            "Radiance",
            adapted("Scene-linear RGB of a Radiance picture with PRIMARIES " + coordinates + "."),
            p,
            ColourEncoding::Linear};
}

}  // namespace

const std::vector<ColourSpaceDefinition>& standard_colour_spaces() {
    static const std::vector<ColourSpaceDefinition> spaces = make_standard_spaces();
    return spaces;
}

std::optional<ColourSpaceDefinition> find_standard_colour_space(const std::string& name) {
    for (const auto& space : standard_colour_spaces()) {
        if (iequal(space.name, name)) return space;
        for (const auto& alias : space.aliases)
            if (iequal(alias, name)) return space;
    }
    return std::nullopt;
}

std::optional<ColourSpaceDefinition> colour_space_definition_for(const Chromaticities& primaries) {
    if (!rgb_to_xyz_d65(primaries)) return std::nullopt;
    for (const auto& space : standard_colour_spaces())
        if (space.encoding == ColourEncoding::Linear && space.primaries &&
            same_primaries(*space.primaries, primaries))
            return space;
    // Through the name, so the space is built from exactly the coordinates its name states.
    return colour_space_definition_named(generated_colour_space_name(primaries));
}

std::optional<ColourSpaceDefinition> colour_space_definition_named(const std::string& name) {
    if (auto standard = find_standard_colour_space(name)) return standard;
    const auto primaries = parse_generated_colour_space_name(name);
    if (!primaries || !rgb_to_xyz_d65(*primaries)) return std::nullopt;
    return generated_definition(*primaries);
}

std::optional<Chromaticities> primaries_of_space_named(const std::vector<std::string>& names) {
    for (const auto& name : names) {
        if (auto definition = colour_space_definition_named(name))
            return definition->primaries ? definition->primaries : kXyzPrimaries;
    }
    return std::nullopt;
}

const std::vector<AnchorSpace>& anchor_spaces() {
    static const std::vector<AnchorSpace> anchors{
        {"aces_interchange", kAp0Primaries}, {"lin_ciexyzd65_scene", std::nullopt},
        {"lin_rec709", kRec709Primaries},    {"lin_rec709_scene", kRec709Primaries},
        {"lin_srgb", kRec709Primaries},      {"Linear Rec.709 (sRGB)", kRec709Primaries},
    };
    return anchors;
}

std::optional<Matrix3> matrix_to_anchor(const Chromaticities& primaries,
                                        const AnchorSpace& anchor) {
    if (anchor.primaries) return rgb_to_rgb(primaries, *anchor.primaries);
    return rgb_to_xyz_d65(primaries);
}

}  // namespace radiance
