// SPDX-License-Identifier: Apache-2.0
#include "radiance/colour_space.hpp"

#include <cmath>

#include "radiance/colour_catalog.hpp"
#include "radiance/info_header.hpp"

namespace radiance {

namespace {

// Six decimals without trailing zeros ("0.3127", "0.3", "1", "-0.077").
std::string short_decimal(double value) {
    std::string s = format_number("%.6f", value);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

}  // namespace

bool same_primaries(const Chromaticities& a, const Chromaticities& b) {
    for (size_t i = 0; i < a.size(); ++i)
        if (!(std::fabs(a[i] - b[i]) <= kPrimariesTolerance)) return false;
    return true;
}

std::string generated_colour_space_name(const Chromaticities& primaries) {
    std::string name = kGeneratedSpacePrefix;
    for (size_t i = 0; i < primaries.size(); ++i) {
        if (i) name += '_';
        name += short_decimal(primaries[i]);
    }
    return name;
}

std::optional<Chromaticities> parse_generated_colour_space_name(const std::string& name) {
    const std::string prefix = kGeneratedSpacePrefix;
    if (name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
    Chromaticities c{};
    const char* p = name.c_str() + prefix.size();
    for (size_t i = 0; i < c.size(); ++i) {
        if (i) {
            if (*p != '_') return std::nullopt;
            ++p;
        }
        const char* end = nullptr;
        if (!parse_number(p, name.data() + name.size(), &c[i], &end) || !std::isfinite(c[i]))
            return std::nullopt;
        p = end;
    }
    if (*p != '\0' || generated_colour_space_name(c) != name) return std::nullopt;
    return c;
}

std::string colour_space_for_primaries(const Chromaticities& primaries) {
    const auto definition = colour_space_definition_for(primaries);
    if (!definition) return generated_colour_space_name(primaries);
    // The plugin's tag for Rec.709 is the alias both OIIO 2.4 and the config understand.
    if (definition->primaries && same_primaries(*definition->primaries, kRec709Primaries))
        return kLinearRec709Tag;
    return definition->name;
}

}  // namespace radiance
