// SPDX-License-Identifier: Apache-2.0
// Internal: what a PictureReader holds, and its reads (picture_reader.cpp for one thread,
// picture_reader_threads.cpp for several).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "radiance/byte_cursor.hpp"
#include "radiance/picture_reader.hpp"

namespace radiance {

class PictureReader::Impl {
public:
    Impl(std::shared_ptr<const ByteSource> source, const ReaderOptions& options, int64_t offset)
        : source_(std::move(source)), options_(options), start_offset_(offset) {}
    // Read the header and resolution line, and check the picture can be what they say.
    Status parse();

    Status read_scanlines(int begin, int end, float* out, int64_t row_stride);
    Status read_scanline_bytes(int begin, int end, uint8_t* out);
    Status end_offset(int64_t* out);

private:
    friend class PictureReader;  // for the accessors
    int scanline_length() const { return resolution_.scanline_length(); }
    int scanline_count() const { return resolution_.scanline_count(); }
    // Make the start offsets of scanlines [0, s] known, parsing with `in` (repositioned).
    Status index_through(int s, ByteCursor& in);
    Status index_through(int s);
    // Add to the index the starts of scanlines first, first + 1, ... (count of them) that
    // continue it; the rest are known already or cannot be added yet.
    void record_offsets(int first, const int64_t* starts, size_t count);
    int64_t scanline_offset(int s);
    bool indexed_through(int s);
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
    Status locate(Status s, int scanline, int64_t offset) const;

    const std::shared_ptr<const ByteSource> source_;
    const ReaderOptions options_;
    const int64_t start_offset_;
    InfoHeader header_;
    Resolution resolution_;
    std::string resolution_line_;
    PixelFormat format_;
    int64_t data_offset_ = 0;
    // offsets_[s] is the start of scanline s, for every s < offsets_.size(); one more entry, the
    // end of the data, once every scanline has been seen.
    std::vector<int64_t> offsets_;
    std::mutex index_mutex_;
    // The cursor of single-threaded reads, kept for the next read that continues where it ended
    // (and dropped, with its buffer, by a read that reaches the last scanline).
    std::unique_ptr<ByteCursor> sequential_;
    int sequential_next_ = -1;
    std::mutex sequential_mutex_;
};

}  // namespace radiance
