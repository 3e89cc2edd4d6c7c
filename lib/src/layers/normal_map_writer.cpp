// SPDX-License-Identifier: Apache-2.0
#include "coded_raster.hpp"
#include "radiance/normal_map.hpp"

namespace radiance {

struct NormalMapWriter::Impl {
    std::unique_ptr<detail::CodedRasterWriter> raster;
};

NormalMapWriter::NormalMapWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NormalMapWriter::~NormalMapWriter() = default;

Status NormalMapWriter::open(ByteSink* sink, const InfoHeader& header, const Resolution& resolution,
                             const LayerWriterOptions& options,
                             std::unique_ptr<NormalMapWriter>* out) {
    auto impl = std::make_unique<Impl>();
    // rcode_norm passes the input's header on without these.
    InfoHeader h = header;
    for (const char* name : {"BigEndian", "NCOMP", "NROWS", "NCOLS"}) h.remove_variable(name);
    RADIANCE_TRY(detail::CodedRasterWriter::open(
        sink, detail::layer_header_text(std::move(h), kNormalMapFormat, resolution, options),
        resolution, 4, &impl->raster));
    out->reset(new NormalMapWriter(std::move(impl)));
    return {};
}

Status NormalMapWriter::write_normals(int count, const float* normals) {
    return impl_->raster->write(count, [&](int64_t first, int64_t n, uint8_t* bytes) {
        const float* v = normals + 3 * first;
        for (int64_t i = 0; i < n; ++i, v += 3)
            detail::write_be(static_cast<uint32_t>(encode_normal({v[0], v[1], v[2]})), 4,
                             bytes + 4 * i);
    });
}

Status NormalMapWriter::write_codes(int count, const int32_t* codes) {
    return impl_->raster->write(count, [&](int64_t first, int64_t n, uint8_t* bytes) {
        for (int64_t i = 0; i < n; ++i)
            detail::write_be(static_cast<uint32_t>(codes[first + i]), 4, bytes + 4 * i);
    });
}

Status NormalMapWriter::finish() { return impl_->raster->finish(); }
int NormalMapWriter::scanlines_written() const { return impl_->raster->scanlines_written(); }

}  // namespace radiance
