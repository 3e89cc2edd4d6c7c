// SPDX-License-Identifier: Apache-2.0
#include <algorithm>

#include "coded_raster.hpp"
#include "radiance/identifier_map.hpp"

namespace radiance {

struct IdentifierMapWriter::Impl {
    std::unique_ptr<detail::CodedRasterWriter> raster;
    int index_bytes = 2;
    uint32_t largest = 0;  // the largest index written
    bool any = false;
};

IdentifierMapWriter::IdentifierMapWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
IdentifierMapWriter::~IdentifierMapWriter() = default;

Status IdentifierMapWriter::open(ByteSink* sink, const InfoHeader& header, int index_bytes,
                                 const Resolution& resolution, const LayerWriterOptions& options,
                                 std::unique_ptr<IdentifierMapWriter>* out) {
    if (index_bytes < 1 || index_bytes > 3)
        return Status::failure(ErrorKind::InvalidArgument,
                               "identifier maps have indices of 1, 2 or 3 bytes, not " +
                                   std::to_string(index_bytes))
            .in_source(sink->name());
    auto impl = std::make_unique<Impl>();
    impl->index_bytes = index_bytes;
    // rcode_ident passes the input's header on without its FORMAT (set by the coded writer).
    RADIANCE_TRY(detail::CodedRasterWriter::open(
        sink,
        detail::layer_header_text(header, identifier_map_format(index_bytes), resolution, options),
        resolution, index_bytes, &impl->raster));
    out->reset(new IdentifierMapWriter(std::move(impl)));
    return {};
}

Status IdentifierMapWriter::write_indices(int count, const uint32_t* indices) {
    Impl& m = *impl_;
    RADIANCE_TRY(m.raster->check_room(count));
    const int64_t total = int64_t(count) * m.raster->resolution().scanline_length();
    const uint32_t limit = (uint32_t(1) << (8 * m.index_bytes)) - 1;
    const uint32_t largest = total ? *std::max_element(indices, indices + total) : 0;
    if (largest > limit)
        return m.raster->fail(Status::failure(ErrorKind::InvalidArgument,
                                              "index " + std::to_string(largest) +
                                                  " does not fit in " +
                                                  std::to_string(m.index_bytes) + " bytes")
                                  .in_source(m.raster->name()));
    if (total) {
        m.largest = std::max(m.largest, largest);
        m.any = true;
    }
    const int bytes = m.index_bytes;
    return m.raster->write(count, [&](int64_t first, int64_t n, uint8_t* out) {
        for (int64_t i = 0; i < n; ++i)
            detail::write_be(indices[first + i], bytes, out + bytes * i);
    });
}

Status IdentifierMapWriter::finish(const std::vector<std::string>& names) {
    Impl& m = *impl_;
    if (m.any && m.largest >= names.size())
        return m.raster->fail(
            Status::failure(ErrorKind::InvalidArgument, "index " + std::to_string(m.largest) +
                                                            " has no name (the table has " +
                                                            std::to_string(names.size()) + ")")
                .in_source(m.raster->name()));
    std::string table;
    for (const std::string& n : names) {
        if (n.find('\0') != std::string::npos)
            return m.raster->fail(
                Status::failure(ErrorKind::InvalidArgument, "an identifier cannot hold a NUL byte")
                    .in_source(m.raster->name()));
        table += n;
        table += '\0';
    }
    // Radiance's reader refuses a table shorter than one named entry.
    if (table.size() < 2)
        return m.raster->fail(
            Status::failure(ErrorKind::InvalidArgument, "an identifier map needs a non-empty name")
                .in_source(m.raster->name()));
    return m.raster->finish(table);
}

int IdentifierMapWriter::scanlines_written() const { return impl_->raster->scanlines_written(); }

}  // namespace radiance
