// SPDX-License-Identifier: Apache-2.0
#include "matrix_rows.hpp"

#include <algorithm>
#include <cstring>

#include "radiance/info_header.hpp"
#include "radiance/pixel_codec.hpp"
#include "radiance/scanline_codec.hpp"

namespace radiance {

const char* matrix_format_name(MatrixFormat format) {
    switch (format) {
        case MatrixFormat::Ascii: return "ascii";
        case MatrixFormat::Float: return "float";
        case MatrixFormat::Double: return "double";
        case MatrixFormat::Rgbe: return "32-bit_rle_rgbe";
        case MatrixFormat::Xyze: return "32-bit_rle_xyze";
        case MatrixFormat::Spectra: return "Radiance_spectra";
    }
    return "";
}

bool matrix_format_from_name(const std::string& name, MatrixFormat* out) {
    for (MatrixFormat f : {MatrixFormat::Ascii, MatrixFormat::Float, MatrixFormat::Double,
                           MatrixFormat::Rgbe, MatrixFormat::Xyze, MatrixFormat::Spectra})
        if (name == matrix_format_name(f)) {
            *out = f;
            return true;
        }
    return false;
}

namespace detail {
namespace {

// Every run-length-encoded row spends at least one 4-byte group.
constexpr int64_t kMinScanlineBytes = 4;
// The longest number text accepted (parse_number's limit).
constexpr size_t kNumberWindow = 512;

bool scanline_rows(const MatrixLayout& l) {
    return l.format == MatrixFormat::Rgbe || l.format == MatrixFormat::Xyze ||
           (l.format == MatrixFormat::Spectra && l.shape.components == 3);
}

template <size_t N>
void swap_bytes(uint8_t* p, size_t count) {
    for (size_t i = 0; i < count; ++i, p += N) std::reverse(p, p + N);
}

}  // namespace

int64_t fixed_row_bytes(const MatrixLayout& l) {
    const int64_t elements = l.shape.columns;
    switch (l.format) {
        case MatrixFormat::Float: return elements * l.shape.components * 4;
        case MatrixFormat::Double: return elements * l.shape.components * 8;
        case MatrixFormat::Spectra:
            return l.shape.components == 3 ? 0 : elements * (l.shape.components + 1);
        default: return 0;
    }
}

Status check_matrix_size(const MatrixLayout& l, const ByteSource& source,
                         const RasterLimits& limits) {
    const MatrixShape& s = l.shape;
    const std::string size = std::to_string(s.rows) + "x" + std::to_string(s.columns) + "x" +
                             std::to_string(s.components) + " matrix";
    auto refuse = [&](ErrorKind kind, const std::string& why) {
        return Status::failure(kind, size + ": " + why)
            .in_source(source.name())
            .at_offset(l.data_offset);
    };
    RADIANCE_TRY(check_raster_limits(limits, s.columns, s.rows, int64_t(s.components) * 4,
                                     fixed_row_bytes(l) / std::max(1, s.columns))
                     .in_source(source.name())
                     .at_offset(l.data_offset));
    if (source.size() < 0) return {};
    const int64_t left = source.size() - l.data_offset;
    const int64_t fixed = fixed_row_bytes(l);
    // Text needs a character per value and a separator between values.
    const int64_t needed = fixed > 0          ? fixed * s.rows
                           : scanline_rows(l) ? kMinScanlineBytes * s.rows
                           : s.values() > 0   ? 2 * s.values() - 1
                                              : 0;
    if (needed > left)
        return refuse(ErrorKind::Truncated, "needs " + std::string(fixed > 0 ? "" : "at least ") +
                                                std::to_string(needed) +
                                                " bytes of data; the file has " +
                                                std::to_string(std::max<int64_t>(0, left)));
    return {};
}

RowDecoder::RowDecoder(const MatrixLayout& layout) : layout_(layout) {
    const size_t columns = static_cast<size_t>(layout.shape.columns);
    const size_t components = static_cast<size_t>(layout.shape.components);
    if (layout.format != MatrixFormat::Ascii)
        bytes_.resize(columns * std::max<size_t>(components + 1, 4) + 64);
}

Status RowDecoder::decode(ByteCursor& in, float* out) {
    const MatrixShape& s = layout_.shape;
    switch (layout_.format) {
        case MatrixFormat::Ascii: return decode_text(in, out);
        case MatrixFormat::Float:
        case MatrixFormat::Double: return decode_binary(in, out);
        case MatrixFormat::Rgbe:
        case MatrixFormat::Xyze:
        case MatrixFormat::Spectra: {
            const int nc = s.components;
            if (scanline_rows(layout_)) {
                RADIANCE_TRY(out ? decode_scanline4(in, s.columns, bytes_.data())
                                 : skip_scanline4(in, s.columns));
            } else {
                RADIANCE_TRY(
                    decode_scanline_flat(in, s.columns, nc + 1, out ? bytes_.data() : nullptr));
            }
            // Radiance's colr_color() and scolr2scolor().
            if (out) decode_pixels(bytes_.data(), static_cast<size_t>(s.columns), nc, out);
            return {};
        }
    }
    return {};
}

// rmx_load_float() and rmx_load_double(): the values, byte-swapped when BigEndian says so,
// doubles rounded to float.
Status RowDecoder::decode_binary(ByteCursor& in, float* out) {
    const size_t values = size_t(layout_.shape.columns) * size_t(layout_.shape.components);
    const size_t size = layout_.format == MatrixFormat::Float ? 4 : 8;
    // In pieces, so a row never asks the cursor for more than its window.
    for (size_t done = 0; done < values;) {
        const size_t n = std::min(values - done, size_t(1) << 14);
        const uint8_t* p = in.take(n * size);
        if (!p) return in.error(ErrorKind::Truncated, "the data ends inside a row");
        if (out) {
            if (bytes_.size() < n * size) bytes_.resize(n * size);
            uint8_t* b = bytes_.data();
            std::memcpy(b, p, n * size);
            if (layout_.swap) {
                if (size == 4) swap_bytes<4>(b, n);
                else swap_bytes<8>(b, n);
            }
            if (size == 4) {
                std::memcpy(out + done, b, n * 4);
            } else {
                for (size_t i = 0; i < n; ++i) {
                    double d;
                    std::memcpy(&d, b + 8 * i, 8);
                    out[done + i] = static_cast<float>(d);
                }
            }
        }
        done += n;
    }
    return {};
}

// rmx_load_ascii(): fscanf("%f") for each value, across any white space and line ends.
Status RowDecoder::decode_text(ByteCursor& in, float* out) {
    const size_t values = size_t(layout_.shape.columns) * size_t(layout_.shape.components);
    for (size_t i = 0; i < values; ++i) {
        for (int c; (c = in.peek()) >= 0 && (c == ' ' || (c >= '\t' && c <= '\r'));) in.advance(1);
        const size_t got = in.ensure(kNumberWindow);
        const char* text = reinterpret_cast<const char*>(in.data());
        float v = 0;
        const char* stop = nullptr;
        if (got == 0 || !parse_number(text, text + got, &v, &stop))
            return in.error(got == 0 ? ErrorKind::Truncated : ErrorKind::BadScanline,
                            got == 0 ? "the data ends inside a row"
                                     : "not a number where value " + std::to_string(i) +
                                           " of the row should be");
        in.advance(static_cast<size_t>(stop - text));
        if (out) out[i] = v;
    }
    return {};
}

void encode_row(MatrixFormat format, const MatrixShape& shape, int min_rle_length, const float* row,
                std::vector<uint8_t>* scratch, std::vector<uint8_t>* out) {
    const size_t columns = static_cast<size_t>(shape.columns);
    const int nc = shape.components;
    const size_t values = columns * static_cast<size_t>(nc);
    auto append = [out](const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        out->insert(out->end(), b, b + n);
    };
    switch (format) {
        case MatrixFormat::Ascii: {
            // rmx_write_ascii(): " %.7e" per component, a tab after each column.
            for (size_t j = 0; j < columns; ++j) {
                for (int k = 0; k < nc; ++k) {
                    const std::string text =
                        format_number(" %.7e", row[j * size_t(nc) + size_t(k)]);
                    append(text.data(), text.size());
                }
                out->push_back('\t');
            }
            out->push_back('\n');
            return;
        }
        case MatrixFormat::Float: append(row, values * sizeof(float)); return;
        case MatrixFormat::Double:
            for (size_t i = 0; i < values; ++i) {
                const double d = row[i];
                append(&d, sizeof d);
            }
            return;
        case MatrixFormat::Rgbe:
        case MatrixFormat::Xyze: {
            // setcolr() of each element (one component is grey), then a picture scanline.
            scratch->resize(columns * 4);
            for (size_t j = 0; j < columns; ++j) {
                const float* v = row + j * size_t(nc);
                const float grey[3] = {v[0], v[0], v[0]};
                encode_pixels(nc == 1 ? grey : v, 1, 3, scratch->data() + 4 * j);
            }
            encode_scanline4(scratch->data(), shape.columns, min_rle_length, out);
            return;
        }
        case MatrixFormat::Spectra: {
            // scolor2scolr() of each element; rows of more than 3 components are flat.
            const size_t at = out->size();
            out->resize(at + columns * size_t(nc + 1));
            encode_pixels(row, columns, nc, out->data() + at);
            return;
        }
    }
}

}  // namespace detail
}  // namespace radiance
