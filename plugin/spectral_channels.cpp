// SPDX-License-Identifier: Apache-2.0
#include "spectral_channels.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

namespace radiance_plugin {

namespace {

std::vector<std::string> names_in(const std::vector<double>& centres, int tenths) {
    std::vector<std::string> names;
    char buffer[48];
    for (double c : centres) {
        const long scaled = std::lround(c * tenths);
        if (tenths == 1) std::snprintf(buffer, sizeof buffer, "S%ldnm", scaled);
        else
            std::snprintf(buffer, sizeof buffer, "S%ldp%ldnm", scaled / 10, std::labs(scaled % 10));
        names.emplace_back(buffer);
    }
    return names;
}

bool unique(const std::vector<std::string>& names) {
    return std::set<std::string>(names.begin(), names.end()).size() == names.size();
}

}  // namespace

std::vector<std::string> spectral_channel_names(const std::vector<double>& centres) {
    std::vector<std::string> names = names_in(centres, 1);
    return unique(names) ? names : names_in(centres, 10);
}

std::optional<double> band_wavelength(const std::string& name) {
    // S<digits>[p<digit>]nm
    if (name.size() < 4 || name[0] != 'S' || name.compare(name.size() - 2, 2, "nm") != 0)
        return std::nullopt;
    const std::string body = name.substr(1, name.size() - 3);
    const size_t p = body.find('p');
    const std::string whole = body.substr(0, p);
    const std::string tenth = p == std::string::npos ? "" : body.substr(p + 1);
    auto digits = [](const std::string& s) {
        if (s.empty()) return false;
        for (char ch : s)
            if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
        return true;
    };
    if (!digits(whole) || (p != std::string::npos && (tenth.size() != 1 || !digits(tenth))))
        return std::nullopt;
    return std::stod(whole) + (tenth.empty() ? 0.0 : (tenth[0] - '0') / 10.0);
}

}  // namespace radiance_plugin
