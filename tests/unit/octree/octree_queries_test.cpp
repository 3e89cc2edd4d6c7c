// SPDX-License-Identifier: Apache-2.0
// Leaves with their cubes and point location, on tree.oct (spec B.9: child 0 holds s1 = object 1,
// child 1 (+x) the ring = object 4, child 7 (+x +y +z) s2 = object 2, the rest empty).
#include "octree_test_util.hpp"

namespace radiance {
namespace {

Octree tree_oct() {
    Octree oct;
    const auto bytes = test::corpus_bytes("tree.oct");
    if (!bytes.empty()) {
        EXPECT_TRUE(test::read_bytes(bytes, &oct, kOctreeAll & ~kOctreeScene).ok());
    }
    return oct;
}

TEST(OctreeQueries, FindLeafFollowsTheChildBits) {
    const Octree oct = tree_oct();
    RADIANCE_REQUIRE_REFERENCE(oct.has_tree, test::corpus_path("tree.oct"));
    const double half = 4.00002 / 2;
    struct Case {
        std::array<double, 3> point;
        OctreeNodeKind kind;
        std::vector<ObjectIndex> members;
        std::array<double, 3> origin;
    };
    const Case cases[] = {
        {{0.5, 0.5, 0.5}, OctreeNodeKind::Leaf, {1}, {-1e-5, -1e-5, -1e-5}},
        {{3.5, 0.5, 0.5}, OctreeNodeKind::Leaf, {4}, {-1e-5 + half, -1e-5, -1e-5}},
        {{3.5, 3.5, 3.5}, OctreeNodeKind::Leaf, {2}, {-1e-5 + half, -1e-5 + half, -1e-5 + half}},
        {{0.5, 3.5, 0.5}, OctreeNodeKind::Empty, {}, {-1e-5, -1e-5 + half, -1e-5}},
    };
    for (const Case& c : cases) {
        const auto leaf = find_leaf(oct, c.point);
        ASSERT_TRUE(leaf.has_value());
        EXPECT_EQ(leaf->kind, c.kind);
        EXPECT_EQ(leaf->depth, 1);
        EXPECT_EQ(std::vector<ObjectIndex>(leaf->members, leaf->members + leaf->member_count),
                  c.members);
        for (size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(leaf->cube.origin[i], c.origin[i]);
        EXPECT_DOUBLE_EQ(leaf->cube.size, half);
    }
    EXPECT_FALSE(find_leaf(oct, {5, 0, 0}).has_value());
    EXPECT_FALSE(find_leaf(oct, {-1, 0, 0}).has_value());
}

TEST(OctreeQueries, ForEachLeafVisitsAllInFileOrder) {
    const Octree oct = tree_oct();
    RADIANCE_REQUIRE_REFERENCE(oct.has_tree, test::corpus_path("tree.oct"));
    std::vector<OctreeNodeKind> kinds;
    std::vector<double> xs;
    for_each_leaf(oct, [&](const OctreeLeaf& leaf) {
        kinds.push_back(leaf.kind);
        xs.push_back(leaf.cube.origin[0]);
        return true;
    });
    using K = OctreeNodeKind;
    EXPECT_EQ(kinds, (std::vector<K>{K::Leaf, K::Leaf, K::Empty, K::Empty, K::Empty, K::Empty,
                                     K::Empty, K::Leaf}));
    EXPECT_DOUBLE_EQ(xs[1], -1e-5 + 4.00002 / 2);
    int visited = 0;
    for_each_leaf(oct, [&](const OctreeLeaf&) { return ++visited < 3; });
    EXPECT_EQ(visited, 3);
}

}  // namespace
}  // namespace radiance
