// SPDX-License-Identifier: Apache-2.0
// Fuzz the information header parser. Properties: never crash; a failure names the source; a
// success ends inside the input, and the header it gives survives serialize() and a second parse
// with the same lines, FORMAT and derived products.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_check.hpp"
#include "radiance/info_header.hpp"

using namespace radiance;

namespace {

bool same_number(double a, double b) { return a == b || (a != a && b != b); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    HeaderLimits limits;
    limits.max_bytes = 1 << 16;
    auto source = memory_source(data, size, "fuzz.hdr");
    InfoHeader header;
    int64_t end = -1;
    Status s = read_info_header(*source, 0, &header, &end, limits);
    if (!s.ok()) {
        FUZZ_CHECK(s.error().source == "fuzz.hdr");
        FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
        FUZZ_CHECK(!s.describe().empty());
        return 0;
    }
    FUZZ_CHECK(end > 0 && end <= static_cast<int64_t>(size));
    FUZZ_CHECK(data[end - 1] == '\n');

    const std::string text = header.serialize();
    auto again_source = memory_source(text.data(), text.size(), "serialized");
    InfoHeader again;
    int64_t again_end = -1;
    HeaderLimits roomy;  // the serialized text may be a little longer than the input
    Status s2 = read_info_header(*again_source, 0, &again, &again_end, roomy);
    FUZZ_CHECK(s2.ok());
    FUZZ_CHECK(again_end == static_cast<int64_t>(text.size()));
    FUZZ_CHECK(again.lines() == header.lines());
    FUZZ_CHECK(again.has_format() == header.has_format());
    FUZZ_CHECK(again.format() == header.format());
    FUZZ_CHECK(same_number(again.exposure(), header.exposure()));
    FUZZ_CHECK(same_number(again.pixaspect(), header.pixaspect()));
    for (int c = 0; c < 3; ++c)
        FUZZ_CHECK(same_number(again.colorcorr()[c], header.colorcorr()[c]));
    (void)header.history();
    return 0;
}
