#include "radiance/picture_writer.hpp"

#include <algorithm>
#include <new>
#include <thread>

#include "worker_pool.hpp"

#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

// Scanlines per batch aim at this many pixel bytes: small enough that a batch's pixels and its
// encoded bytes stay in the second-level cache between encoding and writing.
constexpr size_t kBatchBytes = 1 << 20;

}  // namespace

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
    if (spectral ? (format.channels < kMinSpectralChannels || format.channels > kMaxSpectralChannels)
                 : format.channels != 3)
        return invalid(spectral ? "spectral pictures have 4 to 24 components"
                                : "RGB and XYZ pictures have 3 components");
    if (options.min_rle_length < 8)
        return invalid("RLE scanlines shorter than 8 pixels are not readable by every Radiance");

    std::unique_ptr<PictureWriter> w(new PictureWriter);
    w->sink_ = sink;
    w->format_ = format;
    w->resolution_ = resolution;
    w->options_ = options;
    w->pool_ = std::make_unique<WorkerPool>(
        WorkerPool::choose(options.threads, resolution.scanline_count(), 8));

    InfoHeader h = header;
    h.set_format(format.format_name());
    if (spectral && h.ncomp() != format.channels) h.add_ncomp(format.channels);
    const std::string text = h.serialize() + resolution.to_string(options.resolution_style) + "\n";
    RADIANCE_TRY(sink->write(text.data(), text.size()));
    *out = std::move(w);
    return {};
}

PictureWriter::~PictureWriter() = default;

Status PictureWriter::check_room(int count) {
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

void PictureWriter::encode_lines(const float* floats, const uint8_t* bytes, int begin, int end,
                                 std::vector<uint8_t>* out, std::vector<uint8_t>* scratch) const {
    const int length = resolution_.scanline_length();
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    const size_t line_floats = static_cast<size_t>(length) * format_.channels;
    scratch->resize(line_bytes);
    const bool rle = format_.model != ColourModel::Spectral && length >= options_.min_rle_length &&
                     length <= kMaxRleLength;
    for (int k = begin; k < end; ++k) {
        if (floats && rle) {  // straight from floats to the planes the RLE encoder reads
            encode_pixels_to_planes(floats + line_floats * k, static_cast<size_t>(length),
                                    scratch->data(), static_cast<size_t>(length));
            encode_scanline_planes(scratch->data(), static_cast<size_t>(length), length, out);
            continue;
        }
        const uint8_t* pixel_bytes = bytes + line_bytes * k;
        if (floats) {
            encode_pixels(floats + line_floats * k, static_cast<size_t>(length), format_.channels,
                          scratch->data());
            pixel_bytes = scratch->data();
        }
        if (format_.model == ColourModel::Spectral)  // spectral pictures are always flat
            out->insert(out->end(), pixel_bytes, pixel_bytes + line_bytes);
        else
            encode_scanline4(pixel_bytes, length, options_.min_rle_length, out);
    }
}

Status PictureWriter::write_batch(const float* floats, const uint8_t* bytes, int count) {
    // Scanlines encode independently: each worker encodes a contiguous share into its own
    // buffer, and the buffers go out in order, so the bytes do not depend on the thread count.
    // A scanline or two at a time is not worth waking the other threads for.
    const int threads = count >= 2 * pool_->size() ? pool_->size() : 1;
    parts_.resize(static_cast<size_t>(threads));
    scratch_.resize(static_cast<size_t>(threads));
    const int per = (count + threads - 1) / threads;
    std::vector<char> exhausted(static_cast<size_t>(threads), 0);  // not vector<bool>: one byte per thread
    auto work = [&](int t) {
        parts_[static_cast<size_t>(t)].clear();
        try {  // buffers grow with the scanline length; never throw out of a worker thread
            encode_lines(floats, bytes, std::min(count, t * per), std::min(count, (t + 1) * per),
                         &parts_[static_cast<size_t>(t)], &scratch_[static_cast<size_t>(t)]);
        } catch (const std::bad_alloc&) {
            exhausted[static_cast<size_t>(t)] = 1;
        }
    };
    if (threads == 1) work(0);
    else pool_->run(work);
    for (char e : exhausted)
        if (e) {
            failed_ = Status::failure(ErrorKind::TooLarge, "out of memory encoding scanlines")
                          .in_source(sink_->name())
                          .in_scanline(written_);
            return failed_;
        }
    for (const std::vector<uint8_t>& part : parts_) {
        Status s = sink_->write(part.data(), part.size());
        if (!s.ok()) {
            failed_ = std::move(s.in_scanline(written_));
            return failed_;
        }
    }
    written_ += count;
    return {};
}

Status PictureWriter::write_in_batches(const float* floats, const uint8_t* bytes, int count) {
    RADIANCE_TRY(check_room(count));
    const int length = resolution_.scanline_length();
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    const size_t line_floats = static_cast<size_t>(length) * format_.channels;
    const int batch = std::max(pool_->size(), static_cast<int>(kBatchBytes / line_bytes));
    for (int done = 0; done < count; done += batch) {
        const int n = std::min(batch, count - done);
        RADIANCE_TRY(write_batch(floats ? floats + line_floats * done : nullptr,
                                 bytes ? bytes + line_bytes * done : nullptr, n));
    }
    return {};
}

Status PictureWriter::write_scanline_bytes(int count, const uint8_t* pixels) {
    return write_in_batches(nullptr, pixels, count);
}

Status PictureWriter::write_scanlines(int count, const float* pixels) {
    return write_in_batches(pixels, nullptr, count);
}

Status PictureWriter::finish() {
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
