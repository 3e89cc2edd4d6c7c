// SPDX-License-Identifier: Apache-2.0
#include "spectral_layout.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "metadata_map.hpp"
#include "radiance/info_header.hpp"
#include "radiance/spectral_bands.hpp"
#include "spectral_channels.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::ErrorKind;
using radiance::Status;

constexpr double kSpeedOfLight = 299792458;  // m/s, for channels named by frequency

// SI prefixes the layout allows before "m" or "Hz".
std::optional<double> prefix_factor(const std::string& prefix) {
    static const struct {
        const char* name;
        double factor;
    } kPrefixes[] = {{"", 1},     {"Y", 1e24}, {"Z", 1e21}, {"E", 1e18}, {"P", 1e15}, {"T", 1e12},
                     {"G", 1e9},  {"M", 1e6},  {"k", 1e3},  {"h", 1e2},  {"da", 1e1}, {"d", 1e-1},
                     {"c", 1e-2}, {"m", 1e-3}, {"u", 1e-6}, {"n", 1e-9}, {"p", 1e-12}};
    for (const auto& p : kPrefixes)
        if (prefix == p.name) return p.factor;
    return std::nullopt;
}

// The layout's number: digits with at most one comma for the decimal point, at least one digit,
// then an optional exponent.
std::optional<double> layout_number(const std::string& text) {
    size_t i = 0, digits = 0, commas = 0;
    std::string plain;
    for (; i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == ',');
         ++i) {
        if (text[i] == ',') {
            if (++commas > 1) return std::nullopt;
            plain += '.';
        } else {
            ++digits;
            plain += text[i];
        }
    }
    if (digits == 0) return std::nullopt;
    if (i < text.size()) {
        if (text[i] != 'e' && text[i] != 'E') return std::nullopt;
        plain += 'e';
        size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) plain += text[j++];
        if (j == text.size()) return std::nullopt;
        for (; j < text.size(); ++j) {
            if (!std::isdigit(static_cast<unsigned char>(text[j]))) return std::nullopt;
            plain += text[j];
        }
    }
    double value = 0;
    const auto [end, error] = std::from_chars(plain.data(), plain.data() + plain.size(), value);
    if (error != std::errc() || end != plain.data() + plain.size()) return std::nullopt;
    return value;
}

// The middle splits Radiance's renderers choose for a range (long, short): 588 and 480 nm when
// the range holds the red, green and blue peaks (607, 553 and 469 nm), else its thirds.
std::array<double, 4> splits_for_range(double long_end, double short_end) {
    if (short_end >= 469 || long_end <= 607)
        return {long_end, long_end + (short_end - long_end) / 3,
                long_end + 2 * (short_end - long_end) / 3, short_end};
    return {long_end, 588, 480, short_end};
}

std::string wavelength_list(const std::vector<double>& nm) {
    std::string list;
    for (double w : nm) list += (list.empty() ? "" : ", ") + radiance::format_number("%.6g", w);
    return list + " nm";
}

bool is_preview_or_alpha(const ImageSpec& spec, int c) {
    const std::string& name = spec.channel_name(c);
    return c == spec.alpha_channel || name == "R" || name == "G" || name == "B" || name == "A";
}

// A channel of the layout that a Radiance picture cannot hold: polarised emissive (S1..S3),
// reflective (T.<nm>) or bi-spectral components.
bool is_other_layout_component(const std::string& name) {
    if (name.size() < 3) return false;
    if (name[0] == 'T' && name[1] == '.') return true;
    return name[0] == 'S' && name[1] >= '1' && name[1] <= '3' && name[2] == '.';
}

Status refuse(const std::string& message) {
    return Status::failure(ErrorKind::InvalidArgument, message);
}

}  // namespace

std::string layout_channel_name(double centre_nm) {
    std::string name = "S0." + radiance::format_number("%.6f", centre_nm) + "nm";
    name[name.find('.', 3)] = ',';
    return name;
}

std::optional<double> layout_wavelength(const std::string& name) {
    if (name.compare(0, 3, "S0.") != 0) return std::nullopt;
    std::string rest = name.substr(3);
    bool hertz = false;
    if (rest.size() > 2 && rest.compare(rest.size() - 2, 2, "Hz") == 0) hertz = true;
    else if (rest.empty() || rest.back() != 'm') return std::nullopt;
    rest.resize(rest.size() - (hertz ? 2 : 1));
    // The prefix is what follows the number: "da", or one letter (an "E" with nothing after it
    // is exa, not an exponent).
    std::string prefix;
    if (rest.size() > 2 && rest.compare(rest.size() - 2, 2, "da") == 0) prefix = "da";
    else if (!rest.empty() && std::isalpha(static_cast<unsigned char>(rest.back())))
        prefix = rest.substr(rest.size() - 1);
    rest.resize(rest.size() - prefix.size());
    const auto factor = prefix_factor(prefix);
    const auto number = layout_number(rest);
    if (!factor || !number || !(*number > 0)) return std::nullopt;
    const double si = *number * *factor;  // metres or hertz
    const double nm = hertz ? kSpeedOfLight / si * 1e9 : si * 1e9;
    if (!std::isfinite(nm) || !(nm > 0)) return std::nullopt;
    return nm;
}

double layout_scale(const std::array<double, 4>& splits, double exposure) {
    return 1 / (exposure * std::fabs(splits[0] - splits[3]));
}

SpectralRead plan_spectral_read(int bands, const radiance::InfoHeader& header, bool preview) {
    const auto splits = radiance::wavelength_splits_of(header);
    SpectralRead read;
    read.bands = bands;
    read.scale = static_cast<float>(std::min<double>(layout_scale(splits, header.exposure()),
                                                     std::numeric_limits<float>::max()));
    if (!preview) return read;
    // Radiance's rule (pvalue, ra_rgbe): walking the bands from the long end, a band whose
    // centre lies below the next split starts the next colour. The centre is accumulated band by
    // band in double and compared with the splits as float, as Radiance does, so a centre that
    // lands on a split (480 nm with 6 bands) goes where Radiance puts it.
    const float split[4] = {float(splits[0]), float(splits[1]), float(splits[2]), float(splits[3])};
    const double step = (double(split[3]) - split[0]) / bands;
    double centre = split[0] + 0.5 * step;
    int colour = 0;
    for (int i = 0; i < bands; ++i, centre += step) {
        if (colour < 2 && centre < split[colour + 1]) ++colour;
        read.preview_channel.push_back(colour);
        read.preview_bands[size_t(colour)] += 1;
    }
    return read;
}

void describe_spectral_layout(const SpectralRead& read, const radiance::InfoHeader& header,
                              ImageSpec* spec) {
    const auto splits = radiance::wavelength_splits_of(header);
    spec->channelnames.clear();
    for (double centre : radiance::band_centres(read.bands, splits))
        spec->channelnames.push_back(layout_channel_name(centre));
    if (!read.preview_channel.empty()) {
        for (const char* name : {"R", "G", "B"}) spec->channelnames.emplace_back(name);
        const auto primaries = header.primaries().value_or(radiance::kStandardPrimaries);
        float c[8];
        for (size_t i = 0; i < 8; ++i) c[i] = static_cast<float>(primaries[i]);
        spec->attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), c);
    }
    spec->nchannels = read.channels();
    spec->attribute(layout::kVersion, "1.0");
    spec->attribute(layout::kEmissiveUnits, "W.m^-2.sr^-1");
    spec->attribute(layout::kExposureValue, static_cast<float>(std::log2(header.exposure())));
}

void spectral_pixels(const SpectralRead& read, const float* decoded, size_t pixels, float* out) {
    const size_t bands = size_t(read.bands), channels = size_t(read.channels());
    const float largest = std::numeric_limits<float>::max();
    for (size_t p = 0; p < pixels; ++p) {
        const float* in = decoded + p * bands;
        float* to = out + p * channels;
        float preview[3] = {0, 0, 0};
        for (size_t b = 0; b < bands; ++b) {
            const float stored = in[b];
            if (!read.preview_channel.empty()) preview[read.preview_channel[b]] += stored;
            to[b] = std::min(stored * read.scale, largest);
        }
        for (size_t c = 0; c < channels - bands; ++c)
            to[bands + c] =
                read.preview_bands[c] > 1 ? preview[c] / read.preview_bands[c] : preview[c];
    }
}

Status spectral_bands_of(const ImageSpec& spec, std::optional<SpectralBands>* out) {
    out->reset();
    struct Band {
        int channel;
        double nm;
    };
    std::vector<Band> bands;
    std::vector<std::string> others;
    int layout_named = 0, old_named = 0;
    for (int c = 0; c < spec.nchannels; ++c) {
        const std::string& name = spec.channel_name(c);
        if (const auto nm = layout_wavelength(name)) {
            bands.push_back({c, *nm});
            ++layout_named;
        } else if (const auto old_nm = band_wavelength(name)) {
            bands.push_back({c, *old_nm});
            ++old_named;
        } else if (!is_preview_or_alpha(spec, c)) {
            others.push_back(name);
        }
    }
    if (bands.empty()) return Status();
    const std::string described = std::to_string(bands.size()) + " spectral channels";
    if (layout_named && old_named)
        return refuse(described +
                      " mix the layout's names (S0.<wavelength>nm) with the older "
                      "S<nm>nm ones; name them one way");
    for (const std::string& name : others) {
        if (is_other_layout_component(name))
            return refuse("channel " + name +
                          ": a Radiance picture holds unpolarised emissive spectra (S0) only");
    }
    if (!others.empty()) {
        std::string list;
        for (const std::string& name : others) list += (list.empty() ? "" : ", ") + name;
        return refuse(described + " come with other channels (" + list +
                      ") that a spectral Radiance picture cannot store");
    }
    const int n = static_cast<int>(bands.size());
    if (n < radiance::kMinSpectralChannels || n > radiance::kMaxSpectralChannels)
        return refuse(described + ": a spectral Radiance picture has " +
                      std::to_string(radiance::kMinSpectralChannels) + " to " +
                      std::to_string(radiance::kMaxSpectralChannels) + " bands");

    // Radiance stores the bands longest first, each range divided equally.
    std::stable_sort(bands.begin(), bands.end(),
                     [](const Band& a, const Band& b) { return a.nm > b.nm; });
    std::vector<double> nm;
    for (const Band& b : bands) nm.push_back(b.nm);
    const double step = (nm.front() - nm.back()) / (n - 1);
    // Names carry rounded centres: six decimals in this plugin's, three in pbrt-v4's, whole nm or
    // tenths in this plugin's older ones.
    const double tolerance = old_named ? 0.51 : std::max(2e-3, 1e-3 * step);
    bool equal = step > 0;
    for (int i = 0; i < n && equal; ++i)
        equal = std::fabs(nm[size_t(i)] - (nm.front() - i * step)) <= tolerance;
    if (!equal)
        return refuse("bands at " + wavelength_list(nm) +
                      " are not equally spaced, as a Radiance picture's bands are");

    SpectralBands result;
    for (const Band& b : bands) result.channels.push_back(b.channel);
    result.splits = splits_for_range(nm.front() + step / 2, nm.back() - step / 2);
    // The spec's own splits, when they give these centres, keep the header exact.
    float given[4];
    if (spec.getattribute(attr::kWavelengthSplits, TypeDesc(TypeDesc::FLOAT, 4), given)) {
        std::array<double, 4> splits{given[0], given[1], given[2], given[3]};
        if (splits[0] < splits[3]) std::swap(splits[0], splits[3]);
        const auto centres = radiance::band_centres(n, splits);
        bool same = true;
        for (int i = 0; i < n; ++i)
            same = same && std::fabs(centres[size_t(i)] - nm[size_t(i)]) <= tolerance;
        if (same) result.splits = splits;
    }
    if (layout_named) {
        float exposure = 1;
        if (spec.getattribute(attr::kExposure, TypeDesc::FLOAT, &exposure)) {
            result.exposure = exposure;
        } else if (spec.getattribute(layout::kExposureValue, TypeDesc::FLOAT, &exposure)) {
            result.exposure = std::exp2(double(exposure));
        }
        result.to_stored =
            static_cast<float>(1 / layout_scale(result.splits, result.exposure.value_or(1)));
    }
    *out = std::move(result);
    return Status();
}

ImageSpec spectral_band_spec(const ImageSpec& spec, const SpectralBands& bands) {
    ImageSpec band_spec = spec;
    band_spec.nchannels = static_cast<int>(bands.channels.size());
    band_spec.channelnames.clear();
    for (int c : bands.channels) band_spec.channelnames.push_back(spec.channel_name(c));
    band_spec.channelformats.clear();
    band_spec.alpha_channel = -1;
    band_spec.z_channel = -1;
    float splits[4];
    for (size_t i = 0; i < 4; ++i) splits[i] = static_cast<float>(bands.splits[i]);
    band_spec.attribute(attr::kWavelengthSplits, TypeDesc(TypeDesc::FLOAT, 4), splits);
    if (bands.exposure) band_spec.attribute(attr::kExposure, static_cast<float>(*bands.exposure));
    return band_spec;
}

}  // namespace radiance_plugin
