// SPDX-License-Identifier: Apache-2.0
#include "radiance/picture_reader.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>

#include "core/parallel_run.hpp"
#include "float_scanline_decoder.hpp"
#include "memory_exhaustion.hpp"
#include "picture_limits.hpp"
#include "picture_reader_impl.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance {

// A read of floats this large outruns the caches, so its output is written around them (see
// OutputCaching); smaller ones stay cached for the caller, who is about to use them. The bound
// is about the size of a desktop processor's last-level cache: an output that fits is still there
// when the caller reads it, while a larger one has evicted its own beginning by its end, so
// fetching its lines before writing them is wasted.
constexpr int64_t kStreamedOutputBytes = int64_t(8) << 20;

Status PictureReader::Impl::parse() {
    const ByteSource& src = *source_;
    const std::string& name = src.name();
    const int64_t offset = start_offset_;

    // Bytes that do not even parse as a picture's header and resolution line may be another
    // format's: then the error says so instead of quoting their bytes.
    auto as_picture = [&](Status s) {
        s.in_source(name);
        return s.ok() ? std::move(s)
                      : explain_failure(FileKind::Picture, src, offset, std::move(s));
    };
    int64_t pos = 0;
    RADIANCE_TRY(as_picture(read_info_header(src, offset, &header_, &pos, options_.header_limits)));
    const int64_t format_at = header_.format_offset() >= 0 ? header_.format_offset() : offset;
    RADIANCE_TRY(as_picture(pixel_format_from_header(header_, &format_).at_offset(format_at)));
    RADIANCE_TRY(
        as_picture(read_resolution(src, pos, &resolution_, &resolution_line_, &data_offset_)));

    // Refuse what no file of this size could hold, or what would need absurd buffers, before any
    // caller allocates for it.
    RADIANCE_TRY(detail::check_picture_size(format_, resolution_.scanline_length(),
                                            resolution_.scanline_count(), data_offset_, src.size(),
                                            options_)
                     .in_source(name)
                     .at_offset(pos));
    offsets_.push_back(data_offset_);
    return {};
}

PictureReader::PictureReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Status PictureReader::open(std::shared_ptr<const ByteSource> source, const ReaderOptions& options,
                           std::unique_ptr<PictureReader>* out, int64_t offset) {
    auto impl = std::make_unique<Impl>(std::move(source), options, offset);
    RADIANCE_TRY(impl->parse());
    out->reset(new PictureReader(std::move(impl)));
    return {};
}

PictureReader::~PictureReader() = default;

const InfoHeader& PictureReader::header() const { return impl_->header_; }
const Resolution& PictureReader::resolution() const { return impl_->resolution_; }
const PixelFormat& PictureReader::format() const { return impl_->format_; }
const ByteSource& PictureReader::source() const { return *impl_->source_; }
const ReaderOptions& PictureReader::options() const { return impl_->options_; }
int64_t PictureReader::start_offset() const { return impl_->start_offset_; }
int64_t PictureReader::data_offset() const { return impl_->data_offset_; }
const std::string& PictureReader::resolution_line() const { return impl_->resolution_line_; }

Status PictureReader::read_scanlines(int begin, int end, float* out, int64_t row_stride) {
    return impl_->read_scanlines(begin, end, out, row_stride);
}

Status PictureReader::read_scanline_bytes(int begin, int end, uint8_t* out) {
    return impl_->read_scanline_bytes(begin, end, out);
}

Status PictureReader::end_offset(int64_t* out) { return impl_->end_offset(out); }

Status PictureReader::open_file(const std::string& path, const ReaderOptions& options,
                                std::unique_ptr<PictureReader>* out) {
    std::unique_ptr<ByteSource> source;
    RADIANCE_TRY(open_file_source(path, &source));
    return open(std::shared_ptr<const ByteSource>(std::move(source)), options, out);
}

Status PictureReader::Impl::locate(Status s, int scanline, int64_t offset) const {
    return std::move(s.in_scanline(scanline).at_offset(offset).in_source(source_->name()));
}

// Parse one scanline in whatever encoding the format uses; out == nullptr only skips it.
static Status parse_scanline(ByteCursor& in, const PixelFormat& format, int length, uint8_t* out) {
    if (format.model == ColourModel::Spectral)
        return decode_scanline_flat(in, length, format.bytes_per_pixel(), out);
    return out ? decode_scanline4(in, length, out) : skip_scanline4(in, length);
}

// The scan runs outside the lock, so that other threads can go on decoding and recording the
// scanlines they reach meanwhile. When it runs, it leaves `in` at the start of scanline s.
Status PictureReader::Impl::index_through(int s, ByteCursor& in) {
    int known = 0;
    int64_t from = 0;
    {
        std::lock_guard<std::mutex> lock(index_mutex_);
        known = static_cast<int>(offsets_.size());
        if (known > s) return {};
        from = offsets_.back();
    }
    const int length = scanline_length();
    in.seek(from);
    std::vector<int64_t> starts;  // of scanlines known, known + 1, ...
    starts.reserve(static_cast<size_t>(s - known + 1));
    Status status;
    for (int k = known - 1; k < s && status.ok(); ++k) {
        const int64_t start = in.offset();
        status = locate(parse_scanline(in, format_, length, nullptr), k, start);
        if (status.ok()) starts.push_back(in.offset());
    }
    record_offsets(known, starts.data(), starts.size());  // what parsed, even before damage
    return status;
}

Status PictureReader::Impl::index_through(int s) {
    if (indexed_through(s)) return {};
    ByteCursor in(*source_, data_offset_);
    return index_through(s, in);
}

bool PictureReader::Impl::indexed_through(int s) {
    std::lock_guard<std::mutex> lock(index_mutex_);
    return static_cast<int>(offsets_.size()) > s;
}

void PictureReader::Impl::record_offsets(int first, const int64_t* starts, size_t count) {
    std::lock_guard<std::mutex> lock(index_mutex_);
    const size_t begin = static_cast<size_t>(first);
    for (size_t s = offsets_.size(); s >= begin && s < begin + count; ++s)
        offsets_.push_back(starts[s - begin]);
}

int64_t PictureReader::Impl::scanline_offset(int s) {
    std::lock_guard<std::mutex> lock(index_mutex_);
    return offsets_[static_cast<size_t>(s)];
}

// The offsets found go into the index every kRecordEvery scanlines, not only at the end: a thread
// that needs a later scanline's offset while this one decodes then skips from where this one
// has got to instead of from where it began.
Status PictureReader::Impl::walk(ByteCursor& in, int begin, int end,
                                 const std::function<Status(int scanline)>& parse_one) {
    constexpr int kRecordEvery = 16;
    std::vector<int64_t> starts;  // the start of the scanline after each one parsed
    starts.reserve(static_cast<size_t>(end - begin));
    for (int s = begin; s < end; ++s) {
        const int64_t start = in.offset();
        RADIANCE_TRY(locate(parse_one(s), s, start));
        starts.push_back(in.offset());
        if ((s - begin + 1) % kRecordEvery == 0 || s + 1 == end)
            record_offsets(begin + 1, starts.data(), starts.size());
    }
    return {};
}

Status PictureReader::Impl::decode_bytes(ByteCursor& in, int begin, int end, uint8_t* out,
                                         int64_t row_stride_bytes) {
    const int length = scanline_length();
    return reporting_exhaustion(source_->name(), length, [&] {
        return walk(in, begin, end, [&](int s) {
            return parse_scanline(in, format_, length, out + (s - begin) * row_stride_bytes);
        });
    });
}

Status PictureReader::Impl::decode_range(ByteCursor& in, int begin, int end, float* out,
                                         int64_t row_stride, OutputCaching caching) {
    return reporting_exhaustion(source_->name(), scanline_length(), [&] {
        return decode_range_of_floats(in, begin, end, out, row_stride, caching);
    });
}

Status PictureReader::Impl::decode_range_of_floats(ByteCursor& in, int begin, int end, float* out,
                                                   int64_t row_stride, OutputCaching caching) {
    FloatScanlineDecoder decoder(format_, scanline_length(), options_.decode_mode, caching);
    return walk(in, begin, end,
                [&](int s) { return decoder.decode(in, out + (s - begin) * row_stride); });
}

ByteCursor& PictureReader::Impl::sequential_cursor(int begin) {
    // Reading on from where the last read stopped reuses the cursor and its buffered bytes, so
    // scanline-at-a-time callers do not refetch a window per scanline.
    if (!sequential_) sequential_ = std::make_unique<ByteCursor>(*source_, data_offset_);
    if (sequential_next_ != begin) sequential_->seek(scanline_offset(begin));
    return *sequential_;
}

Status PictureReader::Impl::decode_sequential(int begin, int end, float* out, uint8_t* bytes_out,
                                              int64_t row_stride, OutputCaching caching) {
    std::lock_guard<std::mutex> lock(sequential_mutex_);
    if (!indexed_through(begin)) {
        // Skip to `begin` with the cursor that then decodes from there.
        if (!sequential_) sequential_ = std::make_unique<ByteCursor>(*source_, data_offset_);
        sequential_next_ = -1;
        RADIANCE_TRY(index_through(begin, *sequential_));
    }
    ByteCursor& in = sequential_cursor(begin);
    sequential_next_ = -1;  // unknown until this read succeeds
    RADIANCE_TRY(bytes_out ? decode_bytes(in, begin, end, bytes_out, row_stride)
                           : decode_range(in, begin, end, out, row_stride, caching));
    sequential_next_ = end;
    // Nothing follows the last scanline: an idle reader need not keep the cursor's buffer.
    if (end == scanline_count()) {
        sequential_.reset();
        sequential_next_ = -1;
    }
    return {};
}

Status PictureReader::Impl::read_scanlines(int begin, int end, float* out, int64_t row_stride) {
    if (begin < 0 || end > scanline_count() || begin > end)
        return Status::failure(ErrorKind::InvalidArgument,
                               "scanlines " + std::to_string(begin) + ".." + std::to_string(end) +
                                   " requested of " + std::to_string(scanline_count()))
            .in_source(source_->name());
    if (row_stride == 0) row_stride = int64_t(scanline_length()) * format_.channels;
    const OutputCaching caching =
        int64_t(end - begin) * row_stride * int64_t(sizeof(float)) >= kStreamedOutputBytes
            ? OutputCaching::Streamed
            : OutputCaching::Cached;
    // Each thread gets at least 8 scanlines and options_.min_pixels_per_thread pixels.
    const int64_t share = std::max<int64_t>(8, options_.min_pixels_per_thread / scanline_length());
    const int threads =
        choose_threads(options_.threads, end - begin,
                       static_cast<int>(std::min<int64_t>(share, std::numeric_limits<int>::max())));
    if (threads <= 1) return decode_sequential(begin, end, out, nullptr, row_stride, caching);

    if (decode_from_markers(begin, end, out, row_stride, caching, threads)) return {};
    return decode_in_chunks(begin, end, out, row_stride, caching, threads);
}

Status PictureReader::Impl::read_scanline_bytes(int begin, int end, uint8_t* out) {
    if (begin < 0 || end > scanline_count() || begin > end)
        return Status::failure(ErrorKind::InvalidArgument, "scanline range out of the picture")
            .in_source(source_->name());
    return decode_sequential(begin, end, nullptr, out,
                             int64_t(scanline_length()) * format_.bytes_per_pixel(),
                             OutputCaching::Cached);
}

Status PictureReader::Impl::end_offset(int64_t* out) {
    RADIANCE_TRY(index_through(scanline_count()));
    *out = scanline_offset(scanline_count());
    return {};
}

}  // namespace radiance
