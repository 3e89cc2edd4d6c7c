// SPDX-License-Identifier: Apache-2.0
// Writing octrees byte-identical to oconv's, and pruning a scene before freezing it.
#pragma once

#include "radiance/byte_io.hpp"
#include "radiance/octree.hpp"
#include "radiance/status.hpp"

namespace radiance {

// What write_octree stores.
struct OctreeWriteOptions {
    // What to store, with writeoct's meaning: the magic always; the cube, file list (names only
    // with kOctreeFiles, the terminator always) and count with kOctreeBounds; then the tree with
    // kOctreeTree; then the scene data when kOctreeScene is set and kOctreeFiles is clear (a
    // frozen octree). oconv writes kOctreeAll for a normal octree and kOctreeAll & ~kOctreeFiles
    // for a frozen one.
    unsigned store = kOctreeAll;
    // Bytes per object index; 0 keeps the octree's own (oconv always writes 4).
    int object_size = 0;
};

// Write `octree` (its header with FORMAT=Radiance_octree, then the body), streaming: memory
// stays small whatever the tree's size. Errors: InvalidArgument when a part to be stored was not
// loaded or an index does not fit the object size; Io from the sink.
Status write_octree(const Octree& octree, ByteSink& sink, const OctreeWriteOptions& options = {});

// The store flags for a frozen copy: everything but the file names.
constexpr unsigned kOctreeFrozenStore = kOctreeAll & ~kOctreeFiles;

// What prune_octree did.
struct PruneResult {
    int64_t removed = 0;  // modifiers and aliases dropped
};

// Drop the modifiers and aliases that nothing needs, renumbering the rest and the tree's sets.
// Needed are: every surface and volume (those in the tree and, to keep the scene consistent, any
// left out of it), their modifier chains, alias targets, and any modifier whose name appears among
// the string arguments of a needed object (mixfunc, antimatter, illum and mist name modifiers that
// way; every modifier of such a name is kept, so name lookups resolve as before). Requires the
// scene and the tree (InvalidArgument otherwise). Linear in the scene and the sets.
Status prune_octree(Octree* octree, PruneResult* result);

}  // namespace radiance
