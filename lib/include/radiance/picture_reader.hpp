// SPDX-License-Identifier: Apache-2.0
// Reading a Radiance picture: header and resolution at open, scanlines on demand in any order.
//
// Open reads nothing past the resolution line. Scanline offsets are recorded as scanlines are
// decoded or skipped, so a backward jump goes straight to the recorded start and a forward jump
// only parses (never converts) the scanlines in between. Reads of disjoint or overlapping ranges
// may run on several threads at once.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/executor.hpp"
#include "radiance/info_header.hpp"
#include "radiance/limits.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

// min(32 GiB, physical memory): ReaderOptions::max_image_bytes's default.
int64_t default_max_image_bytes();

struct ReaderOptions {
    DecodeMode decode_mode = DecodeMode::Radiance;
    // Threads for multi-scanline reads, the caller's included; 0 means one per hardware thread.
    int threads = 1;
    // Where the other threads come from; null means the library's pool, shared by the process.
    std::shared_ptr<Executor> executor;
    // ... but no more than one per this many pixels read, as waking a thread and finding where
    // its share begins costs the same however small the share: a smaller one does not repay it.
    int64_t min_pixels_per_thread = int64_t(1) << 18;
    HeaderLimits header_limits;
    // Refused at open, before anything is allocated for the picture; the defaults are
    // OpenImageIO 3.2's own (limits:resolution, limits:imagesize_MB). Errors name the field.
    // Width or height over this many pixels.
    int64_t max_dimension = kDefaultMaxDimension;
    // Decoded pictures (width x height x channels floats) over this many bytes; the default is
    // the smaller of 32 GiB and the machine's physical memory.
    int64_t max_image_bytes = default_max_image_bytes();
    // Scanlines of more stored bytes than this.
    int64_t max_scanline_bytes = kDefaultMaxScanlineBytes;
    // Pictures decoding to more than 1 GiB of floats with more than this many decoded bytes per
    // byte of pixel data left in the file (when its size is known). New-RLE data, which Radiance
    // writes, stays under 200 to 1; only old-style runs, which no current writer makes, or crafted
    // files go further.
    int64_t max_compression_ratio = 256;
};

class PictureReader {
public:
    // Parse the picture that starts at `offset` of the source (0 for a file; the end offset of the
    // previous picture for concatenated frames).
    static Status open(std::shared_ptr<const ByteSource> source, const ReaderOptions& options,
                       std::unique_ptr<PictureReader>* out, int64_t offset = 0);
    static Status open_file(const std::string& path, const ReaderOptions& options,
                            std::unique_ptr<PictureReader>* out);
    ~PictureReader();
    PictureReader(const PictureReader&) = delete;
    PictureReader& operator=(const PictureReader&) = delete;

    const InfoHeader& header() const;
    const Resolution& resolution() const;
    const PixelFormat& format() const;
    const ByteSource& source() const;
    const ReaderOptions& options() const;
    int channels() const { return format().channels; }
    // The stored raster: scanline_length pixels per scanline, scanline_count scanlines.
    int scanline_length() const { return resolution().scanline_length(); }
    int scanline_count() const { return resolution().scanline_count(); }
    int64_t start_offset() const;
    int64_t data_offset() const;
    const std::string& resolution_line() const;

    // Decode file scanlines [begin, end) into `out`: channels() floats per pixel, scanlines
    // `row_stride` floats apart (0 means tightly packed).
    Status read_scanlines(int begin, int end, float* out, int64_t row_stride = 0);
    // The stored shared-exponent bytes, channels()+1 per pixel, packed.
    Status read_scanline_bytes(int begin, int end, uint8_t* out);
    // Where this picture's data ends (the start of a following frame, or the file size). Parses
    // any scanlines not yet seen.
    Status end_offset(int64_t* out);

    class Impl;  // the offset index, cursors and the threaded reads (lib/src/picture)

private:
    explicit PictureReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
