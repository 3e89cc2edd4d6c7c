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

Status PictureWriter::put_encoded(const uint8_t* pixel_bytes, int count) {
    const int length = resolution_.scanline_length();
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    Status s;
    if (format_.model == ColourModel::Spectral) {  // spectral pictures are always flat
        s = sink_->write(pixel_bytes, line_bytes * static_cast<size_t>(count));
    } else {
        encoded_.clear();
        for (int k = 0; k < count; ++k)
            encode_scanline4(pixel_bytes + line_bytes * k, length, options_.min_rle_length, &encoded_);
        s = sink_->write(encoded_.data(), encoded_.size());
    }
    if (!s.ok()) {
        failed_ = std::move(s.in_scanline(written_));
        return failed_;
    }
    written_ += count;
    return {};
}

Status PictureWriter::write_scanline_bytes(int count, const uint8_t* pixels) {
    RADIANCE_TRY(check_room(count));
    return put_encoded(pixels, count);
}

Status PictureWriter::write_scanlines(int count, const float* pixels) {
    RADIANCE_TRY(check_room(count));
    const int length = resolution_.scanline_length();
    const int channels = format_.channels;
    const size_t line_bytes = static_cast<size_t>(length) * format_.bytes_per_pixel();
    const size_t line_floats = static_cast<size_t>(length) * channels;
    // Work in batches so memory stays bounded whatever the caller hands over.
    const int batch = std::max(1, std::min(count, static_cast<int>((4u << 20) / line_bytes)));
    pixel_bytes_.resize(line_bytes * static_cast<size_t>(batch));
    for (int done = 0; done < count;) {
        const int n = std::min(batch, count - done);
        const float* src = pixels + line_floats * done;
        const int threads = worker_count(options_.threads, n);
        if (threads <= 1) {
            encode_pixels(src, static_cast<size_t>(length) * n, channels, pixel_bytes_.data());
        } else {
            std::vector<std::thread> workers;
            const int per = (n + threads - 1) / threads;
            for (int t = 0; t < threads; ++t) {
                const int b = t * per, e = std::min(n, b + per);
                if (b >= e) break;
                workers.emplace_back([=] {
                    encode_pixels(src + line_floats * b, static_cast<size_t>(length) * (e - b),
                                  channels, pixel_bytes_.data() + line_bytes * b);
                });
            }
            for (std::thread& w : workers) w.join();
        }
        RADIANCE_TRY(put_encoded(pixel_bytes_.data(), n));
        done += n;
    }
    return {};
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
