// SPDX-License-Identifier: Apache-2.0
// Radiance's 16-bit encoded depth maps (.dpt, FORMAT=16-bit_encoded_depth), as rcode_depth,
// rxpict -d and rtpict write them: an information header with REFDEPTH= (the reference depth and
// its unit, e.g. "1/meter"), a resolution line (or NROWS=/NCOLS= in the header), then one
// big-endian 16-bit code per pixel in file order.
//
// Codes from -32768 to -1 cover depths (0, reference] linearly and -1 to 32767 cover
// [reference, infinity) in 1/depth, so precision is finest near the camera. Decoding is Radiance's
// code2depth() in double precision, rounded once to float: the values of rcode_depth -r -ff.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"
#include "radiance/layer_options.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

constexpr const char* kDepthMapFormat = "16-bit_encoded_depth";
// The depth Radiance gives the largest code and takes as "no surface" (its FHUGE).
constexpr double kInfiniteDepth = 1e10;

// Radiance's depth2code() and code2depth(), exactly.
int depth_to_code(double depth, double reference_depth);
double code_to_depth(int code, double reference_depth);

// The reference depth a REFDEPTH= value gives: its leading number, read as C's atof reads it
// ("2.5/m" gives 2.5). Fails unless it is positive and finite.
Status parse_reference_depth(const std::string& text, double* out);

class DepthMapReader {
public:
    static Status open(std::shared_ptr<const ByteSource> source, const LayerReaderOptions& options,
                       std::unique_ptr<DepthMapReader>* out);
    static Status open_file(const std::string& path, const LayerReaderOptions& options,
                            std::unique_ptr<DepthMapReader>* out);
    ~DepthMapReader();

    // Every header line, REFDEPTH= and VIEW= included.
    const InfoHeader& header() const;
    // The stored raster runs as this resolution says; NROWS/NCOLS give the standard orientation.
    const Resolution& resolution() const;
    // False when the size came from NROWS= and NCOLS= (rcode_depth -Ho output given them later).
    bool has_resolution_line() const;
    int scanline_length() const { return resolution().scanline_length(); }
    int scanline_count() const { return resolution().scanline_count(); }
    // The REFDEPTH= value as written, trailing blanks removed; "1" without one, which is what
    // Radiance's decoders then assume.
    const std::string& reference_depth_text() const;
    bool has_reference_depth() const;
    double reference_depth() const;
    const ByteSource& source() const;

    // File scanlines [begin, end), one value per pixel. Several threads may read at once.
    Status read_codes(int begin, int end, int16_t* out) const;
    Status read_depths(int begin, int end, float* out) const;
    // The world point of every pixel from its depth and the header's VIEW, as rcode_depth -p
    // computes it: x, y, z per pixel. Pixels at infinite depth, or outside a fisheye's circle, give
    // the view point. Fails when the header has no usable view.
    Status read_world_positions(int begin, int end, float* out) const;
    // Whether read_world_positions can work: a failure says why not (no VIEW, a SAMP360= line
    // marking a 360-degree sample layout, a view Radiance refuses).
    Status world_position_status() const;

private:
    struct Impl;
    explicit DepthMapReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

class DepthMapWriter {
public:
    // Writes the header at once, as rcode_depth does: the header's lines without FORMAT,
    // BigEndian, NCOMP, NROWS, NCOLS and REFDEPTH, then REFDEPTH=`reference_depth` (e.g. "1/meter",
    // which must parse as a positive depth), FORMAT (padded so the codes start at an even offset),
    // the empty line and the resolution line. The sink must outlive the writer.
    static Status open(ByteSink* sink, const InfoHeader& header, const std::string& reference_depth,
                       const Resolution& resolution, const LayerWriterOptions& options,
                       std::unique_ptr<DepthMapWriter>* out);
    ~DepthMapWriter();

    // The next `count` file scanlines: one depth per pixel, encoded as rcode_depth encodes them.
    Status write_depths(int count, const float* depths);
    Status write_codes(int count, const int16_t* codes);
    // Check every scanline was written and flush the sink.
    Status finish();
    int scanlines_written() const;

private:
    struct Impl;
    explicit DepthMapWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
