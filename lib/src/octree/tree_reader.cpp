#include "tree_reader.hpp"

#include <string>
#include <vector>

namespace radiance::detail {

namespace {

// One interior node whose eight children are being read.
struct OpenNode {
    uint64_t first_child;  // index in Octree::nodes (when building)
    int next_child;
};

Status read_set(OctreeInput& input, int64_t object_count, bool build, Octree* octree,
                OctreeNode* node, uint64_t node_number) {
    const int64_t start = input.offset();
    int64_t count = 0;
    RADIANCE_TRY(input.read_object("set size", &count).at_node(static_cast<int64_t>(node_number)));
    if (count < 0 || count > int64_t(UINT32_MAX))
        return input.damaged("bad set size " + std::to_string(count), start)
            .at_node(static_cast<int64_t>(node_number));
    // Refuse a count the remaining bytes cannot hold before reading (or storing) any member.
    const int64_t left = input.cursor().remaining();
    if (left >= 0 && count > left / input.object_size)
        return input.truncated("set members", input.offset())
            .at_node(static_cast<int64_t>(node_number));
    node->kind = OctreeNodeKind::Leaf;
    node->set_size = static_cast<uint32_t>(count);
    node->first = build ? octree->members.size() : 0;
    int64_t previous = -1;
    for (int64_t i = 0; i < count; ++i) {
        const int64_t at = input.offset();
        int64_t member = 0;
        RADIANCE_TRY(input.read_object("set member", &member)
                         .at_node(static_cast<int64_t>(node_number)));
        if (member < 0 || member >= object_count)
            return input.damaged("set member " + std::to_string(member) +
                                     " outside the octree's " + std::to_string(object_count) +
                                     " objects",
                                 at)
                .at_node(static_cast<int64_t>(node_number));
        if (member <= previous)
            return input.damaged("set not in ascending order (" + std::to_string(member) +
                                     " after " + std::to_string(previous) + ")",
                                 at)
                .at_node(static_cast<int64_t>(node_number));
        previous = member;
        if (build) octree->members.push_back(member);
    }
    OctreeStats& stats = octree->stats;
    ++stats.leaves;
    stats.set_members += static_cast<uint64_t>(count);
    ++stats.set_sizes[static_cast<uint64_t>(count)];
    return Status();
}

}  // namespace

Status read_tree(OctreeInput& input, int64_t object_count, int max_depth, bool build,
                 Octree* octree) {
    octree->stats = OctreeStats();
    if (build) {
        octree->nodes.assign(1, OctreeNode());
        octree->members.clear();
    }
    std::vector<OpenNode> open;  // the path from the root; its length is the current depth
    uint64_t node_number = 0;    // pre-order position, for error messages
    for (;;) {
        const uint64_t slot = open.empty() ? 0 : open.back().first_child + open.back().next_child;
        if (!open.empty()) ++open.back().next_child;
        const int64_t at = input.offset();
        const int kind = input.cursor().next();
        OctreeNode node;
        switch (kind) {
        case int(OctreeNodeKind::Empty):
            ++octree->stats.empty_nodes;
            break;
        case int(OctreeNodeKind::Leaf):
            RADIANCE_TRY(read_set(input, object_count, build, octree, &node, node_number));
            break;
        case int(OctreeNodeKind::Tree):
            if (static_cast<int>(open.size()) >= max_depth)
                return input.damaged("octree deeper than " + std::to_string(max_depth) +
                                         " levels",
                                     at)
                    .at_node(static_cast<int64_t>(node_number));
            ++octree->stats.tree_nodes;
            node.kind = OctreeNodeKind::Tree;
            node.first = build ? octree->nodes.size() : 0;
            if (build) octree->nodes.resize(octree->nodes.size() + 8);
            break;
        case -1:
            return input.truncated("tree", at).at_node(static_cast<int64_t>(node_number));
        default:
            return input.damaged("damaged octree (node byte " + std::to_string(kind) + ")", at)
                .at_node(static_cast<int64_t>(node_number));
        }
        if (build) octree->nodes[slot] = node;
        ++node_number;
        if (node.kind == OctreeNodeKind::Tree) {
            open.push_back({node.first, 0});
            if (static_cast<int>(open.size()) > octree->stats.depth)
                octree->stats.depth = static_cast<int>(open.size());
            continue;
        }
        while (!open.empty() && open.back().next_child == 8) open.pop_back();
        if (open.empty()) break;
    }
    octree->has_stats = true;
    return Status();
}

}  // namespace radiance::detail
