// SPDX-License-Identifier: Apache-2.0
#include "spectral_channels.hpp"

#include <cctype>

namespace radiance_plugin {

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
