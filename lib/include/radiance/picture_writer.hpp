// SPDX-License-Identifier: Apache-2.0
// Writing a Radiance picture scanline by scanline, in bounded memory.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

class WorkerPool;

struct WriterOptions {
    // Scanlines of this length up to 32767 are run-length encoded; others are written flat.
    // Radiance 6.0a uses 17; older readers are happy with 8 and above.
    int min_rle_length = 17;
    // Worker threads for multi-scanline writes; 0 means one per hardware thread. The bytes written
    // do not depend on it.
    int threads = 1;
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
    const PixelFormat& format() const { return format_; }
    const Resolution& resolution() const { return resolution_; }
    int scanlines_written() const { return written_; }

private:
    PictureWriter() = default;
    Status check_room(int count);
    // The encoded bytes of a run of scanlines. The buffer is left uninitialised (encoding writes
    // every byte it keeps, and untouched room costs no memory), only grows, and is reused batch
    // after batch.
    struct EncodedChunk {
        std::unique_ptr<uint8_t[]> buffer;
        size_t capacity = 0;
        size_t size = 0;
        void restart(size_t room);  // empty, with at least `room` bytes
    };
    // Encode scanlines [begin, end) of a batch given as floats (or, when floats is null, as
    // shared-exponent bytes) into out, which starts empty with room for the worst case.
    void encode_lines(const float* floats, const uint8_t* bytes, int begin, int end,
                      EncodedChunk* out, std::vector<uint8_t>* scratch) const;
    Status write_chunks(const std::vector<EncodedChunk>& chunks, int count);
    Status write_in_batches(const float* floats, const uint8_t* bytes, int count);

    ByteSink* sink_ = nullptr;
    PixelFormat format_;
    Resolution resolution_;
    WriterOptions options_;
    int written_ = 0;
    bool finished_ = false;
    Status failed_;  // sticky: once a write fails, every later call reports it
    std::unique_ptr<WorkerPool> pool_;
    // The encoded chunks of two batches (one being written while the next is encoded), and per
    // thread one scanline of pixel bytes.
    std::vector<EncodedChunk> encoded_[2];
    std::vector<std::vector<uint8_t>> scratch_;
};

}  // namespace radiance
