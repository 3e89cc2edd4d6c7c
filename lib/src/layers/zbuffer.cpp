// SPDX-License-Identifier: Apache-2.0
#include "radiance/zbuffer.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstring>

#include "coded_raster.hpp"
#include "radiance/picture_reader.hpp"

namespace radiance {
namespace {

bool is_file(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

Status find_zbuffer_picture(const std::string& zbuffer_path, std::string* picture_path) {
    const size_t slash = zbuffer_path.rfind('/');
    const size_t dot = zbuffer_path.rfind('.');
    const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash)
                                 ? zbuffer_path.substr(0, dot)
                                 : zbuffer_path;
    std::string tried;
    for (const char* ext : {"hdr", "pic", "hsr", "rgbe", "xyze", "HDR", "PIC", "HSR"}) {
        const std::string candidate = stem + "." + ext;
        if (is_file(candidate)) {
            *picture_path = candidate;
            return {};
        }
        tried += (tried.empty() ? "" : ", ") + candidate;
    }
    return Status::failure(ErrorKind::Unsupported,
                           "a z-buffer has no header, so its size comes from the picture it was "
                           "rendered with; none found (tried " +
                               tried + ")")
        .in_source(zbuffer_path);
}

Status picture_resolution(const std::string& picture_path, Resolution* out) {
    std::unique_ptr<PictureReader> picture;
    RADIANCE_TRY(PictureReader::open_file(picture_path, ReaderOptions(), &picture));
    *out = picture->resolution();
    return {};
}

struct ZBufferReader::Impl {
    detail::CodedRaster raster;  // no header: the codes are the file, 4-byte floats
};

ZBufferReader::ZBufferReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ZBufferReader::~ZBufferReader() = default;

Status ZBufferReader::open(std::shared_ptr<const ByteSource> source, const Resolution& resolution,
                           const LayerReaderOptions& options, std::unique_ptr<ZBufferReader>* out) {
    const std::string& name = source->name();
    const std::string size =
        std::to_string(resolution.xres) + "x" + std::to_string(resolution.yres) + " z-buffer";
    if (resolution.xres <= 0 || resolution.yres <= 0 || (resolution.flags & ~7) != 0)
        return Status::failure(ErrorKind::InvalidArgument,
                               "a z-buffer needs a positive size and a valid orientation")
            .in_source(name);
    const int64_t pixels = int64_t(resolution.xres) * resolution.yres;
    RADIANCE_TRY(check_raster_limits(options.limits, resolution.scanline_length(),
                                     resolution.scanline_count(), 4, 4)
                     .in_source(name)
                     .at_offset(0));
    // With no header to go by, the size is the one check there is: it must be exact.
    if (source->size() >= 0 && source->size() != pixels * 4)
        return Status::failure(ErrorKind::BadResolution,
                               "a " + size + " has " + std::to_string(pixels * 4) +
                                   " bytes, this file " + std::to_string(source->size()))
            .in_source(name)
            .at_offset(std::min(source->size(), pixels * 4));
    auto impl = std::make_unique<Impl>();
    impl->raster.source = std::move(source);
    impl->raster.resolution = resolution;
    impl->raster.code_bytes = 4;
    impl->raster.use_threads(options);
    out->reset(new ZBufferReader(std::move(impl)));
    return {};
}

Status ZBufferReader::open_file(const std::string& path, const LayerReaderOptions& options,
                                std::unique_ptr<ZBufferReader>* out) {
    std::string picture;
    RADIANCE_TRY(find_zbuffer_picture(path, &picture));
    Resolution resolution;
    RADIANCE_TRY(picture_resolution(picture, &resolution));
    std::shared_ptr<const ByteSource> source;
    RADIANCE_TRY(detail::open_file_as_source(path, &source));
    return open(std::move(source), resolution, options, out);
}

const Resolution& ZBufferReader::resolution() const { return impl_->raster.resolution; }
const ByteSource& ZBufferReader::source() const { return *impl_->raster.source; }

Status ZBufferReader::read_depths(int begin, int end, float* out) const {
    // The machine's own float order: the bytes are the values.
    auto* dst = reinterpret_cast<uint8_t*>(out);
    return impl_->raster.decode(begin, end, [dst](const uint8_t* codes, int64_t first, int64_t n) {
        std::memcpy(dst + 4 * first, codes, static_cast<size_t>(4 * n));
    });
}

struct ZBufferWriter::Impl {
    std::unique_ptr<detail::CodedRasterWriter> raster;
};

ZBufferWriter::ZBufferWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ZBufferWriter::~ZBufferWriter() = default;

Status ZBufferWriter::open(ByteSink* sink, const Resolution& resolution,
                           std::unique_ptr<ZBufferWriter>* out) {
    auto impl = std::make_unique<Impl>();
    RADIANCE_TRY(
        detail::CodedRasterWriter::open(sink, std::string(), resolution, 4, &impl->raster));
    out->reset(new ZBufferWriter(std::move(impl)));
    return {};
}

Status ZBufferWriter::write_depths(int count, const float* depths) {
    const auto* src = reinterpret_cast<const uint8_t*>(depths);
    return impl_->raster->write(count, [src](int64_t first, int64_t n, uint8_t* bytes) {
        std::memcpy(bytes, src + 4 * first, static_cast<size_t>(4 * n));
    });
}

Status ZBufferWriter::finish() { return impl_->raster->finish(); }
int ZBufferWriter::scanlines_written() const { return impl_->raster->scanlines_written(); }

}  // namespace radiance
