// SPDX-License-Identifier: Apache-2.0
// radiance-io encode: float32 pixels (file order) into a Radiance picture.
#include <cstdlib>
#include <cstring>

#include "commands.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance::cli {
namespace {

bool parse_positive(const std::string& s, int* out) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || v <= 0 || v > INT32_MAX) return false;
    *out = static_cast<int>(v);
    return true;
}

}  // namespace

int run_encode(const Args& args) {
    std::vector<std::string> positional;
    PixelFormat format;
    Resolution res;
    WriterOptions options;
    InfoHeader header;
    std::string command_line = "radiance-io encode";
    for (const std::string& a : args) command_line += " " + a;
    header.add_line(command_line);
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto next = [&](std::string* v) {
            if (i + 1 >= args.size()) return false;
            *v = args[++i];
            return true;
        };
        std::string v;
        if (a == "--xyze") {
            format = {ColourModel::Xyz, 3};
        } else if (a == "--spectral") {
            int n = 0;
            if (!next(&v) || !parse_positive(v, &n))
                return usage_error("encode", "--spectral takes N");
            format = {ColourModel::Spectral, n};
        } else if (a == "--resolution") {
            if (!next(&v) || !parse_resolution_axes(v, &res.flags).ok())
                return usage_error("encode", "--resolution takes e.g. \"-Y +X\" or \"+X -Y\"");
        } else if (a == "--min-rle") {
            if (!next(&v) || !parse_positive(v, &options.min_rle_length))
                return usage_error("encode", "--min-rle takes a length");
        } else if (a == "--threads") {
            if (!next(&v) || !parse_count(v, &options.threads))
                return usage_error("encode", "--threads takes a number (0: one per core)");
        } else if (a == "--header") {
            if (!next(&v)) return usage_error("encode", "--header takes a line");
            header.add_line(v);
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error("encode", "unknown option " + a);
        } else {
            positional.push_back(a);
        }
    }
    if (positional.size() != 4) return usage_error("encode", "need IN.f32 WIDTH HEIGHT OUT.hdr");
    if (!parse_positive(positional[1], &res.xres) || !parse_positive(positional[2], &res.yres))
        return usage_error("encode", "WIDTH and HEIGHT must be positive integers");

    std::unique_ptr<ByteSource> in;
    Status s = open_file_source(positional[0], &in);
    if (!s) return fail(s.describe());
    const size_t line_floats = static_cast<size_t>(res.scanline_length()) * format.channels;
    const int64_t expected =
        static_cast<int64_t>(line_floats * sizeof(float)) * res.scanline_count();
    if (in->size() != expected)
        return fail(positional[0] + ": holds " + std::to_string(in->size()) + " bytes, but " +
                    std::to_string(res.xres) + "x" + std::to_string(res.yres) + "x" +
                    std::to_string(format.channels) + " float32 values take " +
                    std::to_string(expected));

    std::unique_ptr<ByteSink> sink;
    s = open_file_sink(positional[3], &sink);
    if (!s) return fail(s.describe());
    // A picture that could not be written whole is removed, not left behind looking complete.
    const std::string& out_path = positional[3];
    auto abandon = [&](const std::string& message) {
        sink.reset();
        remove_partial_output(out_path);
        return fail(message);
    };
    std::unique_ptr<PictureWriter> writer;
    s = PictureWriter::open(sink.get(), header, format, res, options, &writer);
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
        if (got != bytes) return abandon(positional[0] + ": shorter than expected");
        s = writer->write_scanlines(n, pixels.data());
        if (!s) return abandon(s.describe());
    }
    s = writer->finish();
    if (!s) return abandon(s.describe());
    return kExitOk;
}

}  // namespace radiance::cli
