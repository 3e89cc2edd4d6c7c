// SPDX-License-Identifier: Apache-2.0
// Walking a loaded tree: leaves with their cubes, and the leaf containing a point.
#include <vector>

#include "radiance/octree.hpp"

namespace radiance {

namespace {

// Child k's cube: half the size, moved up along x for bit 0, y for bit 1, z for bit 2 (culocate).
OctreeCube child_cube(const OctreeCube& parent, uint64_t k) {
    OctreeCube child;
    child.size = parent.size * 0.5;
    for (size_t axis = 0; axis < 3; ++axis)
        child.origin[axis] = parent.origin[axis] + ((k >> axis) & 1 ? child.size : 0.0);
    return child;
}

OctreeLeaf make_leaf(const Octree& octree, uint64_t node, const OctreeCube& cube, int depth) {
    OctreeLeaf leaf;
    leaf.cube = cube;
    leaf.depth = depth;
    leaf.node = node;
    leaf.kind = octree.nodes[node].kind();
    if (leaf.kind == OctreeNodeKind::Leaf) {
        const uint32_t set = octree.nodes[node].set();
        leaf.members = octree.sets.begin(set);
        leaf.member_count = octree.sets.size(set);
    }
    return leaf;
}

}  // namespace

void for_each_leaf(const Octree& octree, const std::function<bool(const OctreeLeaf&)>& visit) {
    if (!octree.has_tree || octree.nodes.empty()) return;
    struct Pending {
        uint64_t node;
        OctreeCube cube;
        int depth;
    };
    std::vector<Pending> pending{{0, octree.cube, 0}};
    while (!pending.empty()) {
        const Pending item = pending.back();
        pending.pop_back();
        const OctreeNode& node = octree.nodes[item.node];
        if (node.kind() == OctreeNodeKind::Tree) {
            for (uint64_t k = 8; k-- > 0;)
                pending.push_back(
                    {node.first_child() + k, child_cube(item.cube, k), item.depth + 1});
        } else if (!visit(make_leaf(octree, item.node, item.cube, item.depth))) {
            return;
        }
    }
}

std::optional<OctreeLeaf> find_leaf(const Octree& octree, const std::array<double, 3>& point) {
    if (!octree.has_tree || octree.nodes.empty() || !octree.cube.contains(point))
        return std::nullopt;
    uint64_t node = 0;
    OctreeCube cube = octree.cube;
    int depth = 0;
    while (octree.nodes[node].kind() == OctreeNodeKind::Tree) {
        const double half = cube.size * 0.5;
        uint64_t k = 0;
        for (size_t axis = 0; axis < 3; ++axis)
            if (point[axis] >= cube.origin[axis] + half) k |= uint64_t(1) << axis;
        cube = child_cube(cube, k);
        node = octree.nodes[node].first_child() + k;
        ++depth;
    }
    return make_leaf(octree, node, cube, depth);
}

std::vector<ObjectIndex> set_members(const Octree& octree, uint64_t node) {
    if (node >= octree.nodes.size() || octree.nodes[node].kind() != OctreeNodeKind::Leaf) return {};
    const uint32_t set = octree.nodes[node].set();
    return std::vector<ObjectIndex>(octree.sets.begin(set),
                                    octree.sets.begin(set) + octree.sets.size(set));
}

}  // namespace radiance
