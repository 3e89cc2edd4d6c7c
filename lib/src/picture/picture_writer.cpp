// SPDX-License-Identifier: Apache-2.0
#include "radiance/picture_writer.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <vector>

#include "core/parallel_run.hpp"
#include "memory_exhaustion.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

// Scanlines are encoded in chunks of at most this many pixel bytes (small enough for a chunk's
// floats, planes and output to stay in the second-level cache), a few chunks per thread a batch.
constexpr size_t kChunkBytes = 256 << 10;
constexpr int kChunksPerThread = 4;
// ... and at least this many: a smaller chunk encodes in less time than waking a thread takes.
constexpr size_t kMinChunkBytes = 64 << 10;
// A batch is written while the next one encodes, so the last one's write is not overlapped;
// smaller chunks give a small picture at least this many batches to spread that over.
constexpr int kBatchesAtLeast = 3;

// The scanlines that hold `bytes` bytes of pixels, at least one.
int rows_of(size_t bytes, size_t line_bytes) {
    return static_cast<int>(std::max<size_t>(1, (bytes + line_bytes - 1) / line_bytes));
}

}  // namespace

class PictureWriter::Impl {
public:
    Impl(ByteSink* sink, const PixelFormat& format, const Resolution& resolution,
         const WriterOptions& options, int threads)
        : sink_(sink),
          format_(format),
          resolution_(resolution),
          options_(options),
          threads_(threads) {}
    Status write_in_batches(const float* floats, const uint8_t* bytes, int count);
    Status finish();

    ByteSink* const sink_;
    const PixelFormat format_;
    const Resolution resolution_;
    const WriterOptions options_;
    const int threads_;  // for multi-scanline writes, the caller's included
    int written_ = 0;

private:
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

    bool finished_ = false;
    Status failed_;  // sticky: once a write fails, every later call reports it
    // The encoded chunks of two batches (one being written while the next is encoded), and per
    // thread one scanline of pixel bytes.
    std::vector<EncodedChunk> encoded_[2];
    std::vector<std::vector<uint8_t>> scratch_;
};

Status PictureWriter::open(ByteSink* sink, const InfoHeader& header, const PixelFormat& format,
                           const Resolution& resolution, const WriterOptions& options,
                           std::unique_ptr<PictureWriter>* out) {
    auto invalid = [&](const std::string& why) {
        return Status::failure(ErrorKind::InvalidArgument, why).in_source(sink->name());
    };
    if (resolution.xres <= 0 || resolution.yres <= 0)
        return invalid("picture dimensions must be positive");
    if ((resolution.flags & ~7) != 0) return invalid("orientation flags out of range");
    const bool spectral = format.model == ColourModel::Spectral;
    if (spectral
            ? (format.channels < kMinSpectralChannels || format.channels > kMaxSpectralChannels)
            : format.channels != 3)
        return invalid(spectral ? "spectral pictures have 4 to 24 components"
                                : "RGB and XYZ pictures have 3 components");
    if (options.min_rle_length < 8)
        return invalid("RLE scanlines shorter than 8 pixels are not readable by every Radiance");

    const size_t line_bytes = static_cast<size_t>(resolution.scanline_length()) *
                              static_cast<size_t>(format.bytes_per_pixel());
    const int threads = choose_threads(options.threads, resolution.scanline_count(),
                                       rows_of(kMinChunkBytes, line_bytes));

    InfoHeader h = header;
    h.set_format(format.format_name());
    if (spectral && h.ncomp() != format.channels) h.add_ncomp(format.channels);
    const std::string text = h.serialize() + resolution.to_string(options.resolution_style) + "\n";
    RADIANCE_TRY(sink->write(text.data(), text.size()));
    out->reset(
        new PictureWriter(std::make_unique<Impl>(sink, format, resolution, options, threads)));
    return {};
}

PictureWriter::PictureWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

PictureWriter::~PictureWriter() = default;

const PixelFormat& PictureWriter::format() const { return impl_->format_; }
const Resolution& PictureWriter::resolution() const { return impl_->resolution_; }
int PictureWriter::scanlines_written() const { return impl_->written_; }

Status PictureWriter::Impl::check_room(int count) {
    if (!failed_.ok()) return failed_;
    if (finished_)
        return Status::failure(ErrorKind::InvalidArgument, "picture already finished")
            .in_source(sink_->name());
    if (count < 0 || count > resolution_.scanline_count() - written_)
        return Status::failure(ErrorKind::InvalidArgument,
                               "writing " + std::to_string(count) + " scanlines after " +
                                   std::to_string(written_) + " of " +
                                   std::to_string(resolution_.scanline_count()))
            .in_source(sink_->name());
    return {};
}

void PictureWriter::Impl::EncodedChunk::restart(size_t room) {
    size = 0;
    if (capacity >= room) return;
    buffer.reset(new uint8_t[room]);
    capacity = room;
}

void PictureWriter::Impl::encode_lines(const float* floats, const uint8_t* bytes, int begin,
                                       int end, EncodedChunk* out,
                                       std::vector<uint8_t>* scratch) const {
    const int length = resolution_.scanline_length();
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    const size_t line_floats = static_cast<size_t>(length) * format_.channels;
    scratch->resize(line_bytes);
    const bool spectral = format_.model == ColourModel::Spectral;
    const bool rle = !spectral && length >= options_.min_rle_length && length <= kMaxRleLength;
    const size_t room = spectral ? line_bytes : scanline4_room(length);
    out->restart(room * static_cast<size_t>(end - begin));
    for (int k = begin; k < end; ++k) {
        uint8_t* o = out->buffer.get() + out->size;
        if (floats && rle) {  // straight from floats to the planes the RLE encoder reads
            encode_pixels_to_planes(floats + line_floats * k, static_cast<size_t>(length),
                                    scratch->data(), static_cast<size_t>(length));
            out->size +=
                encode_scanline_planes(scratch->data(), static_cast<size_t>(length), length, o);
            continue;
        }
        const uint8_t* pixel_bytes = bytes + line_bytes * k;
        if (floats) {
            encode_pixels(floats + line_floats * k, static_cast<size_t>(length), format_.channels,
                          scratch->data());
            pixel_bytes = scratch->data();
        }
        if (spectral) {  // spectral pictures are always flat
            std::memcpy(o, pixel_bytes, line_bytes);
            out->size += line_bytes;
        } else {
            out->size += encode_scanline4(pixel_bytes, length, options_.min_rle_length, o);
        }
    }
}

Status PictureWriter::Impl::write_chunks(const std::vector<EncodedChunk>& chunks, int count) {
    for (int c = 0; c < count; ++c) {
        const EncodedChunk& chunk = chunks[static_cast<size_t>(c)];
        RADIANCE_TRY(sink_->write(chunk.buffer.get(), chunk.size));
    }
    return {};
}

Status PictureWriter::Impl::write_in_batches(const float* floats, const uint8_t* bytes, int count) {
    RADIANCE_TRY(check_room(count));
    const int length = resolution_.scanline_length();
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    const int threads = threads_;
    // One thread has no other to balance with, and it does not write while it encodes, so a batch
    // is one chunk: two chunk buffers then take turns. With four chunks a batch there would be
    // eight buffers, and every first touch of a page of them is a page fault; two buffers are
    // faulted in once and then reused.
    const int per_batch = threads == 1 ? 1 : kChunksPerThread * threads;
    const int64_t chunks_wanted = int64_t(per_batch) * kBatchesAtLeast;
    const int spread = static_cast<int>((count + chunks_wanted - 1) / chunks_wanted);
    const int chunk = std::clamp(spread, rows_of(kMinChunkBytes, line_bytes),
                                 std::max(1, static_cast<int>(kChunkBytes / line_bytes)));
    const int batch = chunk * per_batch;
    scratch_.resize(static_cast<size_t>(threads));
    // Scanlines encode independently into chunks taken by whichever thread is free, and the
    // chunks go out in order, so the bytes do not depend on the thread count. While the threads
    // encode one batch, the calling thread first hands the previous one to the sink.
    std::vector<EncodedChunk>* ready = &encoded_[0];
    std::vector<EncodedChunk>* encoding = &encoded_[1];
    int ready_chunks = 0;  // how many of *ready's chunks hold scanlines to write
    int ready_first = 0;   // the first scanline of *ready, counted from this call's first
    for (int done = 0;; done += batch) {
        const int n = std::max(0, std::min(batch, count - done));  // 0 at the end: only a write
        const int chunks = (n + chunk - 1) / chunk;
        // Never shrunk, so the chunks' buffers stay for the next batch and the next call.
        if (encoding->size() < static_cast<size_t>(chunks))
            encoding->resize(static_cast<size_t>(chunks));
        std::atomic<int> next{0};
        Status wrote;
        std::vector<Status> encoded(static_cast<size_t>(threads));
        auto work = [&](int t) {
            if (t == 0) wrote = write_chunks(*ready, ready_chunks);
            encoded[static_cast<size_t>(t)] = reporting_exhaustion(sink_->name(), length, [&] {
                for (int c = next++; c < chunks; c = next++) {
                    EncodedChunk& out = (*encoding)[static_cast<size_t>(c)];
                    const int begin = done + c * chunk;
                    encode_lines(floats, bytes, begin, std::min(done + n, begin + chunk), &out,
                                 &scratch_[static_cast<size_t>(t)]);
                }
                return Status{};
            });
        };
        // A chunk or less is not worth waking the other threads for.
        if (chunks <= 1) work(0);
        else run_parallel(options_.executor, threads, work);
        if (!wrote.ok()) {
            failed_ = std::move(wrote.in_scanline(written_ + ready_first));
            return failed_;
        }
        for (Status& s : encoded)
            if (!s.ok()) {
                failed_ = std::move(s.in_scanline(written_ + done));
                return failed_;
            }
        if (n == 0) break;
        std::swap(ready, encoding);
        ready_chunks = chunks;
        ready_first = done;
    }
    written_ += count;
    return {};
}

Status PictureWriter::write_scanline_bytes(int count, const uint8_t* pixels) {
    return impl_->write_in_batches(nullptr, pixels, count);
}

Status PictureWriter::write_scanlines(int count, const float* pixels) {
    return impl_->write_in_batches(pixels, nullptr, count);
}

Status PictureWriter::finish() { return impl_->finish(); }

Status PictureWriter::Impl::finish() {
    if (!failed_.ok()) return failed_;
    if (finished_) return {};
    if (written_ != resolution_.scanline_count())
        return Status::failure(ErrorKind::InvalidArgument,
                               "picture incomplete: " + std::to_string(written_) + " of " +
                                   std::to_string(resolution_.scanline_count()) +
                                   " scanlines written")
            .in_source(sink_->name());
    finished_ = true;
    Status s = sink_->finish();
    if (!s.ok()) failed_ = s;
    return s;
}

}  // namespace radiance
