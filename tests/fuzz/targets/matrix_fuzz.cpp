// SPDX-License-Identifier: Apache-2.0
// Fuzz the matrix reader, with limits small enough that no input can make the fuzzer allocate
// much. Properties: never crash; errors name the source, an offset inside the input and, for data,
// the row; rows read one at a time backwards (through the row index), all at once, through a
// windowed source and as doubles agree to the bit.
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/matrix.hpp"

using namespace radiance;

namespace {

MatrixReaderOptions small_limits() {
    MatrixReaderOptions o;
    o.limits.header.max_bytes = 1 << 16;
    o.limits.max_dimension = 1 << 12;
    o.limits.max_image_bytes = 1 << 20;
    o.limits.max_scanline_bytes = 1 << 16;
    return o;
}

void check_error(const Status& s, size_t size) {
    FUZZ_CHECK(!s.ok());
    FUZZ_CHECK(s.error().source == "fuzz.mtx");
    FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<MatrixReader> one, windowed;
    Status s = MatrixReader::open(memory_source(data, size, "fuzz.mtx"), small_limits(), &one);
    if (!s.ok()) {
        check_error(s, size);
        return 0;
    }
    FUZZ_CHECK(
        MatrixReader::open(fuzz::windowed_source(data, size, "fuzz.mtx"), small_limits(), &windowed)
            .ok());
    FUZZ_CHECK(one->shape().rows > 0 && one->shape().columns > 0 && one->shape().components > 0);
    const int rows = one->rows();
    const size_t row = size_t(one->columns()) * size_t(one->components());
    std::vector<float> all(row * size_t(rows)), backwards(all.size()), other(all.size());
    const Status all_status = one->read_rows(0, rows, all.data());
    // Backwards from a fresh reader: the row index is built by skipping, then used.
    std::unique_ptr<MatrixReader> fresh;
    FUZZ_CHECK(
        MatrixReader::open(memory_source(data, size, "fuzz.mtx"), small_limits(), &fresh).ok());
    Status first_failure;
    for (int r = rows - 1; r >= 0; --r) {
        const Status rs = fresh->read_rows(r, r + 1, backwards.data() + row * size_t(r));
        if (!rs.ok() && first_failure.ok()) first_failure = rs;
    }
    FUZZ_CHECK(all_status.ok() == first_failure.ok());
    const Status other_status = windowed->read_rows(0, rows, other.data());
    FUZZ_CHECK(other_status.ok() == all_status.ok());
    if (!all_status.ok()) {
        check_error(all_status, size);
        FUZZ_CHECK(all_status.error().scanline >= 0 && all_status.error().scanline < rows);
        FUZZ_CHECK(other_status.error().scanline == all_status.error().scanline);
        FUZZ_CHECK(other_status.error().offset == all_status.error().offset);
        return 0;
    }
    FUZZ_CHECK(std::memcmp(all.data(), backwards.data(), all.size() * sizeof(float)) == 0);
    FUZZ_CHECK(std::memcmp(all.data(), other.data(), all.size() * sizeof(float)) == 0);
    std::vector<double> wide(all.size());
    FUZZ_CHECK(one->read_rows(0, rows, wide.data()).ok());
    for (size_t i = 0; i < all.size(); ++i)
        FUZZ_CHECK(wide[i] == double(all[i]) || (all[i] != all[i] && wide[i] != wide[i]));
    return 0;
}
