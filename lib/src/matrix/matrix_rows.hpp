// SPDX-License-Identifier: Apache-2.0
// Internal: the row codecs of each matrix FORMAT, shared by the reader and the writer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radiance/byte_cursor.hpp"
#include "radiance/limits.hpp"
#include "radiance/matrix.hpp"

namespace radiance::detail {

// Radiance's MAXCSAMP: the most spectral samples its colour code handles.
constexpr int kMaxSpectralMatrixComponents = 24;

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
constexpr bool kNativeBigEndian = true;
#else
constexpr bool kNativeBigEndian = false;
#endif

struct MatrixLayout {
    MatrixFormat format = MatrixFormat::Ascii;
    MatrixShape shape;
    int64_t data_offset = 0;
    bool swap = false;  // binary data in the other byte order
};

// Bytes per row for the formats whose rows all have the same size (float, double, spectra of more
// than 3 components); 0 for text and run-length-encoded rows.
int64_t fixed_row_bytes(const MatrixLayout& layout);

// Refuse a matrix beyond the limits, or one whose declared size the file cannot hold.
Status check_matrix_size(const MatrixLayout& layout, const ByteSource& source,
                         const RasterLimits& limits);

// Decodes one row at a time from a cursor, to the floats rmtxop holds (out == nullptr only
// parses it).
class RowDecoder {
public:
    explicit RowDecoder(const MatrixLayout& layout);
    Status decode(ByteCursor& in, float* out);

private:
    Status decode_text(ByteCursor& in, float* out);
    Status decode_binary(ByteCursor& in, float* out);
    MatrixLayout layout_;
    std::vector<uint8_t> bytes_;
};

// Encodes one row at a time, as rmtxop's rmx_write_data() does, appending to `out`.
void encode_row(MatrixFormat format, const MatrixShape& shape, int min_rle_length, const float* row,
                std::vector<uint8_t>* scratch, std::vector<uint8_t>* out);

}  // namespace radiance::detail
