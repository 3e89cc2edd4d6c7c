// SPDX-License-Identifier: Apache-2.0
// Fuzz the 4-byte-pixel scanline decoder (flat, old RLE, new RLE). The first two bytes give the
// scanline length (so lengths both matching and not matching an RLE marker occur); the rest is the
// record. Properties: never crash or read out of bounds; decoding over memory and over a windowed
// source agree (status, bytes, end offset); skipping finds the same end; a decoded scanline
// re-encoded as new RLE decodes to the same bytes.
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/scanline_codec.hpp"

using namespace radiance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) return 0;
    const int length = data[0] << 8 | data[1];
    data += 2;
    size -= 2;
    auto memory = memory_source(data, size, "fuzz");
    auto windowed = fuzz::windowed_source(data, size, "fuzz");

    std::vector<uint8_t> a(static_cast<size_t>(length) * 4, 0xAA), b(a.size(), 0x55);
    ByteCursor ca(*memory, 0), cb(*windowed, 0, 4096), cs(*memory, 0);
    ScanlineEncoding ea = ScanlineEncoding::Flat, eb = ScanlineEncoding::Flat;
    const Status sa = decode_scanline4(ca, length, a.data(), &ea);
    const Status sb = decode_scanline4(cb, length, b.data(), &eb);
    const Status ss = skip_scanline4(cs, length);
    FUZZ_CHECK(sa.ok() == sb.ok() && sa.ok() == ss.ok());
    if (!sa.ok()) {
        FUZZ_CHECK(sa.error().kind == sb.error().kind && sa.error().kind == ss.error().kind);
        FUZZ_CHECK(sa.error().offset == sb.error().offset);
        FUZZ_CHECK(sa.error().offset >= 0 && sa.error().offset <= static_cast<int64_t>(size));
        return 0;
    }
    FUZZ_CHECK(ea == eb);
    FUZZ_CHECK(a == b);
    FUZZ_CHECK(ca.offset() == cb.offset() && ca.offset() == cs.offset());
    FUZZ_CHECK(ca.offset() <= static_cast<int64_t>(size));

    if (length >= 1 && length <= kMaxRleLength) {
        std::vector<uint8_t> encoded;
        encode_scanline4(a.data(), length, 1, &encoded);
        auto again = memory_source(encoded.data(), encoded.size(), "re-encoded");
        ByteCursor cr(*again, 0);
        std::vector<uint8_t> c(a.size());
        ScanlineEncoding er = ScanlineEncoding::Flat;
        FUZZ_CHECK(decode_scanline4(cr, length, c.data(), &er).ok());
        FUZZ_CHECK(er == ScanlineEncoding::NewRle);
        FUZZ_CHECK(c == a);
        FUZZ_CHECK(cr.offset() == static_cast<int64_t>(encoded.size()));
    }
    return 0;
}
