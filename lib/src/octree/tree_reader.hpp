// SPDX-License-Identifier: Apache-2.0
// The pre-order tree of an octree file, built or merely scanned.
#pragma once

#include "octree_input.hpp"
#include "radiance/octree.hpp"

namespace radiance::detail {

// Read the tree at the input's position. With `build` the nodes and sets go into *octree; without,
// the tree is only validated and skipped (no node is allocated). Statistics are filled either way.
// Sets must hold ascending indices below object_count.
Status read_tree(OctreeInput& input, int64_t object_count, int max_depth, bool build,
                 Octree* octree);

}  // namespace radiance::detail
