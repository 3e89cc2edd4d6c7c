// SPDX-License-Identifier: Apache-2.0
#include <cstring>

#include "coded_raster.hpp"
#include "radiance/identifier_map.hpp"

namespace radiance {

struct IdentifierMapReader::Impl {
    detail::CodedRaster raster;
    std::vector<std::string> identifiers;
};

namespace {

// The index size FORMAT=<bits>-bit_indexed_name gives, or 0 for another format.
int index_bytes_of(const std::string& format) {
    for (int bytes = 1; bytes <= 3; ++bytes)
        if (format == identifier_map_format(bytes)) return bytes;
    return 0;
}

// The names: every NUL-terminated string of the table, as Radiance's idmap_ropen() counts them.
Status read_names(const ByteSource& source, int64_t offset, int64_t length,
                  std::vector<std::string>* names, InfoHeader* header) {
    std::string table(static_cast<size_t>(length), '\0');
    size_t got = 0;
    RADIANCE_TRY(source.read_at(offset, table.data(), table.size(), &got).in_source(source.name()));
    if (got < table.size())
        return Status::failure(ErrorKind::Truncated, "the name table ends early")
            .in_source(source.name())
            .at_offset(offset + static_cast<int64_t>(got));
    size_t start = 0;
    for (size_t nul; (nul = table.find('\0', start)) != std::string::npos; start = nul + 1)
        names->emplace_back(table, start, nul - start);
    if (start < table.size())
        header->add_warning(std::to_string(table.size() - start) +
                            " bytes after the last name have no NUL and name nothing");
    return {};
}

}  // namespace

std::string identifier_map_format(int index_bytes) {
    return std::to_string(8 * index_bytes) + "-bit_indexed_name";
}

IdentifierMapReader::IdentifierMapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
IdentifierMapReader::~IdentifierMapReader() = default;

Status IdentifierMapReader::open(std::shared_ptr<const ByteSource> source,
                                 const LayerReaderOptions& options,
                                 std::unique_ptr<IdentifierMapReader>* out) {
    auto impl = std::make_unique<Impl>();
    InfoHeader header;
    int64_t end = 0;
    RADIANCE_TRY(detail::read_layer_header(*source, options.limits, &header, &end));
    const std::string name = source->name();
    const int bytes = index_bytes_of(header.format());
    if (bytes == 0)
        return Status::failure(ErrorKind::BadFormat,
                               header.has_format()
                                   ? "FORMAT=" + header.format() +
                                         " is not an identifier map (8-, 16- or "
                                         "24-bit_indexed_name)"
                                   : "an identifier map needs FORMAT=<8|16|24>-bit_indexed_name")
            .in_source(name)
            .at_offset(std::max<int64_t>(0, header.format_offset()));
    if (source->size() < 0)
        return Status::failure(ErrorKind::Unsupported,
                               "an identifier map's name table is found from the file's size, "
                               "which this source cannot tell")
            .in_source(name);
    const detail::CodedRasterKind kind{"identifier map", bytes, 4, 0, false};
    RADIANCE_TRY(detail::open_coded_raster(std::move(source), std::move(header), end, options, kind,
                                           &impl->raster));
    const detail::CodedRaster& r = impl->raster;
    const int64_t table = r.source->size() - r.data_end();
    if (table < 2)
        return Status::failure(ErrorKind::Truncated,
                               "no name table after the indices (" + std::to_string(table) +
                                   " bytes; a name and its NUL take at least 2)")
            .in_source(name)
            .at_offset(r.data_end());
    if (table > options.limits.max_scanline_bytes)
        return Status::failure(ErrorKind::TooLarge,
                               "name table of " + std::to_string(table) + " bytes, more than " +
                                   std::to_string(options.limits.max_scanline_bytes))
            .in_source(name)
            .at_offset(r.data_end());
    RADIANCE_TRY(
        read_names(*r.source, r.data_end(), table, &impl->identifiers, &impl->raster.header));
    out->reset(new IdentifierMapReader(std::move(impl)));
    return {};
}

Status IdentifierMapReader::open_file(const std::string& path, const LayerReaderOptions& options,
                                      std::unique_ptr<IdentifierMapReader>* out) {
    std::shared_ptr<const ByteSource> source;
    RADIANCE_TRY(detail::open_file_as_source(path, &source));
    return open(std::move(source), options, out);
}

const InfoHeader& IdentifierMapReader::header() const { return impl_->raster.header; }
const Resolution& IdentifierMapReader::resolution() const { return impl_->raster.resolution; }
int IdentifierMapReader::index_bytes() const { return impl_->raster.code_bytes; }
const ByteSource& IdentifierMapReader::source() const { return *impl_->raster.source; }
const std::vector<std::string>& IdentifierMapReader::identifiers() const {
    return impl_->identifiers;
}
int64_t IdentifierMapReader::table_offset() const { return impl_->raster.data_end(); }

Status IdentifierMapReader::read_indices(int begin, int end, uint32_t* out) const {
    const int bytes = impl_->raster.code_bytes;
    return impl_->raster.decode(
        begin, end, [out, bytes](const uint8_t* codes, int64_t first, int64_t n) {
            for (int64_t i = 0; i < n; ++i)
                out[first + i] = detail::read_be_unsigned(codes + bytes * i, bytes);
        });
}

uint32_t IdentifierTable::index_of(const std::string& name) {
    const auto [at, added] = index_.emplace(name, static_cast<uint32_t>(names_.size()));
    if (added) names_.push_back(name);
    return at->second;
}

}  // namespace radiance
