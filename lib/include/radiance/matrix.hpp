// SPDX-License-Identifier: Apache-2.0
// Radiance's matrices, as rmtxop, rcomb, rcontrib, dctimestep and gendaymtx write them: an
// information header (NROWS=, NCOLS=, NCOMP=, BigEndian=, FORMAT=), then rows of columns of
// components in one of six FORMATs: ascii (text numbers), float or double (binary, byte order from
// BigEndian=), 32-bit_rle_rgbe or 32-bit_rle_xyze (a picture scanline per row, with a resolution
// line when the header gives no NCOLS), Radiance_spectra (a shared-exponent spectrum per element).
//
// Reading gives the values rmtxop 6.0 holds in memory (its rmx_load()): floats, text read as
// scanf's "%f" reads it, doubles rounded to float, EXPOSURE and COLORCORR undone; writing gives
// the bytes rmtxop writes for the same values and header lines.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/info_header.hpp"
#include "radiance/limits.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

enum class MatrixFormat { Ascii, Float, Double, Rgbe, Xyze, Spectra };

// The FORMAT= value of each ("ascii", "float", "double", "32-bit_rle_rgbe", "32-bit_rle_xyze",
// "Radiance_spectra"), and back; false for a name that is none of them.
const char* matrix_format_name(MatrixFormat format);
bool matrix_format_from_name(const std::string& name, MatrixFormat* out);

struct MatrixShape {
    int rows = 0;
    int columns = 0;
    int components = 3;
    int64_t elements() const { return int64_t(rows) * columns; }
    int64_t values() const { return elements() * components; }
};

struct MatrixReaderOptions {
    // The pictures' guards: elements count as pixels, a row's decoded doubles as a scanline.
    RasterLimits limits;
};

class MatrixReader {
public:
    static Status open(std::shared_ptr<const ByteSource> source, const MatrixReaderOptions& options,
                       std::unique_ptr<MatrixReader>* out);
    static Status open_file(const std::string& path, const MatrixReaderOptions& options,
                            std::unique_ptr<MatrixReader>* out);
    ~MatrixReader();

    // Every header line, as in the file.
    const InfoHeader& header() const;
    // The lines rmtxop passes on to what it writes: all but the identification line, NROWS,
    // NCOLS, NCOMP, BigEndian, EXPOSURE, COLORCORR, WAVELENGTH_SPLITS and FORMAT.
    const std::vector<std::string>& info() const;
    MatrixFormat format() const;
    // False when the header has no FORMAT (Radiance then reads text).
    bool has_format() const;
    const MatrixShape& shape() const;
    int rows() const { return shape().rows; }
    int columns() const { return shape().columns; }
    int components() const { return shape().components; }
    // True when the size came from a resolution line ("-Y rows +X columns").
    bool has_resolution_line() const;
    // WAVELENGTH_SPLITS (the defaults without one), as the float values Radiance keeps.
    const std::array<double, 4>& wavelength_splits() const;
    // What each component is multiplied by on reading: 1 / the EXPOSURE and COLORCORR products,
    // as Radiance computes them (in float); all 1 without those lines.
    const std::vector<float>& scale() const;
    // Where the data starts.
    int64_t data_offset() const;
    const ByteSource& source() const;

    // Rows [begin, end): columns x components values each, row by row, column by column: the
    // values rmtxop -ff writes. Several threads may read at once; binary formats are read at
    // known offsets, text and scanline formats through an index of row starts built as rows are
    // met.
    Status read_rows(int begin, int end, float* out) const;
    // The same values as doubles, as rmtxop -fd writes them.
    Status read_rows(int begin, int end, double* out) const;

private:
    struct Impl;
    explicit MatrixReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

struct MatrixWriterOptions {
    // Written as WAVELENGTH_SPLITS= for matrices of more than 3 components when not the defaults.
    std::array<double, 4> wavelength_splits = kDefaultWavelengthSplits;
    // RGBE and XYZE rows of this length up to 32767 are run-length encoded (Radiance 6.0a: 17).
    int min_rle_length = 17;
};

class MatrixWriter {
public:
    // Writes the header at once as rmtxop's rmx_write_header() does: the header's lines (minus
    // the variables this writer sets), NROWS and NCOLS for text and binary formats, NCOMP unless
    // RGBE/XYZE, WAVELENGTH_SPLITS, BigEndian for binary formats, FORMAT (padded so binary data
    // starts aligned), the empty line, and "-Y rows +X columns" for RGBE, XYZE and spectra. As
    // for rmtxop, RGBE or XYZE of more than 3 components is written as spectra; 1 component as
    // RGBE or XYZE is grey; spectra need more than 3. The sink must outlive the writer.
    static Status open(ByteSink* sink, const InfoHeader& header, MatrixFormat format,
                       const MatrixShape& shape, const MatrixWriterOptions& options,
                       std::unique_ptr<MatrixWriter>* out);
    ~MatrixWriter();

    // The format actually written (see open).
    MatrixFormat format() const;
    // The next `count` rows, columns x components values each. Doubles are rounded to float
    // first, as rmtxop holds what it reads.
    Status write_rows(int count, const float* values);
    Status write_rows(int count, const double* values);
    // Check every row was written and flush the sink.
    Status finish();
    int rows_written() const;

private:
    struct Impl;
    explicit MatrixWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
