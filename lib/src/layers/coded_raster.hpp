// SPDX-License-Identifier: Apache-2.0
// Internal: what Radiance's depth, normal and identifier maps share. Each is an information
// header, a resolution line (depth and normal maps may give NROWS= and NCOLS= instead), then one
// fixed-size big-endian code per pixel in file order; so any scanline's codes sit at a known
// offset, and reading is positional and needs no index.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/executor.hpp"
#include "radiance/info_header.hpp"
#include "radiance/layer_options.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance::detail {

// What a kind of map expects of its file.
struct CodedRasterKind {
    const char* name;       // "depth map": the subject of error messages
    int code_bytes;         // 1, 2, 3 or 4
    int decoded_bytes;      // what a pixel decodes to: 4 (float, index) or 12 (normal)
    int ncomp;              // the NCOMP= a header may give; another value is refused
    bool size_from_header;  // NROWS= and NCOLS= may stand in for the resolution line
};

struct CodedRaster {
    std::shared_ptr<const ByteSource> source;
    InfoHeader header;
    Resolution resolution;
    bool has_resolution_line = false;
    int64_t data_offset = 0;
    int code_bytes = 0;
    // LayerReaderOptions' threads, executor and min_pixels_per_thread.
    int threads = 1;
    std::shared_ptr<Executor> executor;
    int64_t min_pixels_per_thread = 0;

    // Take the threading options of `options`.
    void use_threads(const LayerReaderOptions& options);

    int64_t pixels() const { return int64_t(resolution.xres) * resolution.yres; }
    int64_t data_end() const { return data_offset + pixels() * code_bytes; }
    const std::string& name() const { return source->name(); }

    // Hand the codes of file scanlines [begin, end) to `decode` in pieces: `count` codes of
    // code_bytes each at `codes`, the first being pixel `first` of the range (counted from the
    // range's first pixel). The one place decoding of a range is split up: with threads > 1 and
    // enough pixels, pieces run on the caller and the executor's helpers at once, each piece once,
    // so `decode` must be safe to call concurrently for different pieces. Fails for a range
    // outside the raster and when the source ends early (then the failure of the first piece that
    // could not be read, whichever thread read it).
    using DecodePiece = std::function<void(const uint8_t* codes, int64_t first, int64_t count)>;
    Status decode(int begin, int end, const DecodePiece& decode) const;
};

// The header of a map, with the source's name on any failure; *end receives where it ends.
Status read_layer_header(const ByteSource& source, const RasterLimits& limits, InfoHeader* header,
                         int64_t* end);

// The rest of a map of this kind whose header (ending at `header_end`) the caller has read and
// whose FORMAT it has checked: NCOMP, the size (resolution line or NROWS/NCOLS), the limits, and
// whether the file can hold every code. The raster takes the threading options too.
Status open_coded_raster(std::shared_ptr<const ByteSource> source, InfoHeader header,
                         int64_t header_end, const LayerReaderOptions& options,
                         const CodedRasterKind& kind, CodedRaster* out);

// A file opened as a source, for the readers' open_file().
Status open_file_as_source(const std::string& path, std::shared_ptr<const ByteSource>* out);

// The text before a map's codes: `header` with `format` set (the caller has removed the lines
// the kind does not pass on), the empty line, the resolution line.
std::string layer_header_text(InfoHeader header, const std::string& format,
                              const Resolution& resolution, const LayerWriterOptions& options);

// The writing side: `prologue` (the header text; nothing for a z-buffer) at open, then codes
// scanline by scanline.
class CodedRasterWriter {
public:
    static Status open(ByteSink* sink, const std::string& prologue, const Resolution& resolution,
                       int code_bytes, std::unique_ptr<CodedRasterWriter>* out);

    // Room for `count` more scanlines, or the reason there is none (sticky failure, finished,
    // past the end).
    Status check_room(int count) const;
    // Encode `count` scanlines of codes into big-endian bytes with `encode(first, n, bytes)` (n
    // codes starting at pixel `first` of the batch) and write them.
    using EncodePiece = std::function<void(int64_t first, int64_t n, uint8_t* bytes)>;
    Status write(int count, const EncodePiece& encode);
    // Check every scanline was written; write `trailer` (may be empty) and flush the sink.
    Status finish(const std::string& trailer = std::string());
    int scanlines_written() const { return written_; }
    const Resolution& resolution() const { return resolution_; }
    const std::string& name() const { return sink_->name(); }
    Status fail(Status s);  // record a failure (sticky) and return it

private:
    ByteSink* sink_ = nullptr;
    Resolution resolution_;
    int code_bytes_ = 0;
    int written_ = 0;
    bool finished_ = false;
    Status failed_;
    std::vector<uint8_t> buffer_;
};

// Big-endian codes, as Radiance's putint() writes them and getint() reads them.
inline int32_t read_be_signed(const uint8_t* p, int bytes) {
    uint32_t u = 0;
    for (int i = 0; i < bytes; ++i) u = (u << 8) | p[i];
    const int shift = 32 - 8 * bytes;
    return static_cast<int32_t>(u << shift) >> shift;  // sign-extend from the first byte
}
inline uint32_t read_be_unsigned(const uint8_t* p, int bytes) {
    uint32_t u = 0;
    for (int i = 0; i < bytes; ++i) u = (u << 8) | p[i];
    return u;
}
inline void write_be(uint32_t value, int bytes, uint8_t* p) {
    for (int i = bytes - 1; i >= 0; --i) {
        p[i] = static_cast<uint8_t>(value);
        value >>= 8;
    }
}

}  // namespace radiance::detail
