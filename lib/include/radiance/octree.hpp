// SPDX-License-Identifier: Apache-2.0
// Radiance octrees (.oct): reading, the in-memory model, and the queries a renderer or converter
// wants. The byte layout is the one Radiance 6.0a's oconv writes and its renderers read.
//
// Reading is driven by load flags with the values of Radiance's IO_* flags; a part not asked for is
// skipped, not built: the bounds alone never touch the tree, and the scene of a frozen octree
// without its tree is reached by scanning the tree, which allocates no nodes. The tree is read with
// an explicit stack (no recursion), counts from the file never size an allocation before their
// bytes are there, and every error names the file and byte offset (and the object, when there is
// one).
//
// Loading the scene of a normal (non-frozen) octree reads its scene files; see scene.hpp for how
// "!command" entries are refused unless the caller allows them.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/info_header.hpp"
#include "radiance/scene.hpp"
#include "radiance/status.hpp"

namespace radiance {

// Load (and store) flags, with the values of Radiance's IO_* flags.
constexpr unsigned kOctreeCheck = 0;    // header, magic; everything else skipped
constexpr unsigned kOctreeInfo = 1;     // keep the information header
constexpr unsigned kOctreeScene = 2;    // the objects (frozen data, or the listed scene files)
constexpr unsigned kOctreeTree = 4;     // build the tree
constexpr unsigned kOctreeFiles = 8;    // keep the scene file names
constexpr unsigned kOctreeBounds = 16;  // parse the cube
constexpr unsigned kOctreeTreeStats =
    32;  // (ours) scan the tree for statistics without building it
constexpr unsigned kOctreeAll = ~0u;

// kOctreeFormat and the magic number are in file_kind.hpp, with the other kinds' marks; whether a
// file is an octree at all is identify()'s to say.

enum class OctreeNodeKind : uint8_t { Empty = 0, Leaf = 1, Tree = 2 };  // the file's node bytes

// One node in 4 bytes, as Radiance keeps them: the kind in the top two bits and an index in the
// rest. A tree node's eight children are nodes[first_child() ...+8]; a leaf's set is in
// Octree::sets. nodes[0] is the root.
class OctreeNode {
public:
    static constexpr uint32_t kMaxIndex = (uint32_t(1) << 30) - 1;

    OctreeNode() = default;  // empty
    static OctreeNode leaf(uint32_t set) { return OctreeNode(uint32_t(1) << 30 | set); }
    static OctreeNode tree(uint32_t block) { return OctreeNode(uint32_t(2) << 30 | block); }

    OctreeNodeKind kind() const { return static_cast<OctreeNodeKind>(bits_ >> 30); }
    uint32_t index() const { return bits_ & kMaxIndex; }
    uint64_t first_child() const { return 1 + 8 * uint64_t(index()); }  // Tree
    uint32_t set() const { return index(); }                            // Leaf

private:
    explicit OctreeNode(uint32_t bits) : bits_(bits) {}
    uint32_t bits_ = 0;
};

// The distinct sets of a tree, each stored once however many leaves share it (a deep tree repeats
// the same few sets in millions of leaves), members ascending.
struct OctreeSets {
    std::vector<uint64_t> start{0};  // set i is members[start[i], start[i+1])
    std::vector<ObjectIndex> members;

    size_t count() const { return start.size() - 1; }
    const ObjectIndex* begin(uint32_t set) const { return members.data() + start[set]; }
    uint32_t size(uint32_t set) const { return static_cast<uint32_t>(start[set + 1] - start[set]); }
};

// The octree's bounding cube: `origin` is its lowest corner, `size` its edge.
struct OctreeCube {
    std::array<double, 3> origin{};
    double size = 0;
    bool contains(const std::array<double, 3>& point) const;  // half-open: [origin, origin+size)
};

// What the tree holds, counted while it is read or scanned.
struct OctreeStats {
    uint64_t tree_nodes = 0;  // interior nodes
    uint64_t leaves = 0;      // full nodes (sets)
    uint64_t empty_nodes = 0;
    int depth = 0;             // levels below the root (a lone leaf or empty root has depth 0)
    uint64_t set_members = 0;  // total over all leaves
    std::map<uint64_t, uint64_t> set_sizes;  // set size -> number of sets
};

// An octree as read (each part present only when its load flag was given and honoured) or as
// built to be written.
struct Octree {
    InfoHeader header;                     // kept with kOctreeInfo
    int object_size = 4;                   // bytes per object index (1..8); oconv writes 4
    OctreeCube cube;                       // with kOctreeBounds
    std::array<std::string, 4> cube_text;  // the stored strings, as getinfo -d prints them
    std::vector<std::string> files;        // with kOctreeFiles
    int64_t file_count = 0;                // always known; 0 means frozen
    int64_t object_count = 0;              // objects the tree indexes (the scene's size)
    bool frozen() const { return file_count == 0; }  // scene data inside, no scene files

    // The tree (with kOctreeTree): nodes[0] is the root.
    bool has_tree = false;
    std::vector<OctreeNode> nodes;
    OctreeSets sets;

    // Statistics, filled whenever the tree was read or scanned.
    bool has_stats = false;
    OctreeStats stats;

    // The objects (with kOctreeScene).
    bool has_scene = false;
    // A frozen octree whose file ends where its type table would start (oconv's empty scene).
    bool scene_data_absent = false;
    Scene scene;

    unsigned loaded = 0;                // the flags that were honoured
    std::vector<std::string> warnings;  // what was read but looks odd (the scene's too)
};

// What to read and the limits that guard against hostile files.
struct OctreeReadOptions {
    unsigned load = kOctreeAll;  // kOctree* flags
    // Deeper trees are refused as hostile (oconv's own trees stay far below: log2 of its -r).
    int max_depth = 128;
    // Object names, arguments, file names and cube strings longer than this are refused.
    size_t max_string_bytes = 1 << 16;
    // How the scene files of a normal octree are read (and whether commands may run).
    SceneTextOptions scene_text;
};

// Read an octree starting at byte 0 of `source`. Time and memory grow with what `options.load`
// asks for: the header and cube alone read a few hundred bytes; the tree takes 4 bytes a node.
// Errors: BadHeader (the information header), BadFormat (FORMAT is not Radiance_octree),
// BadOctree (magic number, node bytes, sets, a string over max_string_bytes, a tree deeper than
// max_depth), Truncated, TooLarge (counts the file cannot hold), BadScene and Io (scene files and
// frozen scene data), each with the source name and byte offset (and node or object).
Status read_octree(const ByteSource& source, const OctreeReadOptions& options, Octree* out);
// The same for a file path; also Io when the file cannot be opened.
Status read_octree_file(const std::string& path, const OctreeReadOptions& options, Octree* out);

// ---- queries (need the tree) ----

// A leaf or empty node of the tree, with the cube it covers.
struct OctreeLeaf {
    OctreeCube cube;
    int depth = 0;
    OctreeNodeKind kind = OctreeNodeKind::Empty;  // Leaf or Empty
    uint64_t node = 0;                            // index into Octree::nodes
    const ObjectIndex* members = nullptr;         // the set (Leaf only)
    uint32_t member_count = 0;
};

// Visit every leaf and empty node in file (pre-)order with its cube; return false to stop. Linear
// in the number of nodes; no allocation beyond a stack as deep as the tree.
void for_each_leaf(const Octree& octree, const std::function<bool(const OctreeLeaf&)>& visit);
// The leaf or empty node whose cube contains `point`; nullopt outside the cube or without a tree.
// One step per level of the tree.
std::optional<OctreeLeaf> find_leaf(const Octree& octree, const std::array<double, 3>& point);
// The members of a leaf node as a vector (empty for other nodes).
std::vector<ObjectIndex> set_members(const Octree& octree, uint64_t node);

}  // namespace radiance
