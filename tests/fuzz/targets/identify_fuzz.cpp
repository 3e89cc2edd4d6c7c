// SPDX-License-Identifier: Apache-2.0
// Fuzz file identification. Properties: never crash; every input gets an identity with a
// description; only Radiance's kinds carry a FORMAT; and identification never contradicts the
// picture reader where it looks at the same bytes (a header without "#?" must end within the first
// kIdentifyBytes): bytes the reader opens are never called another format's, an octree or another
// Radiance kind, and bytes called another format's make it fail saying so.
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_check.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/picture_reader.hpp"

using namespace radiance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    auto source = memory_source(data, size, "fuzz.bin");
    FileIdentity identity;
    FUZZ_CHECK(identify(*source, &identity).ok());
    FUZZ_CHECK(!identity.description().empty());
    FUZZ_CHECK(identity.is_radiance() || identity.format.empty());
    FUZZ_CHECK((identity.kind == FileKind::Empty) == (size == 0));

    ReaderOptions options;
    options.header_limits.max_bytes = 1 << 16;
    std::unique_ptr<PictureReader> reader;
    const Status opened = PictureReader::open(std::move(source), options, &reader);
    const bool other_kind =
        identity.kind == FileKind::Octree || identity.kind == FileKind::RadianceOther ||
        (!identity.is_radiance() && identity.kind != FileKind::Text &&
         identity.kind != FileKind::Unknown && identity.kind != FileKind::Empty);
    if (opened.ok()) {
        if (reader->data_offset() <= static_cast<int64_t>(kIdentifyBytes)) FUZZ_CHECK(!other_kind);
    } else if (!identity.is_radiance() && other_kind && size <= kIdentifyBytes) {
        FUZZ_CHECK(opened.error().kind == ErrorKind::BadFormat);
        FUZZ_CHECK(opened.describe().find(identity.description()) != std::string::npos);
    }
    return 0;
}
