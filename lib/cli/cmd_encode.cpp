// SPDX-License-Identifier: Apache-2.0
// radiance-io encode: float32 pixels (file order) into a Radiance picture.
#include <cstdint>
#include <memory>

#include "commands.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance::cli {
namespace {

struct EncodeArgs {
    std::string input, output;
    PixelFormat format;
    Resolution res;
    WriterOptions options;
    std::vector<std::string> header_lines;
};

int encode(const EncodeArgs& a, const Args& words) {
    // The picture records how it was made, as Radiance's programs do, then the lines asked for.
    InfoHeader header;
    std::string command_line = "radiance-io encode";
    for (const std::string& w : words) command_line += " " + w;
    header.add_line(command_line);
    for (const std::string& line : a.header_lines) header.add_line(line);
    const PixelFormat& format = a.format;
    const Resolution& res = a.res;

    std::unique_ptr<ByteSource> in;
    Status s = open_file_source(a.input, &in);
    if (!s) return fail(s.describe());
    const size_t line_floats = static_cast<size_t>(res.scanline_length()) * format.channels;
    const int64_t expected =
        static_cast<int64_t>(line_floats * sizeof(float)) * res.scanline_count();
    if (in->size() != expected)
        return fail(a.input + ": holds " + std::to_string(in->size()) + " bytes, but " +
                    std::to_string(res.xres) + "x" + std::to_string(res.yres) + "x" +
                    std::to_string(format.channels) + " float32 values take " +
                    std::to_string(expected));

    std::unique_ptr<ByteSink> sink;
    s = open_file_sink(a.output, &sink);
    if (!s) return fail(s.describe());
    // A picture that could not be written whole is removed, not left behind looking complete.
    auto abandon = [&](const std::string& message) {
        sink.reset();
        remove_partial_output(a.output);
        return fail(message);
    };
    std::unique_ptr<PictureWriter> writer;
    s = PictureWriter::open(sink.get(), header, format, res, a.options, &writer);
    if (!s) return abandon(s.describe());
    const int batch = std::max(1, static_cast<int>((8u << 20) / (line_floats * sizeof(float))));
    std::vector<float> pixels(line_floats *
                              static_cast<size_t>(std::min(batch, res.scanline_count())));
    for (int y = 0; y < res.scanline_count(); y += batch) {
        const int n = std::min(batch, res.scanline_count() - y);
        const size_t bytes = line_floats * static_cast<size_t>(n) * sizeof(float);
        size_t got = 0;
        s = in->read_at(static_cast<int64_t>(line_floats * sizeof(float)) * y, pixels.data(), bytes,
                        &got);
        if (!s) return abandon(s.describe());
        if (got != bytes) return abandon(a.input + ": shorter than expected");
        s = writer->write_scanlines(n, pixels.data());
        if (!s) return abandon(s.describe());
    }
    s = writer->finish();
    if (!s) return abandon(s.describe());
    return kExitOk;
}

}  // namespace

Command encode_command(CLI::App& program) {
    auto a = std::make_shared<EncodeArgs>();
    CLI::App* cmd = program.add_subcommand(
        "encode", "Write float32 pixels (file order) as a Radiance picture.");
    cmd->add_option("IN.f32", a->input,
                    "Little-endian float32 values, all channels of a pixel "
                    "together, scanlines in file order")
        ->required();
    const CLI::Validator size = decimal(1, INT32_MAX);
    cmd->add_option("WIDTH", a->res.xres, "Pixels across")->required()->transform(size);
    cmd->add_option("HEIGHT", a->res.yres, "Pixels down")->required()->transform(size);
    cmd->add_option("OUT.hdr", a->output, "The picture to write")->required();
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
    cmd->add_option_function<std::string>(
           "--resolution",
           [a](const std::string& axes) {
               if (!parse_resolution_axes(axes, &a->res.flags).ok())
                   throw CLI::ValidationError(
                       "--resolution", "takes e.g. \"-Y +X\" or \"+X -Y\", not \"" + axes + "\"");
           },
           "The order and direction of the stored scanlines (default \"-Y +X\": top to bottom, "
           "left to right)")
        ->type_name("\"AXES\"");
    cmd->add_option("--min-rle", a->options.min_rle_length,
                    "Scanlines at least this long (up to 32767) are run-length encoded; "
                    "Radiance writes 17")
        ->type_name("N")
        ->transform(decimal(1, INT32_MAX));
    cmd->add_option("--threads", a->options.threads, "Threads to encode with (0: one per core)")
        ->type_name("N")
        ->transform(decimal(0, 4096));
    // Each --header takes one line, so a line that looks like a file name does not swallow the
    // arguments after it; the lines are kept in the command line's order.
    cmd->add_option_function<std::string>(
           "--header", [a](const std::string& line) { a->header_lines.push_back(line); },
           "A header line to add (repeatable)")
        ->type_name("LINE")
        ->trigger_on_parse();
    // Checked here rather than with CLI11's excludes(), whose note would crowd --xyze's help line.
    return {cmd, [a, xyze, spectral](const Args& words) {
                if (xyze->count() > 0 && spectral->count() > 0)
                    return usage_error("encode", "--xyze and --spectral exclude each other");
                return encode(*a, words);
            }};
}

}  // namespace radiance::cli
