// SPDX-License-Identifier: Apache-2.0
#include "coded_raster.hpp"
#include "direction_codes.hpp"
#include "radiance/normal_map.hpp"

namespace radiance {

struct NormalMapReader::Impl {
    detail::CodedRaster raster;
};

namespace {
const detail::CodedRasterKind kNormalKind{"normal map", 4, 12, 3, true};
}

NormalMapReader::NormalMapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NormalMapReader::~NormalMapReader() = default;

Status NormalMapReader::open(std::shared_ptr<const ByteSource> source,
                             const LayerReaderOptions& options,
                             std::unique_ptr<NormalMapReader>* out) {
    auto impl = std::make_unique<Impl>();
    InfoHeader header;
    int64_t end = 0;
    RADIANCE_TRY(detail::read_layer_header(*source, options.limits, &header, &end));
    // A missing FORMAT is accepted, as by rcode_norm -r; another one is not.
    if (header.has_format() && header.format() != kNormalMapFormat)
        return Status::failure(
                   ErrorKind::BadFormat,
                   "FORMAT=" + header.format() + " is not a normal map (" + kNormalMapFormat + ")")
            .in_source(source->name())
            .at_offset(std::max<int64_t>(0, header.format_offset()));
    RADIANCE_TRY(detail::open_coded_raster(std::move(source), std::move(header), end, options,
                                           kNormalKind, &impl->raster));
    out->reset(new NormalMapReader(std::move(impl)));
    return {};
}

Status NormalMapReader::open_file(const std::string& path, const LayerReaderOptions& options,
                                  std::unique_ptr<NormalMapReader>* out) {
    std::shared_ptr<const ByteSource> source;
    RADIANCE_TRY(detail::open_file_as_source(path, &source));
    return open(std::move(source), options, out);
}

const InfoHeader& NormalMapReader::header() const { return impl_->raster.header; }
const Resolution& NormalMapReader::resolution() const { return impl_->raster.resolution; }
bool NormalMapReader::has_resolution_line() const { return impl_->raster.has_resolution_line; }
const ByteSource& NormalMapReader::source() const { return *impl_->raster.source; }

Status NormalMapReader::read_codes(int begin, int end, int32_t* out) const {
    return impl_->raster.decode(begin, end, [out](const uint8_t* codes, int64_t first, int64_t n) {
        for (int64_t i = 0; i < n; ++i) out[first + i] = detail::read_be_signed(codes + 4 * i, 4);
    });
}

Status NormalMapReader::read_normals(int begin, int end, float* out) const {
    return impl_->raster.decode(begin, end, [out](const uint8_t* codes, int64_t first, int64_t n) {
        detail::decode_direction_codes(codes, n, out + 3 * first);
    });
}

}  // namespace radiance
