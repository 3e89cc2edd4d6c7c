// SPDX-License-Identifier: Apache-2.0
// radiance-io decode: pixels as little-endian float32, in file order, as pvalue -h -H -df writes;
// render layers and matrices as cmd_layer_decode.cpp says.
#include <unistd.h>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "layer_files.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/picture_reader.hpp"

namespace radiance::cli {
namespace {

struct DecodeArgs {
    std::string picture;
    std::string output;  // "-": standard output
    ReaderOptions options;
    LayerDecodeOptions layer;
    bool no_offset = false;
};

int decode(const DecodeArgs& a) {
    const std::string& output = a.output;
    std::unique_ptr<ByteSource> source;
    Status s = open_file_source(a.picture, &source);
    if (!s) return fail(s.describe());
    std::shared_ptr<const ByteSource> shared(std::move(source));
    FileIdentity identity;
    s = identify(*shared, &identity);
    if (!s) return fail(s.describe());
    const LayerKind layer = layer_kind(a.picture, identity.kind, a.layer.zbuffer);
    if (layer != LayerKind::None) {
        if (a.no_offset)
            return usage_error("decode",
                               "--no-offset is for pictures; " + a.picture + " is not one");
        return run_layer_decode(a.picture, layer, a.layer, output);
    }
    if (a.layer.world_positions)
        return usage_error("decode",
                           "--world-positions is for depth maps; " + a.picture + " is not one");
    std::unique_ptr<PictureReader> reader;
    s = PictureReader::open(shared, a.options, &reader);
    if (!s) return fail(s.describe());

    std::unique_ptr<ByteSink> sink;
    if (output == "-") {
        sink = fd_sink(STDOUT_FILENO, "standard output");
    } else {
        s = open_file_sink(output, &sink);
        if (!s) return fail(s.describe());
    }
    // Output that could not be written whole is removed, not left behind looking complete.
    auto abandon = [&](const std::string& message) {
        sink.reset();
        if (output != "-") remove_partial_output(output);
        return fail(message);
    };
    // Little-endian is this library's only host order (checked at build time below).
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                  "float32 output assumes little-endian");
    const int length = reader->scanline_length();
    const int count = reader->scanline_count();
    const size_t line_floats = static_cast<size_t>(length) * reader->channels();
    const int batch = std::max(1, static_cast<int>((8u << 20) / (line_floats * sizeof(float))));
    std::vector<float> pixels(line_floats * static_cast<size_t>(std::min(batch, count)));
    for (int y = 0; y < count; y += batch) {
        const int n = std::min(batch, count - y);
        s = reader->read_scanlines(y, y + n, pixels.data());
        if (!s) return abandon(s.describe());
        s = sink->write(pixels.data(), line_floats * static_cast<size_t>(n) * sizeof(float));
        if (!s) return abandon(s.describe());
    }
    s = sink->finish();
    if (!s) return abandon(s.describe());
    return kExitOk;
}

}  // namespace

Command decode_command(CLI::App& program) {
    auto a = std::make_shared<DecodeArgs>();
    CLI::App* cmd = program.add_subcommand(
        "decode",
        "Write the pixels as little-endian float32 in file order (as pvalue -h -H -df "
        "does); for a render layer or matrix the values of Radiance's decoders: depths "
        "(rcode_depth -r), normals x y z (rcode_norm -r), identifier indices as uint32 "
        "(rcode_ident -r -n), z-buffer depths, matrix rows (rmtxop -ff).");
    cmd->add_option("PICTURE", a->picture,
                    "The Radiance picture, render layer (.dpt, .nrm, .idx, .zbf) or matrix")
        ->required();
    cmd->add_option("OUT.f32", a->output, "Where the floats go; - for standard output")->required();
    cmd->add_flag_callback(
        "--no-offset",
        [a] {
            a->options.decode_mode = DecodeMode::NoOffset;
            a->no_offset = true;
        },
        "Values m * 2^(E-136), as OpenImageIO's builtin reader gives, not Radiance's "
        "(m + 0.5) * 2^(E-136)");
    cmd->add_option("--threads", a->options.threads,
                    "Threads to decode a picture with (0: one per core)")
        ->type_name("N")
        ->transform(decimal(0, 4096));
    cmd->add_flag("--world-positions", a->layer.world_positions,
                  "Depth maps: each pixel's world point x y z from its depth and the header's VIEW "
                  "(as rcode_depth -p)");
    add_zbuffer_options(cmd, &a->layer.zbuffer);
    return {cmd, [a](const Args&) { return decode(*a); }};
}

}  // namespace radiance::cli
