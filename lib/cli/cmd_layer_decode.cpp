// SPDX-License-Identifier: Apache-2.0
// radiance-io decode on a render layer or matrix: the values Radiance's own decoders give, as
// little-endian 32-bit words in file order. Depth maps and z-buffers: one float per pixel
// (rcode_depth -r -ff; the z-buffer's own floats); with --world-positions three (rcode_depth -p);
// normal maps three floats per pixel (rcode_norm -r -ff); identifier maps one unsigned 32-bit
// integer per pixel, the index into the name table (rcode_ident -r -n; an integer because 24-bit
// indices do not all fit a float); matrices rows x columns x components floats (rmtxop -ff).
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "layer_files.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/matrix.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/zbuffer.hpp"

namespace radiance::cli {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the output assumes little-endian");

// Rows [begin, end) of `words` 32-bit values each into `out`.
struct Rows {
    int count = 0;
    size_t words = 0;
    std::function<Status(int begin, int end, void* out)> read;
};

int write_rows(const Rows& rows, const std::string& output) {
    std::unique_ptr<ByteSink> sink;
    if (output == "-") {
        sink = fd_sink(STDOUT_FILENO, "standard output");
    } else {
        Status s = open_file_sink(output, &sink);
        if (!s) return fail(s.describe());
    }
    auto abandon = [&](const std::string& message) {
        sink.reset();
        if (output != "-") remove_partial_output(output);
        return fail(message);
    };
    const size_t row_bytes = std::max<size_t>(1, rows.words * 4);
    const int batch = std::max(1, static_cast<int>((8u << 20) / row_bytes));
    std::vector<uint32_t> buffer(rows.words * static_cast<size_t>(std::min(batch, rows.count)));
    for (int y = 0; y < rows.count; y += batch) {
        const int n = std::min(batch, rows.count - y);
        Status s = rows.read(y, y + n, buffer.data());
        if (!s) return abandon(s.describe());
        s = sink->write(buffer.data(), rows.words * static_cast<size_t>(n) * 4);
        if (!s) return abandon(s.describe());
    }
    Status s = sink->finish();
    if (!s) return abandon(s.describe());
    return kExitOk;
}

// The reader is kept alive by the row function that uses it.
template <class Reader>
Rows scanlines(std::shared_ptr<const Reader> r, size_t per_pixel,
               Status (Reader::*read)(int, int, float*) const) {
    return {
        r->scanline_count(), per_pixel * static_cast<size_t>(r->scanline_length()),
        [r, read](int b, int e, void* o) { return ((*r).*read)(b, e, static_cast<float*>(o)); }};
}

}  // namespace

int run_layer_decode(const std::string& path, LayerKind kind, const LayerDecodeOptions& options,
                     const std::string& output) {
    if (options.world_positions && kind != LayerKind::Depth)
        return usage_error("decode",
                           "--world-positions is for depth maps; " + path + " is not one");
    const LayerReaderOptions layer_options;
    Rows rows;
    Status s;
    switch (kind) {
        case LayerKind::Depth: {
            std::unique_ptr<DepthMapReader> r;
            s = DepthMapReader::open_file(path, layer_options, &r);
            if (!s) break;
            if (options.world_positions) {
                s = r->world_position_status();
                if (!s) break;
            }
            std::shared_ptr<const DepthMapReader> shared = std::move(r);
            rows = options.world_positions
                       ? scanlines(shared, 3, &DepthMapReader::read_world_positions)
                       : scanlines(shared, 1, &DepthMapReader::read_depths);
            break;
        }
        case LayerKind::Normal: {
            std::unique_ptr<NormalMapReader> r;
            s = NormalMapReader::open_file(path, layer_options, &r);
            if (!s) break;
            rows = scanlines(std::shared_ptr<const NormalMapReader>(std::move(r)), 3,
                             &NormalMapReader::read_normals);
            break;
        }
        case LayerKind::ZBuffer: {
            std::unique_ptr<ZBufferReader> r;
            std::string size_from;
            s = open_zbuffer(path, options.zbuffer, &r, &size_from);
            if (!s) break;
            rows = scanlines(std::shared_ptr<const ZBufferReader>(std::move(r)), 1,
                             &ZBufferReader::read_depths);
            break;
        }
        case LayerKind::Identifier: {
            std::unique_ptr<IdentifierMapReader> r;
            s = IdentifierMapReader::open_file(path, layer_options, &r);
            if (!s) break;
            std::shared_ptr<const IdentifierMapReader> shared = std::move(r);
            rows = {shared->scanline_count(), static_cast<size_t>(shared->scanline_length()),
                    [shared](int b, int e, void* o) {
                        return shared->read_indices(b, e, static_cast<uint32_t*>(o));
                    }};
            break;
        }
        case LayerKind::Matrix: {
            std::unique_ptr<MatrixReader> r;
            s = MatrixReader::open_file(path, MatrixReaderOptions{}, &r);
            if (!s) break;
            std::shared_ptr<const MatrixReader> shared = std::move(r);
            rows = {
                shared->rows(),
                static_cast<size_t>(shared->columns()) * static_cast<size_t>(shared->components()),
                [shared](int b, int e, void* o) {
                    return shared->read_rows(b, e, static_cast<float*>(o));
                }};
            break;
        }
        case LayerKind::None: return fail(path + ": not a render layer or matrix");
    }
    if (!s) return fail(s.describe());
    return write_rows(rows, output);
}

}  // namespace radiance::cli
