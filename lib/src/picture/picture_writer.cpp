#include "radiance/picture_writer.hpp"

#include <algorithm>
#include <thread>

#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

int worker_count(int requested, int scanlines) {
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, std::min(requested > 0 ? requested : hw, scanlines / 8));
}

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

    InfoHeader h = header;
    h.set_format(format.format_name());
    if (spectral && h.ncomp() != format.channels) h.add_ncomp(format.channels);
    const std::string text = h.serialize() + resolution.to_string(options.resolution_style) + "\n";
    RADIANCE_TRY(sink->write(text.data(), text.size()));
    *out = std::move(w);
    return {};
}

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
    for (int k = begin; k < end; ++k) {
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
    const int threads = worker_count(options_.threads, count);
    parts_.resize(static_cast<size_t>(threads));
    scratch_.resize(static_cast<size_t>(threads));
    const int per = (count + threads - 1) / threads;
    auto work = [&](int t) {
        parts_[static_cast<size_t>(t)].clear();
        encode_lines(floats, bytes, std::min(count, t * per), std::min(count, (t + 1) * per),
                     &parts_[static_cast<size_t>(t)], &scratch_[static_cast<size_t>(t)]);
    };
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(work, t);
    work(0);
    for (std::thread& w : workers) w.join();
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
    // Batches of about 4 MiB of pixels keep memory bounded whatever the caller hands over.
    const int batch = std::max(1, std::min(count, static_cast<int>((4u << 20) / line_bytes)));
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
