// SPDX-License-Identifier: Apache-2.0
// Reading a matrix as rmtxop's rmx_load() does: the header variables it takes (NROWS, NCOLS,
// NCOMP, BigEndian, EXPOSURE, COLORCORR, WAVELENGTH_SPLITS, FORMAT) with its refusals, then rows
// decoded to doubles and the exposure undone.
#include <algorithm>
#include <cstring>
#include <mutex>

#include "matrix_rows.hpp"
#include "radiance/matrix.hpp"

namespace radiance {

struct MatrixReader::Impl {
    std::shared_ptr<const ByteSource> source;
    InfoHeader header;
    std::vector<std::string> info;
    detail::MatrixLayout layout;
    bool has_format = false;
    bool has_resolution_line = false;
    std::array<double, 4> splits = kDefaultWavelengthSplits;
    std::vector<float> scale;
    bool scaled = false;
    // For text and scanline rows, whose lengths vary: the starts of rows 0 .. offsets.size() - 1.
    mutable std::mutex index_mutex;
    mutable std::vector<int64_t> offsets;

    Status offset_of(int row, int64_t* out) const;
    void record(int row, int64_t offset) const;
};

namespace {

// The value after "NAME=" of the last line of that variable; false when there is none.
bool last_value(const std::vector<std::string>& lines, const char* name, std::string* value) {
    const size_t n = std::strlen(name);
    bool found = false;
    for (const std::string& line : lines)
        if (line.compare(0, n, name) == 0 && line.size() > n && line[n] == '=') {
            *value = line.substr(n + 1);
            found = true;
        }
    return found;
}

// C's atoi.
int atoi_of(const std::string& text) {
    double v = 0;
    const char* stop = nullptr;
    if (!parse_number(text.data(), text.data() + text.size(), &v, &stop)) return 0;
    return v >= -2147483648.0 && v <= 2147483647.0 ? static_cast<int>(v) : 0;
}

// Up to `count` floats as C's sscanf("%f %f ...") reads them; true when all are there.
bool floats_of(const std::string& text, int count, float* out) {
    const char* p = text.data();
    const char* end = p + text.size();
    for (int i = 0; i < count; ++i) {
        double v = 0;
        if (!parse_number(p, end, &v, &p)) return false;
        out[i] = static_cast<float>(v);
    }
    return true;
}

bool is_variable(const std::string& line, const char* name) {
    const size_t n = std::strlen(name);
    return line.compare(0, n, name) == 0 && line.size() > n && line[n] == '=';
}

}  // namespace

MatrixReader::MatrixReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MatrixReader::~MatrixReader() = default;

Status MatrixReader::open(std::shared_ptr<const ByteSource> source,
                          const MatrixReaderOptions& options, std::unique_ptr<MatrixReader>* out) {
    auto m = std::make_unique<Impl>();
    const std::string name = source->name();
    int64_t end = 0;
    RADIANCE_TRY(
        read_info_header(*source, 0, &m->header, &end, options.limits.header).in_source(name));
    const InfoHeader& h = m->header;
    auto refuse = [&](ErrorKind kind, const std::string& why, int64_t at) {
        return Status::failure(kind, why).in_source(name).at_offset(std::max<int64_t>(at, 0));
    };
    auto at_line = [&](const char* variable) { return m->header.variable_offset(variable); };
    detail::MatrixLayout& layout = m->layout;
    layout.format = MatrixFormat::Ascii;  // Radiance's assumption without a FORMAT line
    if (h.has_format()) {
        m->has_format = true;
        if (!matrix_format_from_name(h.format(), &layout.format))
            return refuse(ErrorKind::BadFormat, "FORMAT=" + h.format() + " is not a matrix format",
                          h.format_offset());
    }
    // The variables rmx_load() takes, each refused as it refuses it.
    const std::vector<std::string>& lines = h.lines();
    std::string v;
    MatrixShape& shape = layout.shape;
    if (last_value(lines, "NCOMP", &v) && (shape.components = atoi_of(v)) <= 0)
        return refuse(ErrorKind::BadHeader, "NCOMP=" + v + ": not a positive count",
                      at_line("NCOMP"));
    if (last_value(lines, "NROWS", &v) && (shape.rows = atoi_of(v)) <= 0)
        return refuse(ErrorKind::BadHeader, "NROWS=" + v + ": not a positive count",
                      at_line("NROWS"));
    if (last_value(lines, "NCOLS", &v) && (shape.columns = atoi_of(v)) <= 0)
        return refuse(ErrorKind::BadHeader, "NCOLS=" + v + ": not a positive count",
                      at_line("NCOLS"));
    float cexp[3] = {1, 1, 1};  // Radiance multiplies these in float
    for (size_t n = 0; n < lines.size(); ++n) {
        const std::string& line = lines[n];
        const int64_t here = h.line_offset(n);
        if (is_variable(line, "EXPOSURE")) {
            const std::string value = line.substr(9);
            double e = 0;
            const char* stop = nullptr;
            if (!parse_number(value.data(), value.data() + value.size(), &e, &stop)) e = 0;
            const float f = static_cast<float>(e);
            if (!(f > 0))
                return refuse(ErrorKind::BadHeader, line + ": not a positive exposure", here);
            for (float& c : cexp) c *= f;
        } else if (is_variable(line, "COLORCORR")) {
            float cc[3];
            if (!floats_of(line.substr(10), 3, cc))
                return refuse(ErrorKind::BadHeader, line + ": not three numbers", here);
            for (int i = 0; i < 3; ++i) cexp[i] *= cc[i];
        } else if (is_variable(line, "WAVELENGTH_SPLITS")) {
            float wl[4];
            if (!floats_of(line.substr(18), 4, wl))
                return refuse(ErrorKind::BadHeader, line + ": not four numbers", here);
            for (int i = 0; i < 4; ++i) m->splits[static_cast<size_t>(i)] = wl[i];
        } else if (!is_variable(line, "NCOMP") && !is_variable(line, "NROWS") &&
                   !is_variable(line, "NCOLS") && !is_variable(line, "BigEndian")) {
            m->info.push_back(line);
        }
    }
    const bool rgbe = layout.format == MatrixFormat::Rgbe || layout.format == MatrixFormat::Xyze;
    if (rgbe && shape.components != 3)
        return refuse(
            ErrorKind::BadFormat,
            std::string(matrix_format_name(layout.format)) +
                " matrices have 3 components, not NCOMP=" + std::to_string(shape.components),
            at_line("NCOMP"));
    if (layout.format == MatrixFormat::Spectra &&
        (shape.components < 3 || shape.components > detail::kMaxSpectralMatrixComponents))
        return refuse(ErrorKind::BadFormat,
                      "spectral matrices have 3 to " +
                          std::to_string(detail::kMaxSpectralMatrixComponents) +
                          " components, not NCOMP=" + std::to_string(shape.components),
                      at_line("NCOMP"));
    layout.data_offset = end;
    if (shape.columns <= 0) {
        // As rmx_load_header(): without NCOLS, a standard resolution line gives the size.
        Resolution res;
        std::string line;
        RADIANCE_TRY(read_resolution(*source, end, &res, &line, &layout.data_offset));
        if (res.flags != kStandardOrientation)
            return refuse(
                ErrorKind::BadResolution,
                "a matrix's resolution line is \"-Y rows +X columns\", not \"" + line + "\"", end);
        shape.rows = res.yres;
        shape.columns = res.xres;
        m->has_resolution_line = true;
    }
    if (shape.rows <= 0)
        return refuse(ErrorKind::BadHeader, "no NROWS: the matrix's number of rows is unknown",
                      end);
    layout.swap = h.big_endian().value_or(detail::kNativeBigEndian) != detail::kNativeBigEndian;
    RADIANCE_TRY(detail::check_matrix_size(layout, *source, options.limits));

    m->scale.assign(static_cast<size_t>(shape.components), 1.0f);
    if (cexp[0] != 1.f || cexp[1] != 1.f || cexp[2] != 1.f) {
        // rmx_load(): 1 / cexp per colour channel, rounded to float (the matrix's type);
        // components past the third take the second's.
        m->scaled = true;
        for (int k = 0; k < shape.components; ++k)
            m->scale[static_cast<size_t>(k)] = static_cast<float>(1. / cexp[k < 3 ? k : 1]);
    }
    m->source = std::move(source);
    m->offsets.push_back(layout.data_offset);
    out->reset(new MatrixReader(std::move(m)));
    return {};
}

Status MatrixReader::open_file(const std::string& path, const MatrixReaderOptions& options,
                               std::unique_ptr<MatrixReader>* out) {
    std::unique_ptr<ByteSource> file;
    RADIANCE_TRY(open_file_source(path, &file));
    return open(std::move(file), options, out);
}

const InfoHeader& MatrixReader::header() const { return impl_->header; }
const std::vector<std::string>& MatrixReader::info() const { return impl_->info; }
MatrixFormat MatrixReader::format() const { return impl_->layout.format; }
bool MatrixReader::has_format() const { return impl_->has_format; }
const MatrixShape& MatrixReader::shape() const { return impl_->layout.shape; }
bool MatrixReader::has_resolution_line() const { return impl_->has_resolution_line; }
const std::array<double, 4>& MatrixReader::wavelength_splits() const { return impl_->splits; }
const std::vector<float>& MatrixReader::scale() const { return impl_->scale; }
int64_t MatrixReader::data_offset() const { return impl_->layout.data_offset; }
const ByteSource& MatrixReader::source() const { return *impl_->source; }

void MatrixReader::Impl::record(int row, int64_t offset) const {
    std::lock_guard<std::mutex> lock(index_mutex);
    if (offsets.size() == static_cast<size_t>(row)) offsets.push_back(offset);
}

// The start of `row`, parsing (without decoding) the rows between the last one known and it. The
// parse runs outside the lock; a row another thread records meanwhile is simply found again.
Status MatrixReader::Impl::offset_of(int row, int64_t* out) const {
    int known;
    int64_t from;
    {
        std::lock_guard<std::mutex> lock(index_mutex);
        known = static_cast<int>(offsets.size()) - 1;
        if (known >= row) {
            *out = offsets[static_cast<size_t>(row)];
            return {};
        }
        from = offsets.back();
    }
    ByteCursor in(*source, from);
    detail::RowDecoder decoder(layout);
    for (int r = known; r < row; ++r) {
        RADIANCE_TRY(decoder.decode(in, nullptr).in_scanline(r).in_source(source->name()));
        record(r + 1, in.offset());
    }
    *out = in.offset();
    return {};
}

Status MatrixReader::read_rows(int begin, int end, float* out) const {
    const Impl& m = *impl_;
    const MatrixShape& shape = m.layout.shape;
    if (begin < 0 || end > shape.rows || begin > end)
        return Status::failure(ErrorKind::InvalidArgument,
                               "rows " + std::to_string(begin) + ".." + std::to_string(end) +
                                   " requested of " + std::to_string(shape.rows))
            .in_source(m.source->name());
    const size_t row_values = size_t(shape.columns) * size_t(shape.components);
    const int64_t fixed = detail::fixed_row_bytes(m.layout);
    int64_t start = m.layout.data_offset + int64_t(begin) * fixed;
    if (fixed == 0) RADIANCE_TRY(m.offset_of(begin, &start));
    ByteCursor in(*m.source, start);
    detail::RowDecoder decoder(m.layout);
    for (int r = begin; r < end; ++r) {
        float* row = out + size_t(r - begin) * row_values;
        RADIANCE_TRY(decoder.decode(in, row).in_scanline(r).in_source(m.source->name()));
        if (fixed == 0) m.record(r + 1, in.offset());
        // rmx_scale(), in float.
        if (m.scaled)
            for (size_t i = 0; i < row_values; ++i) row[i] *= m.scale[i % size_t(shape.components)];
    }
    return {};
}

Status MatrixReader::read_rows(int begin, int end, double* out) const {
    // Through floats, a bounded batch of rows at a time.
    const size_t row_values = size_t(columns()) * size_t(components());
    const int batch = static_cast<int>(std::max<size_t>(1, (size_t(1) << 16) / row_values));
    if (begin >= end) return read_rows(begin, end, static_cast<float*>(nullptr));  // the check
    std::vector<float> rows;
    for (int r = begin; r < end; r += batch) {
        const int n = std::min(batch, end - r);
        rows.resize(size_t(n) * row_values);
        RADIANCE_TRY(read_rows(r, r + n, rows.data()));
        std::copy(rows.begin(), rows.end(), out + size_t(r - begin) * row_values);
    }
    return {};
}

}  // namespace radiance
