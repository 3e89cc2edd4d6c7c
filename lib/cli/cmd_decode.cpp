// SPDX-License-Identifier: Apache-2.0
// radiance-io decode: pixels as little-endian float32, in file order, as pvalue -h -H -df writes.
#include <unistd.h>
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "radiance/picture_reader.hpp"

namespace radiance::cli {

int run_decode(const Args& args) {
    std::vector<std::string> paths;
    ReaderOptions options;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--no-offset") {
            options.decode_mode = DecodeMode::NoOffset;
        } else if (a == "--threads") {
            if (i + 1 >= args.size() || !parse_count(args[++i], &options.threads))
                return usage_error("decode", "--threads takes a number (0: one per core)");
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error("decode", "unknown option " + a);
        } else {
            paths.push_back(a);
        }
    }
    if (paths.size() != 2) return usage_error("decode", "need PICTURE and OUT.f32");

    std::unique_ptr<PictureReader> reader;
    Status s = PictureReader::open_file(paths[0], options, &reader);
    if (!s) return fail(s.describe());

    std::unique_ptr<ByteSink> sink;
    if (paths[1] == "-") {
        sink = fd_sink(STDOUT_FILENO, "standard output");
    } else {
        s = open_file_sink(paths[1], &sink);
        if (!s) return fail(s.describe());
    }
    // Output that could not be written whole is removed, not left behind looking complete.
    auto abandon = [&](const std::string& message) {
        sink.reset();
        if (paths[1] != "-") remove_partial_output(paths[1]);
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

}  // namespace radiance::cli
