# SPDX-License-Identifier: Apache-2.0
# Octree reader and writer, scene text and frozen scene data. Depends on radiance_core only.
radiance_add_room(octree
  SOURCES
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
  ROOMS core)
