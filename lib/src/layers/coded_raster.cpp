// SPDX-License-Identifier: Apache-2.0
#include "coded_raster.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <vector>

#include "core/parallel_run.hpp"

namespace radiance::detail {
namespace {

// Codes are handed to decoders, and encoded by writers, this many pixels at a time: small enough
// for a piece's codes and output to stay in the second-level cache, large enough that the calls
// cost nothing.
constexpr int64_t kPiecePixels = int64_t(1) << 14;

Status bad(ErrorKind kind, const std::string& why, const std::string& name, int64_t at) {
    return Status::failure(kind, why).in_source(name).at_offset(at);
}

}  // namespace

Status read_layer_header(const ByteSource& source, const RasterLimits& limits, InfoHeader* header,
                         int64_t* end) {
    return read_info_header(source, 0, header, end, limits.header).in_source(source.name());
}

Status open_coded_raster(std::shared_ptr<const ByteSource> source, InfoHeader header,
                         int64_t header_end, const LayerReaderOptions& options,
                         const CodedRasterKind& kind, CodedRaster* out) {
    const RasterLimits& limits = options.limits;
    CodedRaster r;
    r.source = std::move(source);
    r.use_threads(options);
    const std::string& name = r.source->name();
    if (kind.ncomp > 0 && header.ncomp() && *header.ncomp() != kind.ncomp)
        return bad(ErrorKind::BadFormat,
                   std::string("a ") + kind.name + " has NCOMP=" + std::to_string(kind.ncomp) +
                       ", not " + std::to_string(*header.ncomp()),
                   name, std::max<int64_t>(0, header.variable_offset("NCOMP")));
    const int rows = header.nrows().value_or(0), cols = header.ncols().value_or(0);
    if (kind.size_from_header && rows > 0 && cols > 0) {
        // As Radiance's decoders do: with both in the header, no resolution line is read.
        r.resolution = Resolution{kStandardOrientation, cols, rows};
        r.data_offset = header_end;
    } else {
        std::string line;
        RADIANCE_TRY(read_resolution(*r.source, header_end, &r.resolution, &line, &r.data_offset));
        r.has_resolution_line = true;
    }
    r.header = std::move(header);
    r.code_bytes = kind.code_bytes;

    const std::string size = std::to_string(r.resolution.xres) + "x" +
                             std::to_string(r.resolution.yres) + " " + kind.name;
    Status limited =
        check_raster_limits(limits, r.resolution.scanline_length(), r.resolution.scanline_count(),
                            kind.decoded_bytes, r.code_bytes);
    if (!limited.ok())
        return bad(ErrorKind::TooLarge, size + ": " + limited.error().message, name, header_end);
    const int64_t file_size = r.source->size();
    if (file_size >= 0 && r.data_end() > file_size)
        return bad(ErrorKind::Truncated,
                   size + ": " + std::to_string(r.pixels()) + " codes of " +
                       std::to_string(r.code_bytes) + " bytes cannot fit in the " +
                       std::to_string(std::max<int64_t>(0, file_size - r.data_offset)) +
                       " bytes after the header",
                   name, r.data_offset);
    *out = std::move(r);
    return {};
}

void CodedRaster::use_threads(const LayerReaderOptions& options) {
    threads = options.threads;
    executor = options.executor;
    min_pixels_per_thread = options.min_pixels_per_thread;
}

Status CodedRaster::decode(int begin, int end, const DecodePiece& decode) const {
    if (begin < 0 || end > resolution.scanline_count() || begin > end)
        return Status::failure(ErrorKind::InvalidArgument,
                               "scanlines " + std::to_string(begin) + ".." + std::to_string(end) +
                                   " requested of " + std::to_string(resolution.scanline_count()))
            .in_source(name());
    const int64_t length = resolution.scanline_length();
    const int64_t total = (end - begin) * length;
    const int64_t start = data_offset + begin * length * code_bytes;
    const uint8_t* all = source->contiguous();
    // A mapped file or memory: the codes are decoded in place. The size was checked at open, but
    // a mapping of a file that shrank since is shorter.
    if (all && source->size() < start + total * code_bytes)
        return bad(ErrorKind::Truncated, "the data ends early", name(), source->size());

    // Piece k is pixels [k * kPiecePixels, ...) of the range; `buffer` holds a piece's codes when
    // the source is not in memory. Fails only for a source read that fails or comes up short.
    auto run_piece = [&](int64_t k, std::vector<uint8_t>* buffer) -> Status {
        const int64_t first = k * kPiecePixels;
        const int64_t n = std::min(kPiecePixels, total - first);
        const int64_t at = start + first * code_bytes;
        if (all) {
            decode(all + at, first, n);
            return {};
        }
        buffer->resize(static_cast<size_t>(n * code_bytes));
        size_t got = 0;
        RADIANCE_TRY(source->read_at(at, buffer->data(), buffer->size(), &got).in_source(name()));
        if (got < buffer->size())
            return bad(ErrorKind::Truncated, "the data ends early", name(),
                       at + static_cast<int64_t>(got));
        decode(buffer->data(), first, n);
        return {};
    };

    const int64_t pieces = (total + kPiecePixels - 1) / kPiecePixels;
    // Pictures' rule: at least min_pixels_per_thread pixels for each thread, here in whole pieces.
    const int64_t share =
        std::max<int64_t>(1, (min_pixels_per_thread + kPiecePixels - 1) / kPiecePixels);
    constexpr int64_t kMostInt = std::numeric_limits<int>::max();
    const int workers = choose_threads(threads, static_cast<int>(std::min(pieces, kMostInt)),
                                       static_cast<int>(std::min(share, kMostInt)));
    if (workers <= 1) {
        std::vector<uint8_t> buffer;
        for (int64_t k = 0; k < pieces; ++k) RADIANCE_TRY(run_piece(k, &buffer));
        return {};
    }

    // Pieces are claimed one at a time by whoever is running, so a helper that starts late (or
    // never) leaves the rest to the others rather than a fixed share the caller must wait for.
    // After a failure no new piece starts; the one reported is the earliest piece's, as on one
    // thread.
    std::atomic<int64_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex failure_mutex;
    int64_t failed_piece = pieces;
    Status failure;
    run_parallel(executor, workers, [&](int) {
        std::vector<uint8_t> buffer;
        while (!failed.load(std::memory_order_relaxed)) {
            const int64_t k = next.fetch_add(1, std::memory_order_relaxed);
            if (k >= pieces) return;
            Status s = run_piece(k, &buffer);
            if (!s.ok()) {
                std::lock_guard<std::mutex> lock(failure_mutex);
                if (k < failed_piece) {
                    failed_piece = k;
                    failure = std::move(s);
                }
                failed.store(true, std::memory_order_relaxed);
            }
        }
    });
    return failure;
}

Status open_file_as_source(const std::string& path, std::shared_ptr<const ByteSource>* out) {
    std::unique_ptr<ByteSource> file;
    RADIANCE_TRY(open_file_source(path, &file));
    *out = std::move(file);
    return {};
}

std::string layer_header_text(InfoHeader header, const std::string& format,
                              const Resolution& resolution, const LayerWriterOptions& options) {
    header.set_format(format);
    return header.serialize() + resolution.to_string(options.resolution_style) + "\n";
}

Status CodedRasterWriter::open(ByteSink* sink, const std::string& prologue,
                               const Resolution& resolution, int code_bytes,
                               std::unique_ptr<CodedRasterWriter>* out) {
    if (resolution.xres <= 0 || resolution.yres <= 0 || (resolution.flags & ~7) != 0)
        return Status::failure(ErrorKind::InvalidArgument,
                               "a map needs positive dimensions and a valid orientation")
            .in_source(sink->name());
    std::unique_ptr<CodedRasterWriter> w(new CodedRasterWriter);
    w->sink_ = sink;
    w->resolution_ = resolution;
    w->code_bytes_ = code_bytes;
    if (!prologue.empty()) RADIANCE_TRY(w->fail(sink->write(prologue.data(), prologue.size())));
    *out = std::move(w);
    return {};
}

Status CodedRasterWriter::fail(Status s) {
    if (!s.ok() && failed_.ok()) failed_ = s;
    return s;
}

Status CodedRasterWriter::check_room(int count) const {
    if (!failed_.ok()) return failed_;
    if (finished_)
        return Status::failure(ErrorKind::InvalidArgument, "map already finished")
            .in_source(name());
    if (count < 0 || count > resolution_.scanline_count() - written_)
        return Status::failure(ErrorKind::InvalidArgument,
                               "writing " + std::to_string(count) + " scanlines after " +
                                   std::to_string(written_) + " of " +
                                   std::to_string(resolution_.scanline_count()))
            .in_source(name());
    return {};
}

Status CodedRasterWriter::write(int count, const EncodePiece& encode) {
    RADIANCE_TRY(check_room(count));
    const int64_t total = int64_t(count) * resolution_.scanline_length();
    buffer_.resize(static_cast<size_t>(std::min(kPiecePixels, total) * code_bytes_));
    for (int64_t first = 0; first < total; first += kPiecePixels) {
        const int64_t n = std::min(kPiecePixels, total - first);
        encode(first, n, buffer_.data());
        RADIANCE_TRY(fail(sink_->write(buffer_.data(), static_cast<size_t>(n * code_bytes_))));
    }
    written_ += count;
    return {};
}

Status CodedRasterWriter::finish(const std::string& trailer) {
    if (!failed_.ok()) return failed_;
    if (finished_) return {};
    // A usage error, not a failed write: the map can still be completed.
    if (written_ != resolution_.scanline_count())
        return Status::failure(ErrorKind::InvalidArgument,
                               "map incomplete: " + std::to_string(written_) + " of " +
                                   std::to_string(resolution_.scanline_count()) +
                                   " scanlines written")
            .in_source(name());
    if (!trailer.empty()) RADIANCE_TRY(fail(sink_->write(trailer.data(), trailer.size())));
    RADIANCE_TRY(fail(sink_->finish()));
    finished_ = true;
    return {};
}

}  // namespace radiance::detail
