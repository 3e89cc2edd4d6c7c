// SPDX-License-Identifier: Apache-2.0
// Radiance's 32-bit encoded normal maps (.nrm, FORMAT=32-bit_encoded_normal), as rcode_norm and
// rtpict write them: an information header, a resolution line (or NROWS=/NCOLS=), then one
// big-endian 32-bit direction code per pixel in file order (Radiance's encodedir(): signs, which
// axis is largest, and two 13-bit components; about 0.002 degrees of error). Code 0 means no
// surface and decodes to (0, 0, 0).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/geometry.hpp"
#include "radiance/info_header.hpp"
#include "radiance/layer_options.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

constexpr const char* kNormalMapFormat = "32-bit_encoded_normal";

// Radiance's encodedir() of a unit vector, and decodedir(), exactly.
int32_t encode_direction(const Vec3& unit);
Vec3 decode_direction(int32_t code);
// What rcode_norm writes for a vector of any length: normalized (Radiance's way), then encoded.
int32_t encode_normal(Vec3 v);

class NormalMapReader {
public:
    static Status open(std::shared_ptr<const ByteSource> source, const LayerReaderOptions& options,
                       std::unique_ptr<NormalMapReader>* out);
    static Status open_file(const std::string& path, const LayerReaderOptions& options,
                            std::unique_ptr<NormalMapReader>* out);
    ~NormalMapReader();

    const InfoHeader& header() const;
    const Resolution& resolution() const;
    bool has_resolution_line() const;
    int scanline_length() const { return resolution().scanline_length(); }
    int scanline_count() const { return resolution().scanline_count(); }
    const ByteSource& source() const;

    // File scanlines [begin, end). Several threads may read at once.
    Status read_codes(int begin, int end, int32_t* out) const;
    // x, y, z per pixel, the values of rcode_norm -r -ff.
    Status read_normals(int begin, int end, float* out) const;

private:
    struct Impl;
    explicit NormalMapReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

class NormalMapWriter {
public:
    // Writes the header at once, as rcode_norm does: the header's lines without FORMAT,
    // BigEndian, NCOMP, NROWS and NCOLS, then FORMAT (padded so the codes start at a multiple of
    // 4), the empty line and the resolution line. The sink must outlive the writer.
    static Status open(ByteSink* sink, const InfoHeader& header, const Resolution& resolution,
                       const LayerWriterOptions& options, std::unique_ptr<NormalMapWriter>* out);
    ~NormalMapWriter();

    // The next `count` file scanlines: x, y, z per pixel, normalized and encoded as rcode_norm
    // does (a zero vector gives code 0).
    Status write_normals(int count, const float* normals);
    Status write_codes(int count, const int32_t* codes);
    Status finish();
    int scanlines_written() const;

private:
    struct Impl;
    explicit NormalMapWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
