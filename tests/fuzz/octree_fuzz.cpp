// SPDX-License-Identifier: Apache-2.0
// Fuzz the octree reader, writer, pruning and queries. Properties: never crash; a failure names the
// source and an offset inside the input; a memory source and a windowed one agree; what loads has
// a consistent tree (sets ascending and in range, node counts matching the statistics); it can be
// written again (normal or frozen), that copy reads back to the same tree and scene, and writing
// the copy gives the same bytes; a frozen scene can be pruned and still written and read.
// Scene files named by a normal octree are never opened (no kOctreeScene for those).
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/octree.hpp"
#include "radiance/octree_writer.hpp"

using namespace radiance;

namespace {

Status load(const ByteSource& source, Octree* oct) {
    OctreeReadOptions options;
    options.load = kOctreeAll & ~kOctreeScene;
    Status s = read_octree(source, options, oct);
    if (s.ok() && oct->frozen()) {
        options.load = kOctreeAll;
        s = read_octree(source, options, oct);
    }
    return s;
}

std::vector<uint8_t> write(const Octree& oct) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "copy.oct");
    OctreeWriteOptions options;
    options.store = oct.frozen() ? kOctreeFrozenStore : kOctreeAll & ~kOctreeScene;
    const Status s = write_octree(oct, *sink, options);
    FUZZ_CHECK(s.ok());
    return bytes;
}

void check_tree(const Octree& oct) {
    FUZZ_CHECK(oct.has_tree && oct.has_stats);
    const OctreeStats& st = oct.stats;
    FUZZ_CHECK(oct.nodes.size() == 1 + 8 * st.tree_nodes);
    FUZZ_CHECK(oct.nodes.size() == st.tree_nodes + st.leaves + st.empty_nodes);
    FUZZ_CHECK(oct.sets.members.size() <= st.set_members);
    uint64_t visited = 0;
    for_each_leaf(oct, [&](const OctreeLeaf& leaf) {
        ++visited;
        for (uint32_t i = 0; i < leaf.member_count; ++i) {
            FUZZ_CHECK(leaf.members[i] >= 0 && leaf.members[i] < oct.object_count);
            FUZZ_CHECK(i == 0 || leaf.members[i - 1] < leaf.members[i]);
        }
        return true;
    });
    FUZZ_CHECK(visited == st.leaves + st.empty_nodes);
    const double half = oct.cube.size / 2;
    const auto centre = find_leaf(
        oct, {oct.cube.origin[0] + half, oct.cube.origin[1] + half, oct.cube.origin[2] + half});
    if (oct.cube.size > 0 && centre) FUZZ_CHECK(centre->cube.size <= oct.cube.size);
}

bool same_scene(const Scene& a, const Scene& b) {
    if (a.objects.size() != b.objects.size()) return false;
    for (size_t i = 0; i < a.objects.size(); ++i) {
        const SceneObject& x = a.objects[i];
        const SceneObject& y = b.objects[i];
        if (x.type != y.type || x.modifier != y.modifier || x.name != y.name ||
            x.string_args != y.string_args || x.real_args.size() != y.real_args.size())
            return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    auto memory = memory_source(data, size, "fuzz.oct");
    auto windowed = fuzz::windowed_source(data, size, "fuzz.oct");
    Octree oct, oct2;
    const Status s = load(*memory, &oct);
    const Status s2 = load(*windowed, &oct2);
    FUZZ_CHECK(s.ok() == s2.ok());
    if (!s.ok()) {
        FUZZ_CHECK(s.error().source == "fuzz.oct");
        FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
        FUZZ_CHECK(s.error().offset == s2.error().offset);
        FUZZ_CHECK(s.error().message == s2.error().message);
        return 0;
    }
    check_tree(oct);
    FUZZ_CHECK(oct2.sets.members == oct.sets.members && oct2.nodes.size() == oct.nodes.size());

    const std::vector<uint8_t> copy = write(oct);
    auto copy_source = memory_source(copy.data(), copy.size(), "copy.oct");
    Octree again;
    FUZZ_CHECK(load(*copy_source, &again).ok());
    FUZZ_CHECK(again.sets.members == oct.sets.members && again.nodes.size() == oct.nodes.size());
    FUZZ_CHECK(again.object_count == oct.object_count && again.files == oct.files);
    FUZZ_CHECK(same_scene(again.scene, oct.scene));
    FUZZ_CHECK(write(again) == copy);

    if (oct.frozen()) {
        PruneResult pruned;
        FUZZ_CHECK(prune_octree(&oct, &pruned).ok());
        const std::vector<uint8_t> smaller = write(oct);
        auto pruned_source = memory_source(smaller.data(), smaller.size(), "pruned.oct");
        Octree reread;
        FUZZ_CHECK(load(*pruned_source, &reread).ok());
        FUZZ_CHECK(reread.object_count == oct.object_count);
    }
    return 0;
}
