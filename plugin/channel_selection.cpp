// SPDX-License-Identifier: Apache-2.0
#include "channel_selection.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "image_colour.hpp"
#include "metadata_map.hpp"
#include "radiance/colour_space.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using radiance::ColourModel;
using radiance::ErrorKind;
using radiance::Status;

std::optional<int> channel_named(const ImageSpec& spec, const char* name) {
    for (int c = 0; c < spec.nchannels; ++c)
        if (spec.channel_name(c) == name) return c;
    return std::nullopt;
}

std::optional<std::vector<int>> channels_named(const ImageSpec& spec,
                                               const std::array<const char*, 3>& names) {
    std::vector<int> found;
    for (const char* name : names) {
        const auto c = channel_named(spec, name);
        if (!c) return std::nullopt;
        found.push_back(*c);
    }
    return found;
}

std::vector<int> all_but_alpha(const ImageSpec& spec) {
    std::vector<int> channels;
    for (int c = 0; c < spec.nchannels; ++c)
        if (c != spec.alpha_channel) channels.push_back(c);
    return channels;
}

std::string format_attribute(const ImageSpec& spec) {
    const OIIO::ParamValue* p = spec.find_attribute(attr::kFormat, OIIO::TypeString);
    return p ? std::string(p->get_string()) : std::string();
}

// The channels of a spec that says it is spectral without naming its bands, in the order they
// come; nullopt when the spec does not say so.
std::optional<std::vector<int>> unnamed_spectral_bands(const ImageSpec& spec) {
    const radiance::PixelFormat any_spectral{ColourModel::Spectral, radiance::kMinSpectralChannels};
    if (!spec.find_attribute(attr::kWavelengthSplits) &&
        format_attribute(spec) != any_spectral.format_name())
        return std::nullopt;
    return all_but_alpha(spec);
}

// Chromaticities decide, then channels named X, Y, Z or rad:Format, then oiio:ColorSpace (OIIO
// 2.4's OpenEXR reader tags every image "Linear", whatever its channels).
bool says_xyz(const ImageSpec& spec, bool named_xyz) {
    const ImageColour colour = image_colour(spec);
    const bool xyz_space =
        colour.chromaticities &&
        radiance::same_primaries(*colour.chromaticities, radiance::kXyzPrimaries);
    if (colour.source == ImageColour::Source::Chromaticities) return xyz_space;
    const radiance::PixelFormat xyz{ColourModel::Xyz, 3};
    if (named_xyz || format_attribute(spec) == xyz.format_name()) return true;
    return colour.source == ImageColour::Source::ColourSpace && xyz_space;
}

std::string part_name(const ImageSpec& spec, const std::string& where) {
    const OIIO::ParamValue* p = spec.find_attribute("oiio:subimagename", OIIO::TypeString);
    return p ? where + " (part \"" + std::string(p->get_string()) + "\")" : where;
}

}  // namespace

bool ChannelSelection::stores_all_in_order(int nchannels) const {
    if (stored.size() != size_t(nchannels)) return false;
    for (size_t i = 0; i < stored.size(); ++i)
        if (stored[i] != int(i)) return false;
    return true;
}

std::string channel_list(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
    return list;
}

Status select_channels(const ImageSpec& spec, const std::string& where, ChannelSelection* out) {
    std::vector<std::string> names;
    for (int c = 0; c < spec.nchannels; ++c)
        names.push_back(spec.channel_name(c).empty() ? "channel " + std::to_string(c)
                                                     : std::string(spec.channel_name(c)));
    ChannelSelection s;
    if (Status named = spectral_bands_of(spec, &s.named_bands); !named.ok())
        return named.in_source(part_name(spec, where));
    if (s.named_bands) {
        s.stored = s.named_bands->channels;
        s.format = {ColourModel::Spectral, static_cast<int>(s.stored.size())};
    } else if (const auto bands = unnamed_spectral_bands(spec); bands && bands->size() >= 4) {
        if (bands->size() > size_t(radiance::kMaxSpectralChannels))
            return Status::failure(ErrorKind::Unsupported,
                                   part_name(spec, where) + " has " +
                                       std::to_string(bands->size()) +
                                       " spectral bands; a Radiance picture holds at most " +
                                       std::to_string(radiance::kMaxSpectralChannels) +
                                       ": choose the bands to write (oiiotool --ch)");
        s.format = {ColourModel::Spectral, static_cast<int>(bands->size())};
        s.stored = *bands;
    } else if (const auto rgb = channels_named(spec, {"R", "G", "B"})) {
        s.stored = *rgb;
        s.format = {says_xyz(spec, false) ? ColourModel::Xyz : ColourModel::Rgb, 3};
    } else if (const auto xyz = channels_named(spec, {"X", "Y", "Z"})) {
        s.stored = *xyz;
        s.format = {says_xyz(spec, true) ? ColourModel::Xyz : ColourModel::Rgb, 3};
    } else {
        const std::vector<int> colour = all_but_alpha(spec);
        if (colour.size() < 3) {
            // oiiotool's --ch makes three channels of these: a copied channel or a constant.
            const std::string& first = names.front();
            const std::string make_three = names.size() == 1 ? first + "," + first + "," + first
                                                             : first + "," + names[1] + ",B=0";
            return Status::failure(
                ErrorKind::Unsupported,
                part_name(spec, where) + " has " + std::to_string(spec.nchannels) +
                    (spec.nchannels == 1 ? " channel (" : " channels (") + channel_list(names) +
                    "), and a Radiance picture needs three colour channels: make three "
                    "(oiiotool --ch " +
                    make_three + ") or write only the other subimages (oiiotool --subimage N)");
        }
        s.stored.assign(colour.begin(), colour.begin() + 3);
        s.format = {says_xyz(spec, false) ? ColourModel::Xyz : ColourModel::Rgb, 3};
    }
    for (int c = 0; c < spec.nchannels; ++c)
        if (std::find(s.stored.begin(), s.stored.end(), c) == s.stored.end())
            s.dropped.push_back(names[size_t(c)]);
    *out = std::move(s);
    return Status();
}

}  // namespace radiance_plugin
