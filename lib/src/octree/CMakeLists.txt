# SPDX-License-Identifier: Apache-2.0
# Octree reader and writer, scene text and frozen scene data. Depends on radiance_core only.
add_library(radiance_octree STATIC
  octree_input.cpp
  octree_binary.cpp
  object_types.cpp
  tree_reader.cpp
  frozen_scene_reader.cpp
  scene_text_reader.cpp
  octree_reader.cpp
  octree_writer.cpp
  octree_prune.cpp
  octree_queries.cpp
)
target_link_libraries(radiance_octree PUBLIC radiance_core)
radiance_warnings(radiance_octree)
