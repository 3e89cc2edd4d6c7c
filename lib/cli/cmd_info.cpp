// SPDX-License-Identifier: Apache-2.0
// radiance-io info: what a picture is, from its header and resolution line alone; octrees, render
// layers and matrices are described by cmd_octree_info.cpp and cmd_layer_info.cpp.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "layer_files.hpp"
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

// A header value that may be absent: null when it is.
template <class T>
Json or_null(const std::optional<T>& v) {
    return v ? Json(*v) : Json();
}

template <class T>
Json text_or_null(const std::optional<T>& v) {
    return v ? Json(v->to_string()) : Json();
}

Json picture_json(const PictureReader& r) {
    const InfoHeader& h = r.header();
    const Resolution& res = r.resolution();
    Json latlong;
    if (h.latlong()) latlong = {h.latlong()->latitude, h.latlong()->longitude};
    return {{"file", r.source().name()},
            {"format", h.format()},
            {"model", model_name(r.format().model)},
            {"channels", r.channels()},
            {"width", res.xres},
            {"height", res.yres},
            {"scanline_length", r.scanline_length()},
            {"scanline_count", r.scanline_count()},
            {"resolution", r.resolution_line()},
            {"flags", res.flags},
            {"orientation", res.exif_orientation()},
            {"id", h.id_line()},
            {"exposure", h.exposure()},
            {"colorcorr", h.colorcorr()},
            {"pixaspect", h.pixaspect()},
            {"primaries", or_null(h.primaries())},
            {"view", h.has_view() ? Json(h.view().to_options()) : Json()},
            {"software", or_null(h.software())},
            {"capdate", text_or_null(h.capdate())},
            {"gmt", text_or_null(h.gmt())},
            {"latlong", latlong},
            {"frame", or_null(h.frame())},
            {"ncomp", or_null(h.ncomp())},
            {"wavelength_splits", or_null(h.wavelength_splits())},
            {"lines", h.lines()},
            {"history", h.history()},
            {"warnings", h.warnings()},
            {"data_offset", r.data_offset()}};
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

int info(const std::string& path, const ZBufferSize& zbuffer, bool json) {
    std::unique_ptr<ByteSource> source;
    Status s = open_file_source(path, &source);
    if (!s) return fail(s.describe());
    std::shared_ptr<const ByteSource> shared(std::move(source));
    FileIdentity identity;
    s = identify(*shared, &identity);
    if (!s) return fail(s.describe());
    if (identity.kind == FileKind::Octree) return run_octree_info(path, json);
    const LayerKind layer = layer_kind(path, identity.kind, zbuffer);
    if (layer != LayerKind::None) return run_layer_info(path, layer, zbuffer, json);

    // Anything else is read as a picture, whose reader says what is wrong with it, or what it is.
    std::unique_ptr<PictureReader> reader;
    s = PictureReader::open(shared, ReaderOptions{}, &reader);
    if (!s) return fail(s.describe());
    if (json) print_json(picture_json(*reader));
    else print_picture(*reader);
    return kExitOk;
}

}  // namespace

void print_json(const Json& j) {
    // One line; header bytes that are not UTF-8 become U+FFFD rather than failing the output.
    const std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
    std::printf("%s\n", text.c_str());
}

Command info_command(CLI::App& program) {
    struct InfoArgs {
        std::string path;
        bool json = false;
        ZBufferSize zbuffer;
    };
    auto a = std::make_shared<InfoArgs>();
    CLI::App* cmd = program.add_subcommand(
        "info",
        "Describe a picture, octree, render layer (depth, normals, identifiers, z-buffer) or "
        "matrix: format, size, orientation, header.");
    cmd->add_option("FILE", a->path, "A Radiance picture, octree, render layer or matrix")
        ->required();
    cmd->add_flag("--json", a->json, "One JSON object instead of text");
    add_zbuffer_options(cmd, &a->zbuffer);
    return {cmd, [a](const Args&) { return info(a->path, a->zbuffer, a->json); }};
}

}  // namespace radiance::cli
