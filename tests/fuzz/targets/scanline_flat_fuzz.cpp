// SPDX-License-Identifier: Apache-2.0
// Fuzz the flat (spectral) scanline decoder with a fuzzed length and pixel size. Byte 0 gives the
// pixel size (1..32 bytes), bytes 1-2 the length. Properties: never crash; success exactly when the
// data holds length x pixel-size bytes, which come out unchanged; memory and windowed sources
// agree.
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/scanline_codec.hpp"

using namespace radiance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 3) return 0;
    const int bytes_per_pixel = 1 + (data[0] & 31);
    const int length = data[1] << 8 | data[2];
    data += 3;
    size -= 3;
    const size_t wanted = static_cast<size_t>(length) * bytes_per_pixel;
    auto memory = memory_source(data, size, "fuzz");
    auto windowed = fuzz::windowed_source(data, size, "fuzz");
    std::vector<uint8_t> a(wanted), b(wanted);
    ByteCursor ca(*memory, 0), cb(*windowed, 0, 4096);
    const Status sa = decode_scanline_flat(ca, length, bytes_per_pixel, a.data());
    const Status sb = decode_scanline_flat(cb, length, bytes_per_pixel, b.data());
    FUZZ_CHECK(sa.ok() == (wanted <= size));
    FUZZ_CHECK(sb.ok() == sa.ok());
    if (!sa.ok()) {
        FUZZ_CHECK(sa.error().kind == ErrorKind::Truncated &&
                   sb.error().kind == ErrorKind::Truncated);
        FUZZ_CHECK(sa.error().offset >= 0 && sa.error().offset <= static_cast<int64_t>(size));
        return 0;
    }
    FUZZ_CHECK(wanted == 0 || std::memcmp(a.data(), data, wanted) == 0);
    FUZZ_CHECK(a == b);
    FUZZ_CHECK(ca.offset() == static_cast<int64_t>(wanted) && cb.offset() == ca.offset());
    return 0;
}
