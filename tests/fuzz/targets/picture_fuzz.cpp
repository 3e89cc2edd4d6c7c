// SPDX-License-Identifier: Apache-2.0
// Fuzz the whole picture reader: open, then every scanline, with limits small enough that no
// input can make the fuzzer allocate much. Properties: never crash; errors name the source and an
// offset inside the input; one scanline at a time, all at once on two threads (from memory and
// from a windowed source), a windowed source and the byte interface all agree; decoded values
// are finite and non-negative; a following frame of a concatenated stream is opened too.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/picture_reader.hpp"

using namespace radiance;

namespace {

ReaderOptions small_limits(int threads) {
    ReaderOptions o;
    o.threads = threads;
    o.min_pixels_per_thread = 0;  // fuzz pictures are small: thread them anyway
    o.header_limits.max_bytes = 1 << 16;
    o.max_image_bytes = int64_t(12) << 18;  // 2^18 RGB pixels
    o.max_scanline_bytes = 1 << 16;
    return o;
}

void check_error(const Status& s, size_t size) {
    FUZZ_CHECK(s.error().source == "fuzz.hdr");
    FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Read one picture starting at `offset`; returns where it ends, or -1 when it did not read whole.
int64_t read_picture(const uint8_t* data, size_t size, int64_t offset) {
    std::shared_ptr<const ByteSource> memory = memory_source(data, size, "fuzz.hdr");
    std::unique_ptr<PictureReader> one;
    Status s = PictureReader::open(memory, small_limits(1), &one, offset);
    if (!s.ok()) {
        check_error(s, size);
        return -1;
    }
    const int length = one->scanline_length();
    const int count = one->scanline_count();
    const size_t line = static_cast<size_t>(length) * one->channels();

    // One scanline at a time, stopping at the first error.
    std::vector<float> by_line(line * count);
    int good = 0;
    Status line_status;
    for (; good < count; ++good) {
        line_status = one->read_scanlines(good, good + 1, by_line.data() + line * good);
        if (!line_status.ok()) break;
    }
    for (int k = 0; k < good; ++k)
        for (size_t i = 0; i < line; ++i) {
            const float v = by_line[line * k + i];
            FUZZ_CHECK(std::isfinite(v) && v >= 0);
        }

    // All at once on two threads, from a second reader.
    std::unique_ptr<PictureReader> two;
    FUZZ_CHECK(PictureReader::open(memory, small_limits(2), &two, offset).ok());
    std::vector<float> all(line * count);
    const Status all_status = two->read_scanlines(0, count, all.data());
    FUZZ_CHECK(all_status.ok() == line_status.ok());

    // All at once on two threads through a windowed source, whose bytes the threads copy.
    std::shared_ptr<const ByteSource> windowed = fuzz::windowed_source(data, size, "fuzz.hdr");
    std::unique_ptr<PictureReader> four;
    FUZZ_CHECK(PictureReader::open(windowed, small_limits(2), &four, offset).ok());
    std::vector<float> all_windowed(line * count);
    const Status windowed_status = four->read_scanlines(0, count, all_windowed.data());
    FUZZ_CHECK(windowed_status.ok() == line_status.ok());

    // The stored bytes through a windowed source.
    std::unique_ptr<PictureReader> three;
    FUZZ_CHECK(PictureReader::open(windowed, small_limits(1), &three, offset).ok());
    std::vector<uint8_t> bytes(static_cast<size_t>(length) * one->format().bytes_per_pixel() *
                               count);
    const Status bytes_status = three->read_scanline_bytes(0, count, bytes.data());
    FUZZ_CHECK(bytes_status.ok() == line_status.ok());

    if (!line_status.ok()) {
        check_error(line_status, size);
        FUZZ_CHECK(line_status.error().scanline == good);
        FUZZ_CHECK(all_status.error().kind == line_status.error().kind);
        FUZZ_CHECK(windowed_status.error().kind == line_status.error().kind);
        FUZZ_CHECK(bytes_status.error().kind == line_status.error().kind);
        FUZZ_CHECK(bytes_status.error().offset == line_status.error().offset);
        return -1;
    }
    FUZZ_CHECK(same_bits(by_line, all));
    FUZZ_CHECK(same_bits(by_line, all_windowed));
    std::vector<float> from_bytes(line * count);
    decode_pixels(bytes.data(), static_cast<size_t>(length) * count, one->channels(),
                  from_bytes.data(), one->options().decode_mode);
    FUZZ_CHECK(same_bits(by_line, from_bytes));

    int64_t end = -1;
    FUZZ_CHECK(one->end_offset(&end).ok());
    int64_t end_three = -1;
    FUZZ_CHECK(three->end_offset(&end_three).ok());
    FUZZ_CHECK(end == end_three);
    FUZZ_CHECK(end > offset && end <= static_cast<int64_t>(size));
    return end;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    int64_t offset = 0;
    for (int frame = 0; frame < 3 && offset >= 0 && offset < static_cast<int64_t>(size); ++frame)
        offset = read_picture(data, size, offset);
    return 0;
}
