// SPDX-License-Identifier: Apache-2.0
#include "coded_raster.hpp"
#include "radiance/depth_map.hpp"

namespace radiance {

struct DepthMapWriter::Impl {
    std::unique_ptr<detail::CodedRasterWriter> raster;
    double reference = 1;
};

DepthMapWriter::DepthMapWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DepthMapWriter::~DepthMapWriter() = default;

Status DepthMapWriter::open(ByteSink* sink, const InfoHeader& header,
                            const std::string& reference_depth, const Resolution& resolution,
                            const LayerWriterOptions& options,
                            std::unique_ptr<DepthMapWriter>* out) {
    auto impl = std::make_unique<Impl>();
    RADIANCE_TRY(parse_reference_depth(reference_depth, &impl->reference).in_source(sink->name()));
    if (reference_depth.find('\n') != std::string::npos)
        return Status::failure(ErrorKind::InvalidArgument, "a reference depth is one line")
            .in_source(sink->name());
    // rcode_depth passes the input's header on without these, and adds REFDEPTH last.
    InfoHeader h = header;
    for (const char* name : {"BigEndian", "NCOMP", "NROWS", "NCOLS", "REFDEPTH"})
        h.remove_variable(name);
    h.add_line("REFDEPTH=" + reference_depth);
    RADIANCE_TRY(detail::CodedRasterWriter::open(
        sink, detail::layer_header_text(std::move(h), kDepthMapFormat, resolution, options),
        resolution, 2, &impl->raster));
    out->reset(new DepthMapWriter(std::move(impl)));
    return {};
}

Status DepthMapWriter::write_depths(int count, const float* depths) {
    const double reference = impl_->reference;
    return impl_->raster->write(count, [&](int64_t first, int64_t n, uint8_t* bytes) {
        for (int64_t i = 0; i < n; ++i)
            detail::write_be(static_cast<uint32_t>(depth_to_code(depths[first + i], reference)), 2,
                             bytes + 2 * i);
    });
}

Status DepthMapWriter::write_codes(int count, const int16_t* codes) {
    return impl_->raster->write(count, [&](int64_t first, int64_t n, uint8_t* bytes) {
        for (int64_t i = 0; i < n; ++i)
            detail::write_be(static_cast<uint16_t>(codes[first + i]), 2, bytes + 2 * i);
    });
}

Status DepthMapWriter::finish() { return impl_->raster->finish(); }
int DepthMapWriter::scanlines_written() const { return impl_->raster->scanlines_written(); }

}  // namespace radiance
