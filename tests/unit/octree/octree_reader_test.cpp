// SPDX-License-Identifier: Apache-2.0
// Reading the octrees oconv 6.0a wrote (shared corpus), with expectations from the annotated
// dumps in the format spec (B.9) and the scenes' text; and what each load flag reads.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "octree_test_util.hpp"

namespace radiance {
namespace {

using test::corpus_bytes;
using test::read_bytes;

TEST(OctreeRead, NormalOctreeWithLeafRoot) {
    const auto bytes = corpus_bytes("scene.oct");
    REQUIRE_CORPUS(bytes, "scene.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct, kOctreeAll & ~kOctreeScene).ok());
    EXPECT_EQ(oct.object_size, 4);
    EXPECT_EQ(oct.cube_text,
              (std::array<std::string, 4>{"-2.00001", "-2.00001", "-1.00001", "4.00002"}));
    EXPECT_EQ(oct.cube.origin[2], -1.00001);
    EXPECT_EQ(oct.cube.size, 4.00002);
    EXPECT_EQ(oct.files, std::vector<std::string>{"scene.rad"});
    EXPECT_FALSE(oct.frozen());
    EXPECT_EQ(oct.object_count, 4);
    ASSERT_TRUE(oct.has_tree);
    ASSERT_EQ(oct.nodes.size(), 1u);
    EXPECT_EQ(oct.nodes[0].kind(), OctreeNodeKind::Leaf);
    EXPECT_EQ(set_members(oct, 0), (std::vector<ObjectIndex>{2, 3}));
    EXPECT_EQ(oct.stats.leaves, 1u);
    EXPECT_EQ(oct.stats.depth, 0);
    EXPECT_EQ(oct.header.lines(), std::vector<std::string>{"oconv scene.rad"});
}

TEST(OctreeRead, TreeNodesAndChildOrder) {
    const auto bytes = corpus_bytes("tree.oct");
    REQUIRE_CORPUS(bytes, "tree.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct, kOctreeAll & ~kOctreeScene).ok());
    EXPECT_EQ(oct.cube_text[0], "-1e-05");
    EXPECT_EQ(oct.object_count, 5);
    ASSERT_EQ(oct.nodes.size(), 9u);
    EXPECT_EQ(oct.nodes[0].kind(), OctreeNodeKind::Tree);
    EXPECT_EQ(set_members(oct, oct.nodes[0].first_child() + 0), std::vector<ObjectIndex>{1});
    EXPECT_EQ(set_members(oct, oct.nodes[0].first_child() + 1), std::vector<ObjectIndex>{4});
    for (int k = 2; k < 7; ++k)
        EXPECT_EQ(oct.nodes[oct.nodes[0].first_child() + k].kind(), OctreeNodeKind::Empty) << k;
    EXPECT_EQ(set_members(oct, oct.nodes[0].first_child() + 7), std::vector<ObjectIndex>{2});
    EXPECT_EQ(oct.stats.tree_nodes, 1u);
    EXPECT_EQ(oct.stats.leaves, 3u);
    EXPECT_EQ(oct.stats.empty_nodes, 5u);
    EXPECT_EQ(oct.stats.depth, 1);
    EXPECT_EQ(oct.stats.set_sizes, (std::map<uint64_t, uint64_t>{{1, 3}}));
}

TEST(OctreeRead, FrozenSceneRecords) {
    const auto bytes = corpus_bytes("scene_frozen.oct");
    REQUIRE_CORPUS(bytes, "scene_frozen.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct).ok());
    EXPECT_TRUE(oct.frozen());
    ASSERT_TRUE(oct.has_scene);
    const auto& objects = oct.scene.objects;
    ASSERT_EQ(objects.size(), 4u);
    EXPECT_EQ(objects[0].type, ObjectType::Plastic);
    EXPECT_EQ(objects[0].modifier, kVoidObject);
    EXPECT_EQ(objects[0].name, "red");
    ASSERT_EQ(objects[0].real_args.size(), 5u);
    EXPECT_NEAR(objects[0].real_args[0], 0.7, 1e-9);
    EXPECT_NEAR(objects[0].real_args[1], 0.1, 1e-9);
    EXPECT_EQ(objects[0].real_args[3], 0.0);
    EXPECT_EQ(objects[1].type, ObjectType::Light);
    EXPECT_NEAR(objects[1].real_args[2], 100, 1e-7);
    EXPECT_EQ(objects[2].type, ObjectType::Sphere);
    EXPECT_EQ(objects[2].modifier, 0);
    EXPECT_EQ(objects[2].name, "ball");
    EXPECT_NEAR(objects[2].real_args[3], 1, 1e-9);
    EXPECT_EQ(objects[3].type, ObjectType::Polygon);
    EXPECT_EQ(objects[3].modifier, 1);
    ASSERT_EQ(objects[3].real_args.size(), 12u);
    EXPECT_NEAR(objects[3].real_args[0], -1, 1e-9);
    EXPECT_NEAR(objects[3].real_args[2], 3, 1e-9);
}

TEST(OctreeRead, FrozenAliasRecord) {
    const auto bytes = corpus_bytes("tree_frozen.oct");
    REQUIRE_CORPUS(bytes, "tree_frozen.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct).ok());
    ASSERT_EQ(oct.scene.objects.size(), 5u);
    const SceneObject& alias = oct.scene.objects[3];
    EXPECT_EQ(alias.type, ObjectType::Alias);
    EXPECT_EQ(alias.modifier, 0);
    EXPECT_EQ(alias.name, "grey2");
    EXPECT_EQ(alias.string_args, std::vector<std::string>{"grey"});
    EXPECT_TRUE(alias.real_args.empty());
    EXPECT_EQ(oct.scene.objects[4].type, ObjectType::Ring);
    EXPECT_EQ(oct.scene.objects[4].modifier, 3);
}

TEST(OctreeRead, IncrementalHeaderAndFiles) {
    const auto bytes = corpus_bytes("incremental.oct");
    REQUIRE_CORPUS(bytes, "incremental.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct, kOctreeAll & ~kOctreeScene).ok());
    EXPECT_EQ(oct.header.lines(),
              (std::vector<std::string>{"oconv scene.rad", "oconv -i scene.oct extra.rad"}));
    EXPECT_EQ(oct.files, (std::vector<std::string>{"scene.rad", "extra.rad"}));
    EXPECT_EQ(oct.object_count, 5);
    EXPECT_EQ(set_members(oct, 0), (std::vector<ObjectIndex>{2, 3, 4}));
}

TEST(OctreeRead, EmptySceneEndsWhereTheTypeTableWouldStart) {
    const auto bytes = corpus_bytes("empty.oct");
    REQUIRE_CORPUS(bytes, "empty.oct");
    Octree oct;
    ASSERT_TRUE(read_bytes(bytes, &oct).ok());
    EXPECT_TRUE(oct.frozen());
    EXPECT_EQ(oct.object_count, 0);
    EXPECT_EQ(oct.cube_text, (std::array<std::string, 4>{"0", "0", "0", "0"}));
    ASSERT_EQ(oct.nodes.size(), 1u);
    EXPECT_EQ(oct.nodes[0].kind(), OctreeNodeKind::Empty);
    EXPECT_TRUE(oct.has_scene);
    EXPECT_TRUE(oct.scene_data_absent);
    EXPECT_TRUE(oct.scene.objects.empty());
}

TEST(OctreeRead, SceneOfANormalOctreeComesFromItsFiles) {
    const auto bytes = corpus_bytes("incremental.oct");
    REQUIRE_CORPUS(bytes, "incremental.oct");
    auto source = memory_source(bytes.data(), bytes.size(), "incremental.oct");
    OctreeReadOptions options;
    options.scene_text.base_directory = test::shared_path("corpus/radiance-tools");
    Octree oct;
    ASSERT_TRUE(read_octree(*source, options, &oct).ok());
    ASSERT_EQ(oct.scene.objects.size(), 5u);
    EXPECT_EQ(oct.scene.objects[4].name, "extra");  // extra.rad's sphere, after scene.rad's four
    EXPECT_EQ(oct.scene.objects[4].modifier, 0);    // "red", from the first file
}

TEST(OctreeRead, StaleOctreeIsReported) {
    const auto bytes = corpus_bytes("scene.oct");
    const auto scene = corpus_bytes("scene.rad");
    REQUIRE_CORPUS(bytes, "scene.oct");
    const auto dir = std::filesystem::temp_directory_path() / "radiance_octree_stale_test";
    std::filesystem::create_directories(dir);
    {
        std::ofstream out(dir / "scene.rad", std::ios::binary);
        out.write(reinterpret_cast<const char*>(scene.data()), std::streamsize(scene.size()));
        out << "\nred sphere added\n0\n0\n4 1 1 1 .1\n";
    }
    auto source = memory_source(bytes.data(), bytes.size(), "scene.oct");
    OctreeReadOptions options;
    options.scene_text.base_directory = dir.string();
    Octree oct;
    const Status status = read_octree(*source, options, &oct);
    std::filesystem::remove_all(dir);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("octree stale?"), std::string::npos) << status.describe();
    EXPECT_EQ(status.error().source, "scene.oct");
}

TEST(OctreeRead, MissingFormatIsAccepted) {
    test::Bytes b;
    b.text("#?RADIANCE\noconv x\n\n")
        .be(287, 2)
        .str("0")
        .str("0")
        .str("0")
        .str("1")
        .str("")
        .be(0, 4)
        .raw({0});
    Octree oct;
    EXPECT_TRUE(read_bytes(b.data, &oct, kOctreeAll & ~kOctreeScene).ok());
}

TEST(OctreeRead, ObjectSizesOneToEight) {
    for (int size = 1; size <= 8; ++size) {
        test::Bytes b;
        b.preamble(size, {"x.rad"}).be(3, size).raw({2});
        b.raw({1}).be(2, size).be(0, size).be(2, size);  // child 0: {0, 2}
        for (int k = 1; k < 8; ++k) b.raw({0});
        Octree oct;
        const Status status = read_bytes(b.data, &oct, kOctreeAll & ~kOctreeScene);
        ASSERT_TRUE(status.ok()) << size << ": " << status.describe();
        EXPECT_EQ(oct.object_size, size);
        EXPECT_EQ(oct.object_count, 3);
        EXPECT_EQ(set_members(oct, oct.nodes[0].first_child()), (std::vector<ObjectIndex>{0, 2}));
    }
}

// ---- load flags ----

TEST(OctreeLoad, FlagsLeaveOutWhatIsNotAsked) {
    const auto bytes = corpus_bytes("scene_frozen.oct");
    REQUIRE_CORPUS(bytes, "scene_frozen.oct");
    Octree check;
    ASSERT_TRUE(read_bytes(bytes, &check, kOctreeCheck).ok());
    EXPECT_FALSE(check.has_tree);
    EXPECT_FALSE(check.has_scene);
    EXPECT_FALSE(check.has_stats);
    EXPECT_EQ(check.cube.size, 0.0);  // bounds not asked for
    EXPECT_TRUE(check.header.lines().empty());
    EXPECT_EQ(check.object_count, 4);

    Octree bounds;
    ASSERT_TRUE(read_bytes(bytes, &bounds, kOctreeBounds).ok());
    EXPECT_EQ(bounds.cube.size, 4.00002);

    // The scene of a frozen octree without its tree: the tree is scanned, not built.
    Octree scene;
    ASSERT_TRUE(read_bytes(bytes, &scene, kOctreeScene).ok());
    EXPECT_FALSE(scene.has_tree);
    EXPECT_TRUE(scene.nodes.empty());
    EXPECT_TRUE(scene.sets.members.empty());
    EXPECT_EQ(scene.scene.objects.size(), 4u);
}

// A synthetic octree of a few megabytes: a full tree of depth 6 with a set in every leaf.
std::vector<uint8_t> big_octree() {
    test::Bytes b;
    b.preamble(4, {"big.rad"}).be(1000, 4);
    // Pre-order: a node at depth < 6 is a tree, at 6 a leaf of 16 members.
    std::vector<int> pending{0};
    while (!pending.empty()) {
        const int depth = pending.back();
        pending.pop_back();
        if (depth < 6) {
            b.raw({2});
            for (int k = 0; k < 8; ++k) pending.push_back(depth + 1);
        } else {
            b.raw({1}).be(16, 4);
            for (int m = 0; m < 16; ++m) b.be(m * 7, 4);
        }
    }
    return b.data;
}

TEST(OctreeLoad, BoundsOfABigOctreeDoNotTouchTheTree) {
    const std::vector<uint8_t> bytes = big_octree();
    ASSERT_GT(bytes.size(), 10u << 20);
    std::atomic<int64_t> furthest{0};
    auto source = callback_source(
        [&](int64_t offset, void* dst, size_t n, size_t* got) {
            const int64_t size = static_cast<int64_t>(bytes.size());
            const size_t available =
                offset >= size ? 0 : std::min<size_t>(n, size_t(size - offset));
            std::copy_n(bytes.data() + offset, available, static_cast<uint8_t*>(dst));
            *got = available;
            furthest = std::max<int64_t>(furthest, offset + int64_t(available));
            return Status();
        },
        static_cast<int64_t>(bytes.size()), "big.oct");
    OctreeReadOptions options;
    options.load = kOctreeBounds | kOctreeFiles | kOctreeInfo;
    Octree oct;
    ASSERT_TRUE(read_octree(*source, options, &oct).ok());
    EXPECT_EQ(oct.object_count, 1000);
    EXPECT_LE(furthest.load(), int64_t(1) << 18) << "read far into the tree";

    options.load = kOctreeTreeStats;
    ASSERT_TRUE(read_octree(*source, options, &oct).ok());
    EXPECT_TRUE(oct.nodes.empty());
    EXPECT_EQ(oct.stats.leaves, 262144u);
    EXPECT_EQ(oct.stats.tree_nodes, 37449u);  // 1 + 8 + ... + 8^5
    EXPECT_EQ(oct.stats.depth, 6);
    EXPECT_EQ(oct.stats.set_sizes, (std::map<uint64_t, uint64_t>{{16, 262144}}));

    // Built, its 262144 equal sets are stored once.
    options.load = kOctreeTree;
    ASSERT_TRUE(read_octree(*source, options, &oct).ok());
    EXPECT_EQ(oct.nodes.size(), 1 + 8 * 37449u);
    EXPECT_EQ(oct.sets.count(), 1u);
    EXPECT_EQ(oct.sets.members.size(), 16u);
}

}  // namespace
}  // namespace radiance

namespace radiance {
namespace {

TEST(OctreeRead, CommandInTheFileListIsRefusedByDefault) {
    test::Bytes b;
    b.preamble(4, {"!touch should_not_exist"}).be(0, 4).raw({0});
    Octree oct;
    const Status status = test::read_bytes(b.data, &oct);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().kind, ErrorKind::Unsupported);
    EXPECT_EQ(status.error().source, "test.oct");
    EXPECT_NE(status.error().message.find("not allowed"), std::string::npos) << status.describe();
    EXPECT_FALSE(std::filesystem::exists("should_not_exist"));
}

}  // namespace
}  // namespace radiance
