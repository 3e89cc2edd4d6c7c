// SPDX-License-Identifier: Apache-2.0
// Writing a Radiance picture scanline by scanline, in bounded memory.
#pragma once

#include <cstdint>
#include <memory>

#include "radiance/byte_io.hpp"
#include "radiance/executor.hpp"
#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

struct WriterOptions {
    // Scanlines of this length up to 32767 are run-length encoded; others are written flat.
    // Radiance 6.0a uses 17; older readers are happy with 8 and above.
    int min_rle_length = 17;
    // Threads for multi-scanline writes, the caller's included; 0 means one per hardware thread.
    // The bytes written do not depend on it.
    int threads = 1;
    // Where the other threads come from; null means the library's pool, shared by the process.
    std::shared_ptr<Executor> executor;
    ResolutionStyle resolution_style = ResolutionStyle::RightAligned;
};

class PictureWriter {
public:
    // Writes the header at once. `header` supplies history and variables; the writer sets FORMAT
    // from `format` and, for spectral pictures, adds NCOMP when the header lacks the right one.
    // The sink must outlive the writer.
    static Status open(ByteSink* sink, const InfoHeader& header, const PixelFormat& format,
                       const Resolution& resolution, const WriterOptions& options,
                       std::unique_ptr<PictureWriter>* out);

    // The next `count` file scanlines: format().channels floats per pixel, packed.
    Status write_scanlines(int count, const float* pixels);
    // The next `count` scanlines as shared-exponent bytes (channels+1 per pixel), packed.
    Status write_scanline_bytes(int count, const uint8_t* pixels);
    // Check every scanline was written and flush the sink. A picture is complete only when this
    // succeeds.
    Status finish();

    ~PictureWriter();
    PictureWriter(const PictureWriter&) = delete;
    PictureWriter& operator=(const PictureWriter&) = delete;
    const PixelFormat& format() const;
    const Resolution& resolution() const;
    int scanlines_written() const;

    class Impl;  // the encoding in batches and its buffers (lib/src/picture)

private:
    explicit PictureWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
