// SPDX-License-Identifier: Apache-2.0
// Radiance's identifier maps (.idx, FORMAT=8-bit_indexed_name, 16-bit_indexed_name or
// 24-bit_indexed_name), as rcode_ident and rtpict write them: an information header, a resolution
// line, one big-endian unsigned index of 1, 2 or 3 bytes per pixel in file order, then the name
// table to the end of the file: NUL-terminated names, index i naming the i-th.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"
#include "radiance/layer_options.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

// "8-bit_indexed_name", "16-bit_indexed_name" or "24-bit_indexed_name" for 1, 2 or 3 bytes.
std::string identifier_map_format(int index_bytes);

class IdentifierMapReader {
public:
    static Status open(std::shared_ptr<const ByteSource> source, const LayerReaderOptions& options,
                       std::unique_ptr<IdentifierMapReader>* out);
    static Status open_file(const std::string& path, const LayerReaderOptions& options,
                            std::unique_ptr<IdentifierMapReader>* out);
    ~IdentifierMapReader();

    const InfoHeader& header() const;
    const Resolution& resolution() const;
    int scanline_length() const { return resolution().scanline_length(); }
    int scanline_count() const { return resolution().scanline_count(); }
    int index_bytes() const;
    const ByteSource& source() const;

    // The name table, in index order: every NUL-terminated name after the indices, as Radiance
    // counts them. Text after the last NUL is not a name (header().warnings() says so). A file
    // may hold more names than its indices can address, and indices may point past the table
    // (Radiance's decoder then fails with "bad ID index"): both are left for the caller to judge.
    const std::vector<std::string>& identifiers() const;
    // Where the name table starts.
    int64_t table_offset() const;

    // File scanlines [begin, end), one index per pixel. Several threads may read at once.
    Status read_indices(int begin, int end, uint32_t* out) const;

private:
    struct Impl;
    explicit IdentifierMapReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// Indices given to names in the order they are first seen, as rcode_ident assigns them.
class IdentifierTable {
public:
    // The index of `name`, adding it when new.
    uint32_t index_of(const std::string& name);
    const std::vector<std::string>& names() const { return names_; }

private:
    std::vector<std::string> names_;
    std::unordered_map<std::string, uint32_t> index_;
};

class IdentifierMapWriter {
public:
    // Writes the header at once, as rcode_ident does: the header's lines without FORMAT, then
    // FORMAT for `index_bytes` (1, 2 or 3), the empty line and the resolution line. The sink must
    // outlive the writer.
    static Status open(ByteSink* sink, const InfoHeader& header, int index_bytes,
                       const Resolution& resolution, const LayerWriterOptions& options,
                       std::unique_ptr<IdentifierMapWriter>* out);
    ~IdentifierMapWriter();

    // The next `count` file scanlines, one index per pixel; each must fit in index_bytes.
    Status write_indices(int count, const uint32_t* indices);
    // Append the name table and flush. Every index written must name an entry; names cannot
    // hold NUL.
    Status finish(const std::vector<std::string>& names);
    int scanlines_written() const;

private:
    struct Impl;
    explicit IdentifierMapWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
