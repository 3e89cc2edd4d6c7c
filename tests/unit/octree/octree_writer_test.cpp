// SPDX-License-Identifier: Apache-2.0
// Writing: copies of oconv's octrees must come out byte for byte, freezing a normal octree must
// give what oconv -f gave, and pruning must keep exactly what the geometry needs.
#include <algorithm>

#include "octree_test_util.hpp"
#include "radiance/octree_writer.hpp"

namespace radiance {
namespace {

using test::corpus_bytes;
using test::read_bytes;

std::vector<uint8_t> write(const Octree& oct, const OctreeWriteOptions& options = {}) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.oct");
    const Status status = write_octree(oct, *sink, options);
    EXPECT_TRUE(status.ok()) << status.describe();
    return bytes;
}

// The bytes after the information header (from the magic number on).
std::vector<uint8_t> body(const std::vector<uint8_t>& bytes) {
    const uint8_t end[] = {'\n', '\n'};
    auto at = std::search(bytes.begin(), bytes.end(), end, end + 2);
    return at == bytes.end() ? bytes : std::vector<uint8_t>(at + 2, bytes.end());
}

TEST(OctreeWrite, NormalCopiesAreByteIdentical) {
    for (const char* name : {"scene.oct", "tree.oct", "incremental.oct", "spec.oct", "empty.oct"}) {
        const auto bytes = corpus_bytes(name);
        REQUIRE_CORPUS(bytes, name);
        Octree oct;
        ASSERT_TRUE(read_bytes(bytes, &oct, kOctreeAll & ~kOctreeScene).ok()) << name;
        OctreeWriteOptions options;
        options.store = kOctreeAll & ~kOctreeScene;
        EXPECT_EQ(write(oct, options), bytes) << name;
    }
}

TEST(OctreeWrite, FrozenCopiesAreByteIdentical) {
    for (const char* name : {"scene_frozen.oct", "tree_frozen.oct", "stdin_frozen.oct"}) {
        const auto bytes = corpus_bytes(name);
        REQUIRE_CORPUS(bytes, name);
        Octree oct;
        ASSERT_TRUE(read_bytes(bytes, &oct).ok()) << name;
        OctreeWriteOptions options;
        options.store = kOctreeFrozenStore;
        EXPECT_EQ(write(oct, options), bytes) << name;
    }
}

TEST(OctreeWrite, FreezingANormalOctreeMatchesOconvF) {
    const std::pair<const char*, const char*> pairs[] = {{"scene.oct", "scene_frozen.oct"},
                                                         {"tree.oct", "tree_frozen.oct"}};
    for (const auto& [normal, frozen] : pairs) {
        const auto normal_bytes = corpus_bytes(normal);
        const auto frozen_bytes = corpus_bytes(frozen);
        REQUIRE_CORPUS(normal_bytes, normal);
        auto source = memory_source(normal_bytes.data(), normal_bytes.size(), normal);
        OctreeReadOptions read_options;
        read_options.scene_text.base_directory = test::shared_path("corpus/radiance-tools");
        Octree oct;
        const Status status = read_octree(*source, read_options, &oct);
        ASSERT_TRUE(status.ok()) << status.describe();
        OctreeWriteOptions options;
        options.store = kOctreeFrozenStore;
        EXPECT_EQ(body(write(oct, options)), body(frozen_bytes)) << normal;
    }
}

TEST(OctreeWrite, OtherObjectSizesReadBackTheSame) {
    const auto bytes = corpus_bytes("tree_frozen.oct");
    REQUIRE_CORPUS(bytes, "tree_frozen.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct).ok());
    for (int size : {2, 8}) {
        OctreeWriteOptions options;
        options.store = kOctreeFrozenStore;
        options.object_size = size;
        const auto written = write(oct, options);
        EXPECT_EQ(body(written)[1], (283 + size) & 0xff);  // the magic's low byte
        Octree again;
        ASSERT_TRUE(read_bytes(written, &again).ok());
        EXPECT_EQ(again.object_size, size);
        EXPECT_EQ(again.sets.members, oct.sets.members);
        EXPECT_EQ(again.scene.objects.size(), oct.scene.objects.size());
        options.object_size = 4;
        EXPECT_EQ(write(again, options), bytes);
    }
    // An index that does not fit is an error, not a silent truncation.
    OctreeWriteOptions tiny;
    tiny.object_size = 1;
    oct.object_count = 300;
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "out.oct");
    tiny.store = kOctreeAll & ~kOctreeScene;
    EXPECT_FALSE(write_octree(oct, *sink, tiny).ok());
}

TEST(OctreeWrite, RefusesPartsThatWereNotLoaded) {
    const auto bytes = corpus_bytes("scene_frozen.oct");
    REQUIRE_CORPUS(bytes, "scene_frozen.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct, kOctreeBounds | kOctreeScene).ok());
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "out.oct");
    OctreeWriteOptions options;
    options.store = kOctreeFrozenStore;
    EXPECT_FALSE(write_octree(oct, *sink, options).ok());
}

// A scene by hand: 0 unused, 1 red, 2 alias of red, 3 pattern only named by 4, 4 mixfunc, 5 lonely,
// then geometry 6 (modifier 2) and 7 (modifier 4).
Octree prunable() {
    Octree oct;
    auto add = [&](ObjectType type, ObjectIndex modifier, const char* name,
                   std::vector<std::string> sargs = {}) {
        SceneObject o;
        o.type = type;
        o.modifier = modifier;
        o.name = name;
        o.string_args = std::move(sargs);
        oct.scene.objects.push_back(o);
    };
    add(ObjectType::Plastic, kVoidObject, "unused");
    add(ObjectType::Plastic, kVoidObject, "red");
    add(ObjectType::Alias, 1, "red2", {"red"});
    add(ObjectType::Plastic, kVoidObject, "blue");
    add(ObjectType::Mixfunc, kVoidObject, "mix", {"red", "blue", "f", "x.cal"});
    add(ObjectType::Metal, 0, "lonely");
    add(ObjectType::Sphere, 2, "ball");
    add(ObjectType::Polygon, 4, "floor");
    oct.object_count = 8;
    oct.has_scene = oct.has_tree = true;
    oct.nodes.assign(1, OctreeNode::leaf(0));
    oct.sets.members = {6, 7};
    oct.sets.start = {0, 2};
    return oct;
}

TEST(OctreePrune, DropsWhatNothingNeedsAndRenumbers) {
    Octree oct = prunable();
    PruneResult result;
    ASSERT_TRUE(prune_octree(&oct, &result).ok());
    EXPECT_EQ(result.removed, 2);  // "unused" and "lonely"
    std::vector<std::string> names;
    for (const auto& o : oct.scene.objects) names.push_back(o.name);
    EXPECT_EQ(names, (std::vector<std::string>{"red", "red2", "blue", "mix", "ball", "floor"}));
    EXPECT_EQ(oct.scene.objects[1].modifier, 0);  // red2 -> red
    EXPECT_EQ(oct.scene.objects[4].modifier, 1);  // ball -> red2
    EXPECT_EQ(oct.scene.objects[5].modifier, 3);  // floor -> mix
    EXPECT_EQ(set_members(oct, 0), (std::vector<ObjectIndex>{4, 5}));
    EXPECT_EQ(oct.object_count, 6);
}

TEST(OctreePrune, NeedsSceneAndTree) {
    Octree oct = prunable();
    oct.has_tree = false;
    PruneResult result;
    EXPECT_FALSE(prune_octree(&oct, &result).ok());
}

}  // namespace
}  // namespace radiance
