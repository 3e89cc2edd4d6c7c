// SPDX-License-Identifier: Apache-2.0
// Damaged and hostile octrees: every one must give a clear error naming the file and the byte
// offset, never a crash, a hang or an allocation the file's bytes do not pay for.
#include <cstring>

#include "octree_test_util.hpp"

namespace radiance {
namespace {

using test::Bytes;
using test::corpus_bytes;
using test::read_bytes;

// A failure with the file name and an offset; returns the offset.
int64_t expect_located_error(const Status& status, const std::string& contains = "") {
    EXPECT_FALSE(status.ok());
    if (status.ok()) return -1;
    EXPECT_EQ(status.error().source, "test.oct") << status.describe();
    EXPECT_GE(status.error().offset, 0) << status.describe();
    if (!contains.empty()) {
        EXPECT_NE(status.error().message.find(contains), std::string::npos) << status.describe();
    }
    return status.error().offset;
}

TEST(OctreeHostile, CorpusEdgeFiles) {
    struct Case {
        const char* file;
        const char* message;
    };
    const Case cases[] = {{"edge/trunc.oct", "truncated octree"},
                          // magic 288 means object size 5: accepted, then the parse fails
                          {"edge/badmagic.oct", ""},
                          {"edge/badmagic2.oct", "incompatible octree format"},
                          {"edge/damaged.oct", "damaged octree"},
                          {"edge/notoct.oct", "not an octree"}};
    for (const Case& c : cases) {
        const auto bytes = corpus_bytes(c.file);
        REQUIRE_CORPUS(bytes, c.file);
        Octree oct;
        expect_located_error(read_bytes(bytes, &oct), c.message);
    }
    // damaged.oct has node byte 03 where the root should be, right after the count.
    const auto damaged = corpus_bytes("edge/damaged.oct");
    Octree oct;
    EXPECT_EQ(read_bytes(damaged, &oct).error().offset, 0x60);
}

TEST(OctreeHostile, OtherFormatsAreNamed) {
    const std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
    Octree oct;
    const Status s = read_bytes(png, &oct);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::BadFormat);
    EXPECT_EQ(s.describe(), "test.oct: byte 0: not a Radiance octree (it looks like a PNG image)");
}

TEST(OctreeHostile, DepthBombIsRefusedWithoutRecursion) {
    Bytes b;
    b.preamble(4, {"x.rad"}).be(1, 4);
    b.data.insert(b.data.end(), 1 << 20, 2);
    Octree oct;
    const int64_t at = expect_located_error(read_bytes(b.data, &oct), "deeper than 128");
    EXPECT_GT(at, 0);
}

TEST(OctreeHostile, EndOfDataInsideTheTree) {
    Bytes b;
    b.preamble(4, {"x.rad"}).be(1, 4).raw({2, 2, 0, 0});
    Octree oct;
    expect_located_error(read_bytes(b.data, &oct), "truncated octree");
}

TEST(OctreeHostile, HugeSetCountNeedsItsBytes) {
    Bytes b;
    b.preamble(4, {"x.rad"}).be(0x7fffffff, 4).raw({1}).be(0x7ffffff0, 4).be(0, 4);
    Octree oct;
    expect_located_error(read_bytes(b.data, &oct), "truncated");
}

TEST(OctreeHostile, HugeObjectCountNeedsItsRecords) {
    Bytes b;
    b.preamble(8, {}).be(int64_t(1) << 60, 8).raw({0});
    Octree oct;
    expect_located_error(read_bytes(b.data, &oct), "truncated");
}

TEST(OctreeHostile, BadSets) {
    struct Case {
        std::vector<int64_t> set;
        const char* message;
    };
    const Case cases[] = {{{3, 2}, "ascending"},
                          {{1, 1}, "ascending"},
                          {{5}, "outside the octree's 4 objects"},
                          {{-1}, "outside"}};
    for (const Case& c : cases) {
        Bytes b;
        b.preamble(4, {"x.rad"}).be(4, 4).raw({1}).be(int64_t(c.set.size()), 4);
        const size_t member_at = b.data.size();
        for (int64_t m : c.set) b.be(m, 4);
        Octree oct;
        const int64_t at = expect_located_error(read_bytes(b.data, &oct), c.message);
        EXPECT_GE(at, int64_t(member_at));
    }
    Bytes negative;
    negative.preamble(4, {"x.rad"}).be(4, 4).raw({1}).be(-1, 4);
    Octree oct;
    expect_located_error(read_bytes(negative.data, &oct), "bad set size");
}

TEST(OctreeHostile, FrozenRecordProblems) {
    auto frozen = [](std::initializer_list<int> record) {
        Bytes b;
        b.preamble(4, {}).be(1, 4).raw({0}).str("polygon").str("plastic").str("");
        b.raw(record);
        return b.data;
    };
    Octree oct;
    // Type 5 is beyond the two-name table.
    expect_located_error(
        read_bytes(frozen({5, 0xff, 0xff, 0xff, 0xff, 'x', 0, 0, 0, 0, 0, 0xff}), &oct),
        "unknown type");
    // A modifier that is not an earlier object.
    expect_located_error(read_bytes(frozen({1, 0, 0, 0, 0, 'x', 0, 0, 0, 0, 0, 0xff}), &oct),
                         "not an earlier object");
    // A negative argument count.
    expect_located_error(read_bytes(frozen({1, 0xff, 0xff, 0xff, 0xff, 'x', 0, 0xff, 0xff}), &oct),
                         "negative");
    // Fewer records than objects.
    expect_located_error(read_bytes(frozen({0xff}), &oct), "ends after 0 objects");
    // A well-formed one for contrast.
    EXPECT_TRUE(
        read_bytes(frozen({1, 0xff, 0xff, 0xff, 0xff, 'x', 0, 0, 0, 0, 0, 0xff}), &oct).ok());
}

TEST(OctreeHostile, OverlongStringIsRefused) {
    Bytes b;
    b.text("#?RADIANCE\nFORMAT=Radiance_octree\n\n").be(287, 2);
    b.data.insert(b.data.end(), 1 << 17, '1');
    Octree oct;
    expect_located_error(read_bytes(b.data, &oct), "longer than");
}

TEST(OctreeHostile, EveryTruncationOfAFrozenOctree) {
    const auto bytes = corpus_bytes("scene_frozen.oct");
    REQUIRE_CORPUS(bytes, "scene_frozen.oct");
    for (size_t length = 0; length < bytes.size(); ++length) {
        const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(length));
        Octree oct;
        const Status status = read_bytes(cut, &oct);
        if (length == bytes.size() - 1) {
            // Only the terminator is missing, which Radiance takes for the end of the data.
            EXPECT_TRUE(status.ok()) << status.describe();
            continue;
        }
        ASSERT_FALSE(status.ok()) << "length " << length;
        EXPECT_EQ(status.error().source, "test.oct");
        if (length > 0) {
            EXPECT_GE(status.error().offset, 0) << status.describe();
        }
    }
}

TEST(OctreeHostile, EverySingleByteMutationIsHandled) {
    for (const char* name : {"scene_frozen.oct", "tree_frozen.oct", "tree.oct"}) {
        const auto bytes = corpus_bytes(name);
        REQUIRE_CORPUS(bytes, name);
        for (size_t at = 0; at < bytes.size(); ++at) {
            for (int value : {0x00, 0x01, 0x02, 0x7f, 0x80, 0xff, bytes[at] ^ 0x10}) {
                std::vector<uint8_t> mutated = bytes;
                mutated[at] = static_cast<uint8_t>(value);
                Octree oct;
                const Status status = read_bytes(mutated, &oct, kOctreeAll & ~kOctreeScene);
                if (!status.ok()) {
                    EXPECT_EQ(status.error().source, "test.oct") << status.describe();
                    EXPECT_FALSE(status.error().message.empty());
                }
                Octree frozen;
                if (std::strstr(name, "frozen")) {
                    const Status s2 = read_bytes(mutated, &frozen);
                    // A mutation can turn the empty file list into a scene file name, which
                    // is then looked for (and reported by its own name).
                    if (!s2.ok() && s2.error().source != "test.oct") {
                        EXPECT_NE(s2.error().message.find("cannot open scene file"),
                                  std::string::npos)
                            << s2.describe();
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace radiance
