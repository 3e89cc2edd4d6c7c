// SPDX-License-Identifier: Apache-2.0
// radiance-io encode: float32 values (file order) into a Radiance picture, depth map, normal map or
// matrix, written as Radiance's own encoders write them (rcode_depth, rcode_norm, rmtxop).
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>

#include "commands.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/matrix.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance::cli {
namespace {

enum class Kind { Picture, Depth, Normal, Matrix };

struct EncodeArgs {
    std::string input, output;
    Kind kind = Kind::Picture;
    PixelFormat format;
    Resolution res;
    WriterOptions options;
    std::vector<std::string> header_lines;
    bool no_history = false;
    std::string refdepth;  // depth maps
    MatrixFormat matrix_format = MatrixFormat::Float;
    int components = 3;  // matrices
};

// A writer of one kind, behind the same two calls: lines (scanlines, or a matrix's rows) of
// line_floats() floats each, then finish.
struct Output {
    std::function<Status(int count, const float* values)> write;
    std::function<Status()> finish;
};

// Values a pixel (a matrix element) holds, and the lines of the file.
size_t pixel_floats(const EncodeArgs& a) {
    switch (a.kind) {
        case Kind::Picture: return static_cast<size_t>(a.format.channels);
        case Kind::Depth: return 1;
        case Kind::Normal: return 3;
        case Kind::Matrix: return static_cast<size_t>(a.components);
    }
    return 1;
}
size_t line_floats(const EncodeArgs& a) {
    // A matrix's WIDTH and HEIGHT are its columns and rows, stored row by row.
    const int length = a.kind == Kind::Matrix ? a.res.xres : a.res.scanline_length();
    return static_cast<size_t>(length) * pixel_floats(a);
}
int line_count(const EncodeArgs& a) {
    return a.kind == Kind::Matrix ? a.res.yres : a.res.scanline_count();
}

Status open_output(const EncodeArgs& a, const InfoHeader& header, ByteSink* sink, Output* out) {
    const Resolution& res = a.res;
    switch (a.kind) {
        case Kind::Picture: {
            std::unique_ptr<PictureWriter> w;
            RADIANCE_TRY(PictureWriter::open(sink, header, a.format, res, a.options, &w));
            std::shared_ptr<PictureWriter> shared = std::move(w);
            *out = {[shared](int n, const float* v) { return shared->write_scanlines(n, v); },
                    [shared] { return shared->finish(); }};
            return Status();
        }
        case Kind::Depth: {
            std::unique_ptr<DepthMapWriter> w;
            RADIANCE_TRY(
                DepthMapWriter::open(sink, header, a.refdepth, res, LayerWriterOptions{}, &w));
            std::shared_ptr<DepthMapWriter> shared = std::move(w);
            *out = {[shared](int n, const float* v) { return shared->write_depths(n, v); },
                    [shared] { return shared->finish(); }};
            return Status();
        }
        case Kind::Normal: {
            std::unique_ptr<NormalMapWriter> w;
            RADIANCE_TRY(NormalMapWriter::open(sink, header, res, LayerWriterOptions{}, &w));
            std::shared_ptr<NormalMapWriter> shared = std::move(w);
            *out = {[shared](int n, const float* v) { return shared->write_normals(n, v); },
                    [shared] { return shared->finish(); }};
            return Status();
        }
        case Kind::Matrix: {
            MatrixShape shape;
            shape.rows = res.yres;
            shape.columns = res.xres;
            shape.components = a.components;
            MatrixWriterOptions options;
            options.min_rle_length = a.options.min_rle_length;
            std::unique_ptr<MatrixWriter> w;
            RADIANCE_TRY(MatrixWriter::open(sink, header, a.matrix_format, shape, options, &w));
            std::shared_ptr<MatrixWriter> shared = std::move(w);
            *out = {[shared](int n, const float* v) { return shared->write_rows(n, v); },
                    [shared] { return shared->finish(); }};
            return Status();
        }
    }
    return Status();
}

int encode(const EncodeArgs& a, const Args& words) {
    // The file records how it was made, as Radiance's programs do (unless told not to, for output
    // that must match another program's byte for byte), then the lines asked for.
    InfoHeader header;
    if (!a.no_history) {
        std::string command_line = "radiance-io encode";
        for (const std::string& w : words) command_line += " " + w;
        header.add_line(command_line);
    }
    for (const std::string& line : a.header_lines) header.add_line(line);

    std::unique_ptr<ByteSource> in;
    Status s = open_file_source(a.input, &in);
    if (!s) return fail(s.describe());

    const size_t line_bytes = line_floats(a) * sizeof(float);
    const int lines = line_count(a);
    const int64_t expected = static_cast<int64_t>(line_bytes) * lines;
    if (in->size() != expected)
        return fail(a.input + ": holds " + std::to_string(in->size()) + " bytes, but " +
                    std::to_string(a.res.xres) + "x" + std::to_string(a.res.yres) + "x" +
                    std::to_string(pixel_floats(a)) + " float32 values take " +
                    std::to_string(expected));

    std::unique_ptr<ByteSink> sink;
    s = open_file_sink(a.output, &sink);
    if (!s) return fail(s.describe());
    // A file that could not be written whole is removed, not left behind looking complete.
    auto abandon = [&](const std::string& message) {
        sink.reset();
        remove_partial_output(a.output);
        return fail(message);
    };
    Output out;
    s = open_output(a, header, sink.get(), &out);
    if (!s) return abandon(s.describe());
    const int batch = std::max(1, static_cast<int>((8u << 20) / std::max<size_t>(1, line_bytes)));
    std::vector<float> values(line_floats(a) * static_cast<size_t>(std::min(batch, lines)));
    for (int y = 0; y < lines; y += batch) {
        const int n = std::min(batch, lines - y);
        const size_t bytes = line_bytes * static_cast<size_t>(n);
        size_t got = 0;
        s = in->read_at(static_cast<int64_t>(line_bytes) * y, values.data(), bytes, &got);
        if (!s) return abandon(s.describe());
        if (got != bytes) return abandon(a.input + ": shorter than expected");
        s = out.write(n, values.data());
        if (!s) return abandon(s.describe());
    }
    s = out.finish();
    if (!s) return abandon(s.describe());
    return kExitOk;
}

}  // namespace

Command encode_command(CLI::App& program) {
    auto a = std::make_shared<EncodeArgs>();
    CLI::App* cmd = program.add_subcommand(
        "encode",
        "Write float32 values (file order) as a Radiance picture, or as a depth map, normal map "
        "or matrix as rcode_depth, rcode_norm and rmtxop write them.");
    cmd->add_option("IN.f32", a->input,
                    "Little-endian float32 values, all channels of a pixel "
                    "together, scanlines in file order (a matrix: row by row)")
        ->required();
    const CLI::Validator size = decimal(1, INT32_MAX);
    cmd->add_option("WIDTH", a->res.xres, "Pixels across (a matrix: its columns)")
        ->required()
        ->transform(size);
    cmd->add_option("HEIGHT", a->res.yres, "Pixels down (a matrix: its rows)")
        ->required()
        ->transform(size);
    cmd->add_option("OUT.hdr", a->output, "The file to write")->required();
    const CLI::Option* xyze = cmd->add_flag_callback(
        "--xyze",
        [a] {
            a->format = {ColourModel::Xyz, 3};
        },
        "CIE XYZ pixels (XYZE), not RGB");
    const CLI::Option* spectral = cmd->add_option_function<int>(
                                         "--spectral",
                                         [a](int n) {
                                             a->format = {ColourModel::Spectral, n};
                                         },
                                         "N spectral samples a pixel (Radiance_spectra), not RGB")
                                      ->type_name("N")
                                      ->transform(decimal(1, INT32_MAX));
    const CLI::Option* depth =
        cmd->add_option_function<std::string>(
               "--depth",
               [a](const std::string& refdepth) {
                   a->kind = Kind::Depth;
                   a->refdepth = refdepth;
               },
               "A depth map (16-bit_encoded_depth), one depth a pixel, with this REFDEPTH "
               "(e.g. 1/meter), as rcode_depth -d REFDEPTH writes it")
            ->type_name("REFDEPTH");
    const CLI::Option* normals = cmd->add_flag_callback(
        "--normals", [a] { a->kind = Kind::Normal; },
        "A normal map (32-bit_encoded_normal), x y z a pixel, as rcode_norm writes it");
    const CLI::Option* matrix =
        cmd->add_option_function<std::string>(
               "--matrix",
               [a](const std::string& name) {
                   if (!matrix_format_from_name(name, &a->matrix_format))
                       throw CLI::ValidationError("--matrix",
                                                  "takes ascii, float, double, 32-bit_rle_rgbe, "
                                                  "32-bit_rle_xyze or Radiance_spectra, not \"" +
                                                      name + "\"");
                   a->kind = Kind::Matrix;
               },
               "A matrix in this FORMAT (ascii, float, double, 32-bit_rle_rgbe, "
               "32-bit_rle_xyze, Radiance_spectra), as rmtxop writes it")
            ->type_name("FORMAT");
    const CLI::Option* components =
        cmd->add_option("--components", a->components,
                        "Matrices: values an element (NCOMP; default 3)")
            ->type_name("N")
            ->transform(decimal(1, INT32_MAX));
    const CLI::Option* resolution =
        cmd->add_option_function<std::string>(
               "--resolution",
               [a](const std::string& axes) {
                   if (!parse_resolution_axes(axes, &a->res.flags).ok())
                       throw CLI::ValidationError(
                           "--resolution",
                           "takes e.g. \"-Y +X\" or \"+X -Y\", not \"" + axes + "\"");
               },
               "The order and direction of the stored scanlines (default \"-Y +X\": top to bottom, "
               "left to right)")
            ->type_name("\"AXES\"");
    cmd->add_option("--min-rle", a->options.min_rle_length,
                    "Scanlines at least this long (up to 32767) are run-length encoded; "
                    "Radiance writes 17")
        ->type_name("N")
        ->transform(decimal(1, INT32_MAX));
    cmd->add_option("--threads", a->options.threads,
                    "Threads to encode a picture with (0: one per core)")
        ->type_name("N")
        ->transform(decimal(0, 4096));
    // Each --header takes one line, so a line that looks like a file name does not swallow the
    // arguments after it; the lines are kept in the command line's order.
    cmd->add_option_function<std::string>(
           "--header", [a](const std::string& line) { a->header_lines.push_back(line); },
           "A header line to add (repeatable), e.g. \"VIEW= -vtv -vp 0 0 0 ...\"")
        ->type_name("LINE")
        ->trigger_on_parse();
    cmd->add_flag("--no-history", a->no_history,
                  "Do not record radiance-io's command line in the header (the --header lines "
                  "then make all of it)");
    // Checked here rather than with CLI11's excludes(), whose notes would crowd the help lines.
    return {cmd,
            [a, xyze, spectral, depth, normals, matrix, components, resolution](const Args& words) {
                const CLI::Option* kinds[] = {xyze, spectral, depth, normals, matrix};
                int chosen = 0;
                for (const CLI::Option* o : kinds) chosen += o->count() > 0;
                if (chosen > 1)
                    return usage_error("encode",
                                       "--xyze, --spectral, --depth, --normals and --matrix "
                                       "exclude each other");
                if (components->count() > 0 && a->kind != Kind::Matrix)
                    return usage_error("encode", "--components is for matrices (--matrix)");
                if (resolution->count() > 0 && a->kind == Kind::Matrix)
                    return usage_error("encode",
                                       "--resolution is not for matrices, which are stored row "
                                       "by row");
                return encode(*a, words);
            }};
}

}  // namespace radiance::cli
