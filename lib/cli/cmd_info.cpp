// SPDX-License-Identifier: Apache-2.0
// radiance-io info: what a picture is, from its header and resolution line alone.
#include <cstdio>

#include "commands.hpp"
#include "json_writer.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/picture_reader.hpp"

namespace radiance::cli {
namespace {

const char* model_name(ColourModel m) {
    switch (m) {
        case ColourModel::Rgb: return "rgb";
        case ColourModel::Xyz: return "xyz";
        case ColourModel::Spectral: return "spectral";
    }
    return "";
}

template <class T>
void optional_text(JsonWriter& j, const char* key, const std::optional<T>& v) {
    if (v) j.value(key, v->to_string());
    else j.null(key);
}

std::string picture_json(const PictureReader& r) {
    const InfoHeader& h = r.header();
    const Resolution& res = r.resolution();
    JsonWriter j;
    j.begin_object();
    j.value("file", r.source().name());
    j.value("format", h.format());
    j.value("model", model_name(r.format().model));
    j.value("channels", r.channels());
    j.value("width", res.xres);
    j.value("height", res.yres);
    j.value("scanline_length", r.scanline_length());
    j.value("scanline_count", r.scanline_count());
    j.value("resolution", r.resolution_line());
    j.value("flags", res.flags);
    j.value("orientation", res.exif_orientation());
    j.value("id", h.id_line());
    j.value("exposure", h.exposure());
    j.numbers("colorcorr", h.colorcorr().data(), 3);
    j.value("pixaspect", h.pixaspect());
    if (h.primaries()) j.numbers("primaries", h.primaries()->data(), 8);
    else j.null("primaries");
    if (h.has_view()) j.value("view", h.view().to_options());
    else j.null("view");
    if (h.software()) j.value("software", *h.software());
    else j.null("software");
    optional_text(j, "capdate", h.capdate());
    optional_text(j, "gmt", h.gmt());
    if (h.latlong()) {
        const double ll[2] = {h.latlong()->latitude, h.latlong()->longitude};
        j.numbers("latlong", ll, 2);
    } else {
        j.null("latlong");
    }
    if (h.frame()) j.value("frame", *h.frame());
    else j.null("frame");
    if (h.ncomp()) j.value("ncomp", *h.ncomp());
    else j.null("ncomp");
    if (h.wavelength_splits()) j.numbers("wavelength_splits", h.wavelength_splits()->data(), 4);
    else j.null("wavelength_splits");
    j.begin_array("lines");
    for (const std::string& l : h.lines()) j.value(nullptr, l);
    j.end_array();
    j.begin_array("history");
    for (const std::string& l : h.history()) j.value(nullptr, l);
    j.end_array();
    j.begin_array("warnings");
    for (const std::string& w : h.warnings()) j.value(nullptr, w);
    j.end_array();
    j.value("data_offset", static_cast<long long>(r.data_offset()));
    j.end_object();
    return j.text();
}

void print_picture(const PictureReader& r) {
    const InfoHeader& h = r.header();
    const Resolution& res = r.resolution();
    std::printf("%s:\n", r.source().name().c_str());
    std::printf("  format       %s (%s, %d channels)\n",
                h.has_format() ? h.format().c_str() : "(none: RGBE assumed)",
                model_name(r.format().model), r.channels());
    std::printf("  size         %d x %d\n", res.xres, res.yres);
    std::printf("  resolution   %s (%d scanlines of %d pixels, EXIF orientation %d)\n",
                r.resolution_line().c_str(), r.scanline_count(), r.scanline_length(),
                res.exif_orientation());
    if (h.has_exposure()) std::printf("  exposure     %g\n", h.exposure());
    if (h.has_colorcorr())
        std::printf("  colorcorr    %g %g %g\n", h.colorcorr()[0], h.colorcorr()[1],
                    h.colorcorr()[2]);
    if (h.has_pixaspect()) std::printf("  pixaspect    %g\n", h.pixaspect());
    if (h.primaries()) {
        std::printf("  primaries   ");
        for (double v : *h.primaries()) std::printf(" %g", v);
        std::printf("\n");
    }
    if (h.has_view()) std::printf("  view         %s\n", h.view().to_options().c_str());
    if (h.software()) std::printf("  software     %s\n", h.software()->c_str());
    if (h.capdate()) std::printf("  capdate      %s\n", h.capdate()->to_string().c_str());
    if (h.gmt()) std::printf("  gmt          %s\n", h.gmt()->to_string().c_str());
    if (h.latlong())
        std::printf("  latlong      %g %g\n", h.latlong()->latitude, h.latlong()->longitude);
    if (h.frame()) std::printf("  frame        %d\n", *h.frame());
    if (h.ncomp()) std::printf("  ncomp        %d\n", *h.ncomp());
    if (h.wavelength_splits()) {
        const auto& wl = *h.wavelength_splits();
        std::printf("  wavelengths  %g %g %g %g\n", wl[0], wl[1], wl[2], wl[3]);
    }
    const std::vector<std::string> history = h.history();
    if (!history.empty()) {
        std::printf("  history\n");
        for (const std::string& l : history) std::printf("    %s\n", l.c_str());
    }
    for (const std::string& w : h.warnings()) std::printf("  warning      %s\n", w.c_str());
}

}  // namespace

int run_info(const Args& args) {
    std::string path;
    bool json = false;
    for (const std::string& a : args) {
        if (a == "--json") json = true;
        else if (!a.empty() && a[0] == '-' && a != "-")
            return usage_error("info", "unknown option " + a);
        else if (path.empty()) path = a;
        else return usage_error("info", "one FILE only");
    }
    if (path.empty()) return usage_error("info", "missing FILE");

    std::unique_ptr<ByteSource> source;
    Status s = open_file_source(path, &source);
    if (!s) return fail(s.describe());
    std::shared_ptr<const ByteSource> shared(std::move(source));
    FileIdentity identity;
    s = identify(*shared, &identity);
    if (!s) return fail(s.describe());
    if (identity.kind == FileKind::Octree) return run_octree_info(args);

    // Anything else is read as a picture, whose reader says what is wrong with it, or what it is.
    std::unique_ptr<PictureReader> reader;
    s = PictureReader::open(shared, ReaderOptions{}, &reader);
    if (!s) return fail(s.describe());
    if (json) std::printf("%s\n", picture_json(*reader).c_str());
    else print_picture(*reader);
    return kExitOk;
}

}  // namespace radiance::cli
