#include "spectral_channels.hpp"

#include <cmath>
#include <cstdio>
#include <set>

namespace radiance_plugin {

std::vector<double> band_centres(int bands, const std::array<double, 4>& splits) {
    std::vector<double> centres;
    if (bands <= 0) return centres;
    const double step = (splits[3] - splits[0]) / bands;
    for (int i = 0; i < bands; ++i) centres.push_back(splits[0] + (i + 0.5) * step);
    return centres;
}

std::vector<std::string> spectral_channel_names(const std::vector<double>& centres) {
    std::vector<long> rounded;
    for (double c : centres) rounded.push_back(std::lround(c));
    const bool unique = std::set<long>(rounded.begin(), rounded.end()).size() == rounded.size();
    std::vector<std::string> names;
    char buffer[48];
    for (size_t i = 0; i < rounded.size(); ++i) {
        if (unique)
            std::snprintf(buffer, sizeof buffer, "S%ldnm", rounded[i]);
        else
            std::snprintf(buffer, sizeof buffer, "B%02zu_%ldnm", i, rounded[i]);
        names.emplace_back(buffer);
    }
    return names;
}

}  // namespace radiance_plugin
