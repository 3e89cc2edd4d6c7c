// SPDX-License-Identifier: Apache-2.0
// Writing a matrix as rmtxop's rmx_write_header() and rmx_write_data() do.
#include "matrix_rows.hpp"
#include "radiance/matrix.hpp"

namespace radiance {

struct MatrixWriter::Impl {
    ByteSink* sink = nullptr;
    MatrixFormat format = MatrixFormat::Ascii;
    MatrixShape shape;
    MatrixWriterOptions options;
    int written = 0;
    bool finished = false;
    Status failed;
    std::vector<uint8_t> scratch, encoded;

    Status fail(Status s) {
        if (!s.ok() && failed.ok()) failed = s;
        return s;
    }
    Status put(const void* data, size_t n) { return fail(sink->write(data, n)); }
};

namespace {

Status invalid(const ByteSink* sink, const std::string& why) {
    return Status::failure(ErrorKind::InvalidArgument, why).in_source(sink->name());
}

// The header's lines minus the variables the writer sets, as rmtxop never passes them on.
InfoHeader info_lines(const InfoHeader& header) {
    InfoHeader h = header;
    for (const char* name : {"NROWS", "NCOLS", "NCOMP", "BigEndian", "EXPOSURE", "COLORCORR",
                             "WAVELENGTH_SPLITS", "FORMAT"})
        h.remove_variable(name);
    return h;
}

}  // namespace

MatrixWriter::MatrixWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MatrixWriter::~MatrixWriter() = default;

Status MatrixWriter::open(ByteSink* sink, const InfoHeader& header, MatrixFormat format,
                          const MatrixShape& shape, const MatrixWriterOptions& options,
                          std::unique_ptr<MatrixWriter>* out) {
    if (shape.rows <= 0 || shape.columns <= 0 || shape.components <= 0)
        return invalid(sink, "a matrix needs positive rows, columns and components");
    const int nc = shape.components;
    // rmx_write_header(): more than 3 components make RGBE or XYZE spectra.
    if ((format == MatrixFormat::Rgbe || format == MatrixFormat::Xyze) && nc > 3)
        format = MatrixFormat::Spectra;
    const bool rgbe = format == MatrixFormat::Rgbe || format == MatrixFormat::Xyze;
    if (format == MatrixFormat::Spectra && (nc <= 3 || nc > detail::kMaxSpectralMatrixComponents))
        return invalid(sink, "spectral matrices have 4 to " +
                                 std::to_string(detail::kMaxSpectralMatrixComponents) +
                                 " components, not " + std::to_string(nc));
    if (rgbe && nc == 2)
        return invalid(sink, "RGBE and XYZE matrices have 1 or 3 components, not 2");
    if (options.min_rle_length < 8)
        return invalid(sink, "RLE rows shorter than 8 are not readable by every Radiance");

    InfoHeader h = info_lines(header);
    const bool binary = format == MatrixFormat::Float || format == MatrixFormat::Double;
    const bool pixels = rgbe || format == MatrixFormat::Spectra;
    if (!pixels) {
        h.add_nrows(shape.rows);
        h.add_ncols(shape.columns);
    }
    if (!rgbe) h.add_ncomp(nc);
    if (nc > 3 && options.wavelength_splits != kDefaultWavelengthSplits) {
        // Radiance keeps the splits as floats and prints them with %g.
        std::array<double, 4> wl;
        for (size_t i = 0; i < 4; ++i) wl[i] = static_cast<float>(options.wavelength_splits[i]);
        h.add_wavelength_splits(wl);
    }
    if (binary) h.add_big_endian(detail::kNativeBigEndian);
    h.set_format(matrix_format_name(format));
    std::string text = h.serialize();
    if (pixels)
        text += Resolution{kStandardOrientation, shape.columns, shape.rows}.to_string() + "\n";

    auto m = std::make_unique<Impl>();
    m->sink = sink;
    m->format = format;
    m->shape = shape;
    m->options = options;
    RADIANCE_TRY(m->put(text.data(), text.size()));
    out->reset(new MatrixWriter(std::move(m)));
    return {};
}

MatrixFormat MatrixWriter::format() const { return impl_->format; }
int MatrixWriter::rows_written() const { return impl_->written; }

Status MatrixWriter::write_rows(int count, const float* values) {
    Impl& m = *impl_;
    if (!m.failed.ok()) return m.failed;
    if (m.finished || count < 0 || count > m.shape.rows - m.written)
        return invalid(m.sink, "writing " + std::to_string(count) + " rows after " +
                                   std::to_string(m.written) + " of " +
                                   std::to_string(m.shape.rows));
    const size_t row_values = size_t(m.shape.columns) * size_t(m.shape.components);
    // Rows are encoded into one buffer and written in pieces of about a megabyte.
    m.encoded.clear();
    for (int r = 0; r < count; ++r) {
        detail::encode_row(m.format, m.shape, m.options.min_rle_length,
                           values + size_t(r) * row_values, &m.scratch, &m.encoded);
        if (m.encoded.size() >= (size_t(1) << 20) || r + 1 == count) {
            RADIANCE_TRY(m.put(m.encoded.data(), m.encoded.size()));
            m.encoded.clear();
        }
    }
    m.written += count;
    return {};
}

Status MatrixWriter::write_rows(int count, const double* values) {
    const size_t row_values = size_t(impl_->shape.columns) * size_t(impl_->shape.components);
    std::vector<float> row(row_values);
    for (int r = 0; r < count; ++r) {
        const double* v = values + size_t(r) * row_values;
        for (size_t i = 0; i < row_values; ++i) row[i] = static_cast<float>(v[i]);
        RADIANCE_TRY(write_rows(1, row.data()));
    }
    return {};
}

Status MatrixWriter::finish() {
    Impl& m = *impl_;
    if (!m.failed.ok()) return m.failed;
    if (m.finished) return {};
    if (m.written != m.shape.rows)
        return invalid(m.sink, "matrix incomplete: " + std::to_string(m.written) + " of " +
                                   std::to_string(m.shape.rows) + " rows written");
    RADIANCE_TRY(m.fail(m.sink->finish()));
    m.finished = true;
    return {};
}

}  // namespace radiance
