// SPDX-License-Identifier: Apache-2.0
#include "tree_reader.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace radiance::detail {

namespace {

constexpr uint64_t kCountedSizes = 1024;  // set sizes counted in a flat array; larger in a map

// Sets are stored once each: a hash of the members finds an existing equal set.
class SetTable {
public:
    explicit SetTable(OctreeSets* sets) : sets_(sets) {}

    // The id of a set equal to `members` (added if new); false when there are too many sets.
    bool intern(const std::vector<ObjectIndex>& members, uint32_t* id) {
        uint64_t hash = 0x9e3779b97f4a7c15ull ^ members.size();
        for (ObjectIndex m : members) hash = (hash ^ static_cast<uint64_t>(m)) * 0x100000001b3ull;
        const auto found = first_.find(hash);
        for (uint32_t candidate = found == first_.end() ? kNone : found->second; candidate != kNone;
             candidate = next_[candidate]) {
            if (equal(candidate, members)) {
                *id = candidate;
                return true;
            }
        }
        const size_t count = sets_->count();
        if (count > OctreeNode::kMaxIndex) return false;
        *id = static_cast<uint32_t>(count);
        sets_->members.insert(sets_->members.end(), members.begin(), members.end());
        sets_->start.push_back(sets_->members.size());
        next_.push_back(found == first_.end() ? kNone : found->second);
        first_[hash] = *id;
        return true;
    }

private:
    static constexpr uint32_t kNone = ~uint32_t(0);

    bool equal(uint32_t set, const std::vector<ObjectIndex>& members) const {
        if (sets_->size(set) != members.size()) return false;
        const ObjectIndex* stored = sets_->begin(set);
        for (size_t i = 0; i < members.size(); ++i)
            if (stored[i] != members[i]) return false;
        return true;
    }

    OctreeSets* sets_;
    std::unordered_map<uint64_t, uint32_t> first_;  // hash -> newest set with that hash
    std::vector<uint32_t> next_;                    // per set: the next with the same hash
};

class TreeReader {
public:
    TreeReader(OctreeInput& input, int64_t object_count, bool build, Octree* octree)
        : input_(input),
          object_count_(object_count),
          build_(build),
          octree_(octree),
          table_(&octree->sets),
          small_sizes_(kCountedSizes, 0) {}

    Status read(int max_depth);

private:
    // false with error_ set on failure, so the hot path builds no Status
    bool read_set(uint64_t node_number, OctreeNode* node);
    bool failed(Status status) {
        error_ = std::move(status);
        return false;
    }
    Status bad_member(int64_t member, int64_t previous, int64_t at, uint64_t node_number) const;
    void finish_stats();

    OctreeInput& input_;
    int64_t object_count_;
    bool build_;
    Octree* octree_;
    SetTable table_;
    std::vector<ObjectIndex> members_;  // the set being read
    std::vector<uint64_t> small_sizes_;
    Status error_;
};

Status TreeReader::bad_member(int64_t member, int64_t previous, int64_t at,
                              uint64_t node_number) const {
    const std::string problem = member < 0 || member >= object_count_
                                    ? "set member " + std::to_string(member) +
                                          " outside the octree's " + std::to_string(object_count_) +
                                          " objects"
                                    : "set not in ascending order (" + std::to_string(member) +
                                          " after " + std::to_string(previous) + ")";
    return input_.damaged(problem, at).at_node(static_cast<int64_t>(node_number));
}

bool TreeReader::read_set(uint64_t node_number, OctreeNode* node) {
    const int64_t start = input_.offset();
    const int size = input_.object_size;
    int64_t count = 0;
    if (!input_.next_int(size, &count))
        return failed(
            input_.truncated("set size", start).at_node(static_cast<int64_t>(node_number)));
    if (count < 0 || count > int64_t(UINT32_MAX))
        return failed(input_.damaged("bad set size " + std::to_string(count), start)
                          .at_node(static_cast<int64_t>(node_number)));
    // Refuse a count the remaining bytes cannot hold before reading (or storing) any member.
    const int64_t left = input_.cursor().remaining();
    if (left >= 0 && count * size > left)  // no overflow: count < 2^32, size <= 8
        return failed(input_.truncated("set members", input_.offset())
                          .at_node(static_cast<int64_t>(node_number)));
    members_.clear();
    int64_t previous = -1;
    const uint8_t* bytes = input_.cursor().take(static_cast<size_t>(count * size));
    for (int64_t i = 0; i < count; ++i) {
        const int64_t at = bytes ? input_.offset() - (count - i) * size : input_.offset();
        int64_t member = 0;
        if (bytes) member = decode_octree_int(bytes + i * size, size);
        else if (!input_.next_int(size, &member))
            return failed(
                input_.truncated("set member", at).at_node(static_cast<int64_t>(node_number)));
        if (member <= previous || member >= object_count_)
            return failed(bad_member(member, previous, at, node_number));
        previous = member;
        if (build_) members_.push_back(member);
    }
    if (build_) {
        uint32_t id = 0;
        if (!table_.intern(members_, &id))
            return failed(input_.cursor().error(ErrorKind::TooLarge,
                                                "more distinct sets than supported", start));
        *node = OctreeNode::leaf(id);
    }
    OctreeStats& stats = octree_->stats;
    ++stats.leaves;
    stats.set_members += static_cast<uint64_t>(count);
    if (static_cast<uint64_t>(count) < kCountedSizes) ++small_sizes_[static_cast<size_t>(count)];
    else ++stats.set_sizes[static_cast<uint64_t>(count)];
    return true;
}

void TreeReader::finish_stats() {
    for (uint64_t size = 0; size < kCountedSizes; ++size)
        if (small_sizes_[size]) octree_->stats.set_sizes[size] += small_sizes_[size];
    octree_->has_stats = true;
}

Status TreeReader::read(int max_depth) {
    octree_->stats = OctreeStats();
    octree_->sets = OctreeSets();
    if (build_) octree_->nodes.assign(1, OctreeNode());
    // The path from the root: for each open tree node, where its children start and how many
    // have been read. Its length is the current depth, so it never exceeds max_depth.
    struct Open {
        uint64_t first_child;
        int next;
    };
    std::vector<Open> open;
    uint64_t node_number = 0;  // pre-order position, for error messages
    for (;;) {
        uint64_t slot = 0;
        if (!open.empty())
            slot = open.back().first_child + static_cast<uint64_t>(open.back().next++);
        const int64_t at = input_.offset();
        const int kind = input_.cursor().next();
        OctreeNode node;
        if (kind == int(OctreeNodeKind::Empty)) {
            ++octree_->stats.empty_nodes;
        } else if (kind == int(OctreeNodeKind::Leaf)) {
            if (!read_set(node_number, &node)) return error_;
        } else if (kind == int(OctreeNodeKind::Tree)) {
            if (static_cast<int>(open.size()) >= max_depth)
                return input_
                    .damaged("octree deeper than " + std::to_string(max_depth) + " levels", at)
                    .at_node(static_cast<int64_t>(node_number));
            ++octree_->stats.tree_nodes;
            uint64_t first = 0;
            if (build_) {
                const uint64_t block = (octree_->nodes.size() - 1) / 8;
                if (block > OctreeNode::kMaxIndex)
                    return input_.cursor().error(ErrorKind::TooLarge,
                                                 "more tree nodes than supported", at);
                node = OctreeNode::tree(static_cast<uint32_t>(block));
                first = node.first_child();
                octree_->nodes.resize(octree_->nodes.size() + 8);
            }
            open.push_back({first, 0});
            if (static_cast<int>(open.size()) > octree_->stats.depth)
                octree_->stats.depth = static_cast<int>(open.size());
        } else if (kind < 0) {
            RADIANCE_TRY(input_.cursor().status());
            return input_.truncated("tree", at).at_node(static_cast<int64_t>(node_number));
        } else {
            return input_.damaged("damaged octree (node byte " + std::to_string(kind) + ")", at)
                .at_node(static_cast<int64_t>(node_number));
        }
        if (build_) octree_->nodes[slot] = node;
        ++node_number;
        while (!open.empty() && open.back().next == 8) open.pop_back();
        if (open.empty()) break;  // (a tree node just opened keeps `open` non-empty)
    }
    finish_stats();
    return Status();
}

}  // namespace

Status read_tree(OctreeInput& input, int64_t object_count, int max_depth, bool build,
                 Octree* octree) {
    return TreeReader(input, object_count, build, octree).read(max_depth);
}

}  // namespace radiance::detail
