// SPDX-License-Identifier: Apache-2.0
// The binary scene data after the tree of a frozen octree: the type-name table, one record per
// object, and the 0xff terminator.
#pragma once

#include "octree_input.hpp"
#include "radiance/octree.hpp"

namespace radiance::detail {

// Read the scene data into octree->scene. The file may end where the type table would start (an
// empty scene written by oconv), setting octree->scene_data_absent, or where the terminator would
// be. The number of records must equal object_count.
Status read_frozen_scene(OctreeInput& input, int64_t object_count, Octree* octree);

}  // namespace radiance::detail
