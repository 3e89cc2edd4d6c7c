// SPDX-License-Identifier: Apache-2.0
// Identifier maps: indices of each width, the name table as Radiance counts it (missing, extra
// and long names), and the writer's layout.
#include <gtest/gtest.h>

#include "layer_test_util.hpp"
#include "radiance/identifier_map.hpp"

namespace radiance {
namespace {

using test::be;
using test::source_of;
using test::text_of;

std::string id_file(int bytes, const std::vector<uint32_t>& indices, const std::string& table,
                    const std::string& lines = "") {
    std::string out = "#?RADIANCE\n" + lines + "FORMAT=" + identifier_map_format(bytes) +
                      "\n\n-Y 1 +X " + std::to_string(indices.size()) + "\n";
    for (uint32_t i : indices) out += be(i, bytes);
    return out + table;
}

TEST(IdentifierMap, FormatNames) {
    EXPECT_EQ(identifier_map_format(1), "8-bit_indexed_name");
    EXPECT_EQ(identifier_map_format(2), "16-bit_indexed_name");
    EXPECT_EQ(identifier_map_format(3), "24-bit_indexed_name");
}

TEST(IdentifierMapReader, EachIndexWidth) {
    const std::string table = std::string("floor\0wall 1\0*\0", 15);
    for (int bytes = 1; bytes <= 3; ++bytes) {
        const uint32_t big = bytes == 1 ? 200u : bytes == 2 ? 60000u : 16000000u;
        std::unique_ptr<IdentifierMapReader> r;
        ASSERT_TRUE(
            IdentifierMapReader::open(source_of(id_file(bytes, {0, 2, 1, big}, table)), {}, &r)
                .ok());
        EXPECT_EQ(r->index_bytes(), bytes);
        EXPECT_EQ(r->identifiers(), (std::vector<std::string>{"floor", "wall 1", "*"}));
        uint32_t got[4];
        ASSERT_TRUE(r->read_indices(0, 1, got).ok());
        EXPECT_EQ(got[1], 2u);
        EXPECT_EQ(got[3], big) << "unsigned, not sign-extended";
        EXPECT_TRUE(r->header().warnings().empty());
    }
}

TEST(IdentifierMapReader, NamesAsRadianceCountsThem) {
    std::unique_ptr<IdentifierMapReader> r;
    // Text after the last NUL names nothing; it is reported.
    ASSERT_TRUE(
        IdentifierMapReader::open(source_of(id_file(1, {0}, std::string("a\0tail", 6))), {}, &r)
            .ok());
    EXPECT_EQ(r->identifiers(), (std::vector<std::string>{"a"}));
    ASSERT_EQ(r->header().warnings().size(), 1u);
    // Indices past the table read as they are; more names than indices are kept.
    ASSERT_TRUE(
        IdentifierMapReader::open(source_of(id_file(1, {5}, std::string("a\0b\0c\0", 6))), {}, &r)
            .ok());
    uint32_t i;
    ASSERT_TRUE(r->read_indices(0, 1, &i).ok());
    EXPECT_EQ(i, 5u);
    EXPECT_EQ(r->identifiers().size(), 3u);
    // Empty names count too, and a long one is one name.
    const std::string long_name(100000, 'n');
    ASSERT_TRUE(IdentifierMapReader::open(
                    source_of(id_file(2, {0, 1}, std::string("\0", 1) + long_name + '\0')), {}, &r)
                    .ok());
    EXPECT_EQ(r->identifiers(), (std::vector<std::string>{"", long_name}));
    EXPECT_EQ(r->table_offset(), int64_t(id_file(2, {0, 1}, "").size()));
}

TEST(IdentifierMapReader, Refusals) {
    struct Case {
        std::string file;
        ErrorKind kind;
    };
    for (const Case& c : {
             // Radiance needs at least two bytes of table.
             Case{id_file(1, {0}, std::string("\0", 1)), ErrorKind::Truncated},
             Case{id_file(1, {0, 0}, ""), ErrorKind::Truncated},
             Case{"#?RADIANCE\nFORMAT=12-bit_indexed_name\n\n-Y 1 +X 1\n\0a\0",
                  ErrorKind::BadFormat},
             Case{"#?RADIANCE\n\n-Y 1 +X 1\n\1a\0", ErrorKind::BadFormat},
             Case{"#?RADIANCE\nFORMAT=8-bit_indexed_name\n\nNROWS\n", ErrorKind::BadResolution},
         }) {
        std::unique_ptr<IdentifierMapReader> r;
        Status s = IdentifierMapReader::open(source_of(c.file, "bad.idx"), {}, &r);
        ASSERT_FALSE(s.ok()) << c.file;
        EXPECT_EQ(s.error().kind, c.kind) << s.describe();
        EXPECT_EQ(s.error().source, "bad.idx");
    }
    // An oversized table is refused by the limits.
    LayerReaderOptions small;
    small.limits.max_scanline_bytes = 100;
    std::unique_ptr<IdentifierMapReader> r;
    EXPECT_EQ(IdentifierMapReader::open(source_of(id_file(1, {0}, std::string(200, 'x') + '\0')),
                                        small, &r)
                  .error()
                  .kind,
              ErrorKind::TooLarge);
}

TEST(IdentifierTable, FirstSeenOrder) {
    IdentifierTable t;
    EXPECT_EQ(t.index_of("floor"), 0u);
    EXPECT_EQ(t.index_of("wall"), 1u);
    EXPECT_EQ(t.index_of("floor"), 0u);
    EXPECT_EQ(t.index_of(""), 2u);
    EXPECT_EQ(t.names(), (std::vector<std::string>{"floor", "wall", ""}));
}

TEST(IdentifierMapWriter, WritesWhatRcodeIdentWrites) {
    InfoHeader h;
    h.add_line("rtrace -os");
    h.add_line("NCOMP=1");  // passed on: rcode_ident only drops FORMAT
    h.set_format("ascii");
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.idx");
    std::unique_ptr<IdentifierMapWriter> w;
    ASSERT_TRUE(
        IdentifierMapWriter::open(sink.get(), h, 2, Resolution{kStandardOrientation, 3, 1}, {}, &w)
            .ok());
    const uint32_t indices[3] = {0, 1, 0};
    ASSERT_TRUE(w->write_indices(1, indices).ok());
    ASSERT_TRUE(w->finish({"sky", "floor"}).ok());
    EXPECT_EQ(text_of(bytes),
              "#?RADIANCE\nrtrace -os\nNCOMP=1\nFORMAT=16-bit_indexed_name\n\n"
              "-Y        1 +X        3\n" +
                  be(0, 2) + be(1, 2) + be(0, 2) + std::string("sky\0floor\0", 10));
}

TEST(IdentifierMapWriter, Refusals) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.idx");
    std::unique_ptr<IdentifierMapWriter> w;
    const Resolution res{kStandardOrientation, 2, 1};
    EXPECT_FALSE(IdentifierMapWriter::open(sink.get(), InfoHeader(), 4, res, {}, &w).ok());
    ASSERT_TRUE(IdentifierMapWriter::open(sink.get(), InfoHeader(), 1, res, {}, &w).ok());
    const uint32_t too_big[2] = {0, 256};
    EXPECT_EQ(w->write_indices(1, too_big).error().kind, ErrorKind::InvalidArgument);
    ASSERT_TRUE(IdentifierMapWriter::open(sink.get(), InfoHeader(), 1, res, {}, &w).ok());
    const uint32_t two[2] = {0, 1};
    ASSERT_TRUE(w->write_indices(1, two).ok());
    EXPECT_EQ(w->finish({"only"}).error().kind, ErrorKind::InvalidArgument);  // index 1 unnamed
    ASSERT_TRUE(IdentifierMapWriter::open(sink.get(), InfoHeader(), 1, res, {}, &w).ok());
    ASSERT_TRUE(w->write_indices(1, two).ok());
    EXPECT_FALSE(w->finish({"a", std::string("b\0c", 3)}).ok());
}

}  // namespace
}  // namespace radiance
