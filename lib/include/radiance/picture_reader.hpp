// SPDX-License-Identifier: Apache-2.0
// Reading a Radiance picture: header and resolution at open, scanlines on demand in any order.
//
// Open reads nothing past the resolution line. Scanline offsets are recorded as scanlines are
// decoded or skipped, so a backward jump goes straight to the recorded start and a forward jump
// only parses (never converts) the scanlines in between. Reads of disjoint or overlapping ranges
// may run on several threads at once.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/resolution.hpp"
#include "radiance/scanline_codec.hpp"
#include "radiance/status.hpp"

namespace radiance {

class WorkerPool;

// min(32 GiB, physical memory): ReaderOptions::max_image_bytes's default.
int64_t default_max_image_bytes();

struct ReaderOptions {
    DecodeMode decode_mode = DecodeMode::Radiance;
    // Worker threads for multi-scanline reads; 0 means one per hardware thread.
    int threads = 1;
    // ... but no more than one per this many pixels read, as waking a thread and finding where
    // its share begins cost tens of microseconds. On the benchmark machine two threads decoded
    // 0.56-1 Mpx pictures 1.0-2.1 times as fast as one (best of 15, three runs each).
    int64_t min_pixels_per_thread = int64_t(1) << 18;
    HeaderLimits header_limits;
    // Refused at open, before anything is allocated for the picture; the defaults are
    // OpenImageIO 3.2's own (limits:resolution, limits:imagesize_MB). Errors name the field.
    // Width or height over this many pixels.
    int64_t max_dimension = int64_t(1) << 20;
    // Decoded pictures (width x height x channels floats) over this many bytes; the default is
    // the smaller of 32 GiB and the machine's physical memory.
    int64_t max_image_bytes = default_max_image_bytes();
    // Scanlines of more stored bytes than this.
    int64_t max_scanline_bytes = int64_t(1) << 30;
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

    const InfoHeader& header() const { return header_; }
    const Resolution& resolution() const { return resolution_; }
    const PixelFormat& format() const { return format_; }
    const ByteSource& source() const { return *source_; }
    ~PictureReader();
    const ReaderOptions& options() const { return options_; }
    int channels() const { return format_.channels; }
    // The stored raster: scanline_length pixels per scanline, scanline_count scanlines.
    int scanline_length() const { return resolution_.scanline_length(); }
    int scanline_count() const { return resolution_.scanline_count(); }
    int64_t start_offset() const { return start_offset_; }
    int64_t data_offset() const { return data_offset_; }
    const std::string& resolution_line() const { return resolution_line_; }

    // Decode file scanlines [begin, end) into `out`: channels() floats per pixel, scanlines
    // `row_stride` floats apart (0 means tightly packed).
    Status read_scanlines(int begin, int end, float* out, int64_t row_stride = 0);
    // The stored shared-exponent bytes, channels()+1 per pixel, packed.
    Status read_scanline_bytes(int begin, int end, uint8_t* out);
    // Where this picture's data ends (the start of a following frame, or the file size). Parses
    // any scanlines not yet seen.
    Status end_offset(int64_t* out);

private:
    PictureReader() = default;
    // Make the start offsets of scanlines [0, s] known.
    Status index_through(int s);
    // Add to the index the starts of scanlines first, first + 1, ... (count of them) that
    // continue it; the rest are known already or cannot be added yet.
    void record_offsets(int first, const int64_t* starts, size_t count);
    int64_t scanline_offset(int s);
    // Parse [begin, end) from a cursor standing at the start of `begin`: parse_one(s) consumes
    // scanline s; the offsets found are recorded.
    Status walk(ByteCursor& in, int begin, int end,
                const std::function<Status(int scanline)>& parse_one);
    Status decode_bytes(ByteCursor& in, int begin, int end, uint8_t* out, int64_t row_stride_bytes);
    Status decode_range(ByteCursor& in, int begin, int end, float* out, int64_t row_stride,
                        OutputCaching caching);
    Status decode_range_of_floats(ByteCursor& in, int begin, int end, float* out,
                                  int64_t row_stride, OutputCaching caching);
    // One thread: floats into `out`, or bytes into `bytes_out` when that is given.
    Status decode_sequential(int begin, int end, float* out, uint8_t* bytes_out, int64_t row_stride,
                             OutputCaching caching);
    ByteCursor& sequential_cursor(int begin);
    // Several threads (picture_reader_threads.cpp): the first decodes [begin, end) if it can tell
    // where each thread starts from the data's new-RLE records, and says whether it did; the
    // second works in any case.
    bool decode_from_markers(int begin, int end, float* out, int64_t row_stride,
                             OutputCaching caching, int threads);
    Status decode_in_chunks(int begin, int end, float* out, int64_t row_stride,
                            OutputCaching caching, int threads);
    void run_workers(int threads, const std::function<void(int)>& task);
    bool indexed_through(int s);
    Status locate(Status s, int scanline, int64_t offset) const;

    std::shared_ptr<const ByteSource> source_;
    ReaderOptions options_;
    InfoHeader header_;
    Resolution resolution_;
    std::string resolution_line_;
    PixelFormat format_;
    int64_t start_offset_ = 0;
    int64_t data_offset_ = 0;
    // offsets_[s] is the start of scanline s, for every s < offsets_.size(); one more entry, the
    // end of the data, once every scanline has been seen.
    std::vector<int64_t> offsets_;
    std::mutex index_mutex_;
    // The cursor of single-threaded reads, kept for the next read that continues where it ended.
    std::unique_ptr<ByteCursor> sequential_;
    int sequential_next_ = -1;
    std::mutex sequential_mutex_;
    // Threads for multi-scanline reads, made on the first such read; one read uses it at a time.
    std::unique_ptr<WorkerPool> pool_;
    std::mutex pool_mutex_;
};

}  // namespace radiance
