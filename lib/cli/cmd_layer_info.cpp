// SPDX-License-Identifier: Apache-2.0
// radiance-io info on a render layer (depth, normals, identifiers, z-buffer) or a matrix: its size,
// orientation and the header variables of its kind, read without decoding the data.
#include <strings.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "layer_files.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/matrix.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/zbuffer.hpp"

namespace radiance::cli {

void add_zbuffer_options(CLI::App* cmd, ZBufferSize* size) {
    cmd->add_option("--zbuffer-resolution", size->resolution,
                    "Read FILE as a raw z-buffer of this size, given as a resolution line "
                    "(e.g. \"-Y 480 +X 640\")")
        ->type_name("\"LINE\"");
    cmd->add_option("--zbuffer-picture", size->picture,
                    "Read FILE as a raw z-buffer of this picture's size (default for a .zbf: the "
                    "picture of the same name beside it)")
        ->type_name("PICTURE");
}

LayerKind layer_kind(const std::string& path, FileKind kind, const ZBufferSize& zbuffer) {
    // Asked for, any file is a z-buffer: it has no content of its own to be told by.
    if (zbuffer.given()) return LayerKind::ZBuffer;
    switch (kind) {
        case FileKind::DepthMap: return LayerKind::Depth;
        case FileKind::NormalMap: return LayerKind::Normal;
        case FileKind::IdentifierMap: return LayerKind::Identifier;
        case FileKind::Matrix: return LayerKind::Matrix;
        default: break;
    }
    // The name alone is not enough: only bytes that are nothing else, and a picture to size them.
    const bool zbf_name =
        path.size() > 4 && strcasecmp(path.c_str() + path.size() - 4, ".zbf") == 0;
    return zbf_name && kind == FileKind::Unknown ? LayerKind::ZBuffer : LayerKind::None;
}

Status open_zbuffer(const std::string& path, const ZBufferSize& zbuffer,
                    std::unique_ptr<ZBufferReader>* out, std::string* size_from) {
    Resolution res;
    if (!zbuffer.resolution.empty()) {
        RADIANCE_TRY(parse_resolution(zbuffer.resolution, &res).in_source("--zbuffer-resolution"));
        *size_from = "--zbuffer-resolution";
    } else {
        std::string picture = zbuffer.picture;
        if (picture.empty()) RADIANCE_TRY(find_zbuffer_picture(path, &picture));
        RADIANCE_TRY(picture_resolution(picture, &res));
        *size_from = picture;
    }
    std::unique_ptr<ByteSource> source;
    RADIANCE_TRY(open_file_source(path, &source));
    return ZBufferReader::open(std::move(source), res, LayerReaderOptions{}, out);
}

namespace {

// The stored raster's size and orientation, as info gives them for pictures. A layer sized by
// NROWS= and NCOLS= has no resolution line (null).
Json raster_json(const Resolution& res, bool has_line) {
    return {{"width", res.xres},
            {"height", res.yres},
            {"scanline_length", res.scanline_length()},
            {"scanline_count", res.scanline_count()},
            {"resolution", has_line ? Json(res.to_string()) : Json()},
            {"flags", res.flags},
            {"orientation", res.exif_orientation()}};
}

// The header's history: its lines that are no variable of the header's own or of the layer's
// (REFDEPTH, which info reports on its own).
std::vector<std::string> layer_history(const InfoHeader& h) {
    std::vector<std::string> history = h.history();
    history.erase(std::remove_if(history.begin(), history.end(),
                                 [](const std::string& l) { return l.rfind("REFDEPTH=", 0) == 0; }),
                  history.end());
    return history;
}

void add_header_json(const InfoHeader& h, Json* j) {
    (*j)["view"] = h.has_view() ? Json(h.view().to_options()) : Json();
    (*j)["lines"] = h.lines();
    (*j)["history"] = layer_history(h);
    (*j)["warnings"] = h.warnings();
}

void print_raster(const Resolution& res, bool has_line) {
    std::printf("  size         %d x %d\n", res.xres, res.yres);
    std::printf("  resolution   %s (%d scanlines of %d pixels, EXIF orientation %d)\n",
                has_line ? res.to_string().c_str() : "(none: NROWS/NCOLS)", res.scanline_count(),
                res.scanline_length(), res.exif_orientation());
}

void print_header(const InfoHeader& h) {
    if (h.has_view()) std::printf("  view         %s\n", h.view().to_options().c_str());
    const std::vector<std::string> history = layer_history(h);
    if (!history.empty()) {
        std::printf("  history\n");
        for (const std::string& l : history) std::printf("    %s\n", l.c_str());
    }
    for (const std::string& w : h.warnings()) std::printf("  warning      %s\n", w.c_str());
}

int depth_info(const std::string& path, bool json) {
    std::unique_ptr<DepthMapReader> r;
    Status s = DepthMapReader::open_file(path, LayerReaderOptions{}, &r);
    if (!s) return fail(s.describe());
    const std::string unit = depth_unit(r->reference_depth_text());
    if (json) {
        Json j = {{"file", path}, {"kind", "depth"}, {"format", kDepthMapFormat}};
        j.update(raster_json(r->resolution(), r->has_resolution_line()));
        j["refdepth"] = r->has_reference_depth() ? Json(r->reference_depth_text()) : Json();
        j["reference_depth"] = r->reference_depth();
        j["depth_unit"] = unit.empty() ? Json() : Json(unit);
        add_header_json(r->header(), &j);
        print_json(j);
        return kExitOk;
    }
    std::printf("%s:\n", path.c_str());
    std::printf("  format       %s (depth map)\n", kDepthMapFormat);
    print_raster(r->resolution(), r->has_resolution_line());
    if (r->has_reference_depth())
        std::printf("  refdepth     %s (%g%s%s)\n", r->reference_depth_text().c_str(),
                    r->reference_depth(), unit.empty() ? "" : " ", unit.c_str());
    else std::printf("  refdepth     (none: 1 assumed)\n");
    print_header(r->header());
    return kExitOk;
}

int normal_info(const std::string& path, bool json) {
    std::unique_ptr<NormalMapReader> r;
    Status s = NormalMapReader::open_file(path, LayerReaderOptions{}, &r);
    if (!s) return fail(s.describe());
    if (json) {
        Json j = {{"file", path}, {"kind", "normal"}, {"format", kNormalMapFormat}};
        j.update(raster_json(r->resolution(), r->has_resolution_line()));
        add_header_json(r->header(), &j);
        print_json(j);
        return kExitOk;
    }
    std::printf("%s:\n", path.c_str());
    std::printf("  format       %s (normal map)\n", kNormalMapFormat);
    print_raster(r->resolution(), r->has_resolution_line());
    print_header(r->header());
    return kExitOk;
}

int identifier_info(const std::string& path, bool json) {
    std::unique_ptr<IdentifierMapReader> r;
    Status s = IdentifierMapReader::open_file(path, LayerReaderOptions{}, &r);
    if (!s) return fail(s.describe());
    const std::string format = identifier_map_format(r->index_bytes());
    const std::vector<std::string>& names = r->identifiers();
    if (json) {
        Json j = {{"file", path}, {"kind", "identifier"}, {"format", format}};
        j.update(raster_json(r->resolution(), true));
        j["index_bits"] = 8 * r->index_bytes();
        j["identifier_count"] = names.size();
        j["identifiers"] = names;
        j["table_offset"] = r->table_offset();
        add_header_json(r->header(), &j);
        print_json(j);
        return kExitOk;
    }
    std::printf("%s:\n", path.c_str());
    std::printf("  format       %s (identifier map, %d-bit indices)\n", format.c_str(),
                8 * r->index_bytes());
    print_raster(r->resolution(), true);
    std::printf("  identifiers  %zu\n", names.size());
    for (size_t i = 0; i < names.size(); ++i) std::printf("    %zu  %s\n", i, names[i].c_str());
    print_header(r->header());
    return kExitOk;
}

int zbuffer_info(const std::string& path, const ZBufferSize& zbuffer, bool json) {
    std::unique_ptr<ZBufferReader> r;
    std::string size_from;
    Status s = open_zbuffer(path, zbuffer, &r, &size_from);
    if (!s) return fail(s.describe());
    if (json) {
        Json j = {{"file", path}, {"kind", "zbuffer"}, {"format", nullptr}};
        j.update(raster_json(r->resolution(), true));
        j["size_from"] = size_from;
        print_json(j);
        return kExitOk;
    }
    std::printf("%s:\n", path.c_str());
    std::printf("  format       raw z-buffer (float32, little-endian, no header)\n");
    print_raster(r->resolution(), true);
    std::printf("  size from    %s\n", size_from.c_str());
    return kExitOk;
}

int matrix_info(const std::string& path, bool json) {
    std::unique_ptr<MatrixReader> r;
    Status s = MatrixReader::open_file(path, MatrixReaderOptions{}, &r);
    if (!s) return fail(s.describe());
    const MatrixFormat format = r->format();
    const char* order = byte_order(*r);
    if (json) {
        Json j = {{"file", path},
                  {"kind", "matrix"},
                  {"format", matrix_format_name(format)},
                  {"has_format", r->has_format()},
                  {"rows", r->rows()},
                  {"columns", r->columns()},
                  {"components", r->components()},
                  {"byte_order", order ? Json(order) : Json()},
                  {"has_resolution_line", r->has_resolution_line()}};
        const auto& wl = r->wavelength_splits();
        j["wavelength_splits"] = r->components() > 3 ? Json({wl[0], wl[1], wl[2], wl[3]}) : Json();
        j["data_offset"] = r->data_offset();
        add_header_json(r->header(), &j);
        print_json(j);
        return kExitOk;
    }
    std::printf("%s:\n", path.c_str());
    std::printf("  format       %s (matrix%s)\n", matrix_format_name(format),
                r->has_format() ? "" : ", no FORMAT line: text assumed");
    std::printf("  size         %d rows x %d columns x %d components\n", r->rows(), r->columns(),
                r->components());
    if (order) std::printf("  byte order   %s\n", order);
    if (r->components() > 3) {
        const auto& wl = r->wavelength_splits();
        std::printf("  wavelengths  %g %g %g %g\n", wl[0], wl[1], wl[2], wl[3]);
    }
    print_header(r->header());
    return kExitOk;
}

}  // namespace

std::string depth_unit(const std::string& refdepth) {
    const size_t slash = refdepth.find('/');
    if (slash == std::string::npos) return {};
    const size_t begin = refdepth.find_first_not_of(" \t", slash + 1);
    if (begin == std::string::npos) return {};
    return refdepth.substr(begin, refdepth.find_last_not_of(" \t\r") + 1 - begin);
}

const char* byte_order(const MatrixReader& r) {
    if (r.format() != MatrixFormat::Float && r.format() != MatrixFormat::Double) return nullptr;
    // Without BigEndian= Radiance reads binary matrices in the machine's order: little-endian.
    return r.header().big_endian().value_or(false) ? "big-endian" : "little-endian";
}

int run_layer_info(const std::string& path, LayerKind kind, const ZBufferSize& zbuffer, bool json) {
    switch (kind) {
        case LayerKind::Depth: return depth_info(path, json);
        case LayerKind::Normal: return normal_info(path, json);
        case LayerKind::Identifier: return identifier_info(path, json);
        case LayerKind::ZBuffer: return zbuffer_info(path, zbuffer, json);
        case LayerKind::Matrix: return matrix_info(path, json);
        case LayerKind::None: break;
    }
    return fail(path + ": not a render layer or matrix");
}

}  // namespace radiance::cli
