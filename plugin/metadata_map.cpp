// SPDX-License-Identifier: Apache-2.0
#include "metadata_map.hpp"

#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>

#include "image_colour.hpp"
#include "radiance/colour_space.hpp"
#include "radiance/pixel_values.hpp"
#include "radiance/spectral_bands.hpp"
#include "radiance/view.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::Chromaticities;
using radiance::ColourModel;
using radiance::ErrorKind;
using radiance::InfoHeader;
using radiance::Status;

// ---- attribute access ----

// n floats of a float attribute (float, float[n], vector, matrix...), or nullopt.
std::optional<std::vector<float>> float_values(const ImageSpec& spec, const char* name, size_t n) {
    const OIIO::ParamValue* p = spec.find_attribute(name);
    if (!p || p->type().basetype != TypeDesc::FLOAT) return std::nullopt;
    const size_t count = size_t(p->nvalues()) * p->type().numelements() * p->type().aggregate;
    if (count != n) return std::nullopt;
    std::vector<float> values(n);
    std::memcpy(values.data(), p->data(), n * sizeof(float));
    return values;
}

// A number attribute of any numeric type.
std::optional<double> number(const ImageSpec& spec, const char* name) {
    const OIIO::ParamValue* p = spec.find_attribute(name);
    if (!p || p->type().aggregate != TypeDesc::SCALAR || p->type().numelements() != 1 ||
        p->nvalues() != 1)
        return std::nullopt;
    // OIIO 2.4's get_float gives 0 for an integer attribute, so each kind is read as itself.
    if (p->type().is_floating_point()) return p->get_float();
    if (p->type().basetype >= TypeDesc::UINT8 && p->type().basetype <= TypeDesc::INT64)
        return p->get_int();
    return std::nullopt;
}

std::optional<std::string> text(const ImageSpec& spec, const char* name) {
    const OIIO::ParamValue* p = spec.find_attribute(name, OIIO::TypeString);
    if (!p) return std::nullopt;
    return std::string(p->get_string());
}

void set_floats(ImageSpec& spec, const char* name, const double* values, int n) {
    std::vector<float> f;
    for (int i = 0; i < n; ++i) f.push_back(static_cast<float>(values[i]));
    spec.attribute(name, TypeDesc(TypeDesc::FLOAT, n), f.data());
}

// Values agree when they are the same float: attributes hold floats, the header doubles, and a
// value that went through a float attribute unchanged must count as unchanged.
bool same_float(double a, double b) { return static_cast<float>(a) == static_cast<float>(b); }

template <size_t N>
bool same_floats(const std::array<double, N>& a, const std::array<double, N>& b) {
    for (size_t i = 0; i < N; ++i)
        if (!same_float(a[i], b[i])) return false;
    return true;
}

template <size_t N>
std::optional<std::array<double, N>> float_array(const ImageSpec& spec, const char* name) {
    auto v = float_values(spec, name, N);
    if (!v) return std::nullopt;
    std::array<double, N> a{};
    for (size_t i = 0; i < N; ++i) a[i] = (*v)[i];
    return a;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (size_t i = 0; i < lines.size(); ++i) text += (i ? "\n" : "") + lines[i];
    return text;
}

// ---- view to camera metadata ----

using Vec3 = std::array<double, 3>;
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool normalize(Vec3* v) {
    const double len = std::sqrt(dot(*v, *v));
    if (!(len > 0)) return false;
    for (double& c : *v) c /= len;
    return true;
}

// OpenEXR's worldToCamera: a left-handed camera space with x right, y up, z along the view
// direction, as a row-vector matrix (p_camera = p_world * M). Radiance's right is dir x up.
bool world_to_camera(const radiance::View& view, float m[16]) {
    Vec3 forward = view.direction;
    if (!normalize(&forward)) return false;
    Vec3 right = cross(forward, view.up);
    if (!normalize(&right)) return false;
    const Vec3 up = cross(right, forward);
    const Vec3* axes[3] = {&right, &up, &forward};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[row * 4 + col] = static_cast<float>((*axes[col])[row]);
    for (int col = 0; col < 3; ++col) {
        m[col * 4 + 3] = 0;
        m[12 + col] = static_cast<float>(-dot(view.position, *axes[col]));
    }
    m[15] = 1;
    // A position at the origin gives -0 translations, which print as "-0": adding 0 makes them 0.
    for (int i = 0; i < 16; ++i) m[i] += 0.0f;
    return true;
}

const char* projection_name(char type) {
    switch (type) {
        case 'v': return "perspective";
        case 'l': return "parallel";
        case 'a': return "angular fisheye";
        case 'h': return "hemispherical fisheye";
        case 's': return "planisphere";
        case 'c': return "cylindrical panorama";
        default: return "unknown";
    }
}

// ---- colour space ----

// The project's name for the space, except linear Rec.709, which OIIO itself names, differently
// in each version (and 2.5's "linear" may mean ACEScg).
std::string colour_space_name(const Chromaticities& c) {
    std::string name = radiance::colour_space_for_primaries(c);
    if (name != radiance::kLinearRec709Tag) return name;
#if OIIO_VERSION >= OIIO_MAKE_VERSION(3, 1, 0)
    return "lin_rec709_scene";
#elif OIIO_VERSION >= OIIO_MAKE_VERSION(3, 0, 0)
    return "lin_rec709";
#elif OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    return "lin_srgb";
#else
    return name;
#endif
}

// ---- the table ----

struct StyleName {
    radiance::ResolutionStyle style;
    const char* name;
};
constexpr StyleName kStyleNames[] = {{radiance::ResolutionStyle::RightAligned, "right"},
                                     {radiance::ResolutionStyle::LeftAligned, "left"},
                                     {radiance::ResolutionStyle::Compact, "compact"}};

struct WriteContext {
    const ImageSpec& spec;
    PictureMetadata& picture;
    // The spec describes a picture this plugin read (rad:Header or rad:Format is there), so its
    // original header lines, not what OIIO tools stamp, decide SOFTWARE, CAPDATE and GMT.
    bool from_original;
    InfoHeader& header() { return picture.header; }
};

// Which files a row speaks for: pictures only (colour, exposure, bands), or every file with a
// header (pictures, render layers, matrices).
enum class Scope { Pictures, Headers };

struct Row {
    const char* what;
    Scope scope;
    void (*read)(const PictureMetadata&, ImageSpec&);
    Status (*write)(WriteContext&);
};

const Row kRows[] = {
    {"Orientation, rad:ResolutionStyle <-> resolution line", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         spec.attribute("Orientation", p.orientation);
         for (const StyleName& s : kStyleNames)
             if (s.style == p.resolution_style) spec.attribute(attr::kResolutionStyle, s.name);
     },
     [](WriteContext& c) {
         const int o = c.spec.get_int_attribute("Orientation", 1);
         if (o < 1 || o > 8)
             return Status::failure(
                 ErrorKind::InvalidArgument,
                 "Orientation " + std::to_string(o) + " is not an EXIF orientation (1..8)");
         c.picture.orientation = o;
         const std::string style = text(c.spec, attr::kResolutionStyle).value_or("");
         for (const StyleName& s : kStyleNames)
             if (style == s.name) c.picture.resolution_style = s.style;
         return Status();
     }},

    {"PixelAspectRatio (width/height) <-> PIXASPECT (height/width)", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (p.header.has_pixaspect())
             spec.attribute("PixelAspectRatio", static_cast<float>(1 / p.header.pixaspect()));
     },
     [](WriteContext& c) {
         const double ratio = number(c.spec, "PixelAspectRatio").value_or(1);
         if (!(ratio > 0) || !std::isfinite(ratio))
             return Status::failure(ErrorKind::InvalidArgument,
                                    "PixelAspectRatio must be positive and finite");
         if (same_float(1 / c.header().pixaspect(), ratio)) return Status();
         c.header().remove_variable("PIXASPECT");
         if (ratio != 1) c.header().add_pixaspect(1 / ratio);
         return Status();
     }},

    {"chromaticities <-> PRIMARIES (Radiance's defaults when absent; XYZ for XYZE)",
     Scope::Pictures,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (const auto c = radiance::pixel_chromaticities(p.format, p.header))
             set_floats(spec, "chromaticities", c->data(), 8);
     },
     [](WriteContext& c) {
         if (c.picture.format.model != ColourModel::Rgb) return Status();
         // Colours nothing states get no PRIMARIES, as Radiance's own converters (ra_ppm,
         // ra_tiff) write none; the writer warns about them.
         const Chromaticities wanted =
             image_colour(c.spec).chromaticities.value_or(radiance::kStandardPrimaries);
         const auto current = radiance::pixel_chromaticities(c.picture.format, c.header());
         if (current && same_floats(*current, wanted)) return Status();
         c.header().remove_variable("PRIMARIES");
         if (!same_floats(wanted, radiance::kStandardPrimaries)) c.header().add_primaries(wanted);
         return Status();
     }},

    {"rad:EXPOSURE and whiteLuminance (179/E for RGB, 1/E for XYZ) <-> EXPOSURE", Scope::Pictures,
     [](const PictureMetadata& p, ImageSpec& spec) {
         const double e = p.header.exposure();
         if (p.header.has_exposure()) spec.attribute(attr::kExposure, static_cast<float>(e));
         if (const auto white = radiance::white_luminance(p.format, e))
             spec.attribute("whiteLuminance", static_cast<float>(*white));
     },
     [](WriteContext& c) {
         std::optional<double> e = number(c.spec, attr::kExposure);
         const std::optional<double> white = number(c.spec, "whiteLuminance");
         if (!e && white && *white > 0)
             e = radiance::exposure_for_white_luminance(c.picture.format, *white);
         const double wanted = e.value_or(1);
         if (!(wanted > 0) || !std::isfinite(wanted))
             return Status::failure(ErrorKind::InvalidArgument,
                                    "the exposure must be positive and finite");
         if (same_float(c.header().exposure(), wanted)) return Status();
         c.header().remove_variable("EXPOSURE");
         if (wanted != 1) c.header().add_exposure(wanted);
         return Status();
     }},

    {"rad:COLORCORR <-> COLORCORR", Scope::Pictures,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (p.header.has_colorcorr())
             set_floats(spec, attr::kColorcorr, p.header.colorcorr().data(), 3);
     },
     [](WriteContext& c) {
         const std::array<double, 3> none{1, 1, 1};
         const auto wanted = float_array<3>(c.spec, attr::kColorcorr).value_or(none);
         if (same_floats(c.header().colorcorr(), wanted)) return Status();
         c.header().remove_variable("COLORCORR");
         if (!same_floats(wanted, none)) c.header().add_colorcorr(wanted);
         return Status();
     }},

    // OIIO's tools put their own name in Software on every write, and OpenEXR's writer stamps a
    // capDate on files that have none, so for a picture read with its header lines at hand those
    // lines decide SOFTWARE, CAPDATE and GMT; the attributes only speak for other images.
    {"Software <-> SOFTWARE", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (p.header.software()) spec.attribute("Software", *p.header.software());
     },
     [](WriteContext& c) {
         if (c.from_original) return Status();
         const auto software = text(c.spec, "Software");
         if (software && !software->empty()) c.header().add_software(*software);
         return Status();
     }},

    {"DateTime and utcOffset <-> CAPDATE and GMT", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         const auto& capdate = p.header.capdate();
         if (!capdate) return;
         spec.attribute("DateTime", capdate->to_string());
         if (const auto& gmt = p.header.gmt())
             spec.attribute("utcOffset", static_cast<float>(gmt->seconds_since_epoch() -
                                                            capdate->seconds_since_epoch()));
     },
     [](WriteContext& c) {
         if (c.from_original) return Status();
         const auto date_text = text(c.spec, "DateTime");
         if (!date_text) return Status();
         const auto date = radiance::CalendarTime::parse(*date_text);
         if (!date) return Status();  // a DateTime in another layout is not a CAPDATE
         c.header().add_capdate(*date);
         if (const auto offset = number(c.spec, "utcOffset"))
             c.header().add_gmt(radiance::CalendarTime::from_seconds_since_epoch(
                 date->seconds_since_epoch() + std::llround(*offset)));
         return Status();
     }},

    {"latitude, longitude (OpenEXR's names: degrees north, degrees east) <-> LATLONG",
     Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (const auto& ll = p.header.latlong()) {
             spec.attribute("latitude", static_cast<float>(ll->latitude));
             spec.attribute("longitude", static_cast<float>(ll->longitude));
         }
     },
     [](WriteContext& c) {
         const auto lat = number(c.spec, "latitude");
         const auto lon = number(c.spec, "longitude");
         const auto& have = c.header().latlong();
         if (lat && lon) {
             if (have && same_float(have->latitude, *lat) && same_float(have->longitude, *lon))
                 return Status();
             c.header().remove_variable("LATLONG");
             c.header().add_latlong({*lat, *lon});
         } else if (have) {
             c.header().remove_variable("LATLONG");
         }
         return Status();
     }},

    {"rad:VIEW, worldtocamera, rad:ViewProjection, rad:FieldOfView <-> VIEW", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (!p.header.has_view()) return;
         const radiance::View& view = p.header.view();
         spec.attribute(attr::kView, view.to_options());
         spec.attribute(attr::kProjection, projection_name(view.type));
         const double fov[2] = {view.horizontal, view.vertical};
         set_floats(spec, attr::kFieldOfView, fov, 2);
         float m[16];
         if (world_to_camera(view, m)) spec.attribute("worldtocamera", OIIO::TypeMatrix44, m);
     },
     [](WriteContext& c) {
         const auto options = text(c.spec, attr::kView);
         if (!options) {
             if (c.header().has_view()) c.header().remove_variable("VIEW");
             return Status();
         }
         radiance::View view;
         view.apply_options(*options);
         if (c.header().has_view() && c.header().view().to_options() == view.to_options())
             return Status();
         c.header().remove_variable("VIEW");
         c.header().add_view(view);
         return Status();
     }},

    {"rad:FRAME <-> FRAME", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (p.header.frame()) spec.attribute(attr::kFrame, *p.header.frame());
     },
     [](WriteContext& c) {
         const auto frame = number(c.spec, attr::kFrame);
         const std::optional<int> wanted =
             frame ? std::optional<int>(static_cast<int>(std::lround(*frame))) : std::nullopt;
         if (c.header().frame() == wanted) return Status();
         c.header().remove_variable("FRAME");
         if (wanted) c.header().add_frame(*wanted);
         return Status();
     }},

    {"rad:WavelengthSplits, rad:BandCentres <-> WAVELENGTH_SPLITS, NCOMP", Scope::Pictures,
     [](const PictureMetadata& p, ImageSpec& spec) {
         if (p.format.model != ColourModel::Spectral) return;
         const auto splits = radiance::wavelength_splits_of(p.header);
         set_floats(spec, attr::kWavelengthSplits, splits.data(), 4);
         const auto centres = radiance::band_centres(p.format.channels, splits);
         set_floats(spec, attr::kBandCentres, centres.data(), static_cast<int>(centres.size()));
     },
     [](WriteContext& c) {
         InfoHeader& h = c.header();
         // Radiance 6 writes NCOMP=3 and WAVELENGTH_SPLITS (the bands of R, G and B) in RGB
         // pictures too: a line that still holds stays where it was. Splits of a spectral
         // picture (the reader's rad:WavelengthSplits) say nothing about RGB made from it.
         if (h.ncomp() && h.ncomp() != c.picture.format.channels) h.remove_variable("NCOMP");
         if (c.picture.format.model != ColourModel::Spectral) {
             if (c.spec.find_attribute(attr::kWavelengthSplits))
                 h.remove_variable("WAVELENGTH_SPLITS");
             return Status();
         }
         const auto wanted = float_array<4>(c.spec, attr::kWavelengthSplits)
                                 .value_or(radiance::kDefaultWavelengthSplits);
         if (same_floats(radiance::wavelength_splits_of(h), wanted)) return Status();
         h.remove_variable("WAVELENGTH_SPLITS");
         h.add_wavelength_splits(wanted);
         return Status();
     }},

    // Read only: the writer sets FORMAT from the pixel format, and the colour space follows from
    // the chromaticities.
    {"rad:Format, oiio:ColorSpace <- FORMAT, PRIMARIES", Scope::Pictures,
     [](const PictureMetadata& p, ImageSpec& spec) {
         spec.attribute(attr::kFormat, p.format.format_name());
         const auto chromaticities = radiance::pixel_chromaticities(p.format, p.header);
         if (!chromaticities) return;
         // The attribute itself, not ImageSpec::set_colorspace: what that adds is clearing other
         // colour hints (gamma, EXIF and TIFF colour tags) that a spec this reader fills never
         // has, and OIIO 3 pays several microseconds for it on every open.
         spec.attribute("oiio:ColorSpace", colour_space_name(*chromaticities));
     },
     [](WriteContext&) { return Status(); }},

    // The lines themselves, the identification line ("#?RADIANCE", "#?RGBE") first when the file
    // has one; writing consumed them before the rows ran. Empty ones are left out: a picture with
    // no history has no rad:History.
    {"rad:Header, rad:History <- the header lines", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         std::vector<std::string> all = p.header.lines();
         if (!p.header.id_line().empty()) all.insert(all.begin(), p.header.id_line());
         const std::string header = joined(all), history = joined(p.header.history());
         if (!header.empty()) spec.attribute(attr::kHeader, header);
         if (!history.empty()) spec.attribute(attr::kHistory, history);
     },
     [](WriteContext&) { return Status(); }},

    // What the header reader tolerated (a degenerate PRIMARIES, an EXPOSURE of 0, a missing
    // identification line...), so that a user of OIIO is told as radiance-io info tells.
    {"rad:Warnings <- the header's warnings", Scope::Headers,
     [](const PictureMetadata& p, ImageSpec& spec) {
         const std::string warnings = joined(p.header.warnings());
         if (!warnings.empty()) spec.attribute(attr::kWarnings, warnings);
     },
     [](WriteContext&) { return Status(); }},
};

// The lines of a rad:Header or rad:History; an identification line first becomes the header's.
void add_lines(const std::string& text, InfoHeader* header) {
    std::istringstream in(text);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        if (first && line.compare(0, 2, "#?") == 0) header->set_id_line(line);
        else if (!line.empty()) header->add_line(line);
        first = false;
    }
}

}  // namespace

void metadata_to_spec(const PictureMetadata& picture, ImageSpec* spec) {
    for (const Row& row : kRows) row.read(picture, *spec);
}

void header_metadata_to_spec(const InfoHeader& header, int orientation, ImageSpec* spec) {
    PictureMetadata file;
    file.header = header;
    file.orientation = orientation;
    for (const Row& row : kRows)
        if (row.scope == Scope::Headers) row.read(file, *spec);
}

namespace {

// The header from rad:Header (else rad:History), then the rows of the scope (all rows for
// pictures) rewriting what the attributes changed.
Status rebuild_header(const ImageSpec& spec, bool picture_rows, PictureMetadata* picture) {
    picture->header = InfoHeader();
    const auto original = text(spec, attr::kHeader);
    if (original) add_lines(*original, &picture->header);
    else if (const auto history = text(spec, attr::kHistory)) add_lines(*history, &picture->header);
    // rad:Format is always set by the reader, so it also marks a picture whose header was empty
    // (OpenEXR drops an empty rad:Header).
    const bool from_radiance = original.has_value() || text(spec, attr::kFormat).has_value();
    WriteContext context{spec, *picture, from_radiance};
    for (const Row& row : kRows)
        if (picture_rows || row.scope == Scope::Headers) RADIANCE_TRY(row.write(context));
    return Status();
}

}  // namespace

Status spec_to_metadata(const ImageSpec& spec, PictureMetadata* picture) {
    return rebuild_header(spec, true, picture);
}

Status spec_to_layer_header(const ImageSpec& spec, InfoHeader* header, int* orientation) {
    PictureMetadata file;
    RADIANCE_TRY(rebuild_header(spec, false, &file));
    // A layer made from a picture's image (oiiotool --chappend keeps the first image's metadata)
    // carries its colour lines, which say nothing about depths or directions.
    for (const char* colour : {"EXPOSURE", "COLORCORR", "PRIMARIES", "WAVELENGTH_SPLITS"})
        file.header.remove_variable(colour);
    *header = std::move(file.header);
    *orientation = file.orientation;
    return Status();
}

}  // namespace radiance_plugin
