# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_octree, with expectations from the format spec's byte dumps and from
# octrees oconv 6.0a wrote (shared corpus; without it those tests skip, or fail in strict mode).
radiance_gtest(octree_unit_tests LABELS unit octree
  SOURCES
    octree_binary_test.cpp
    octree_reader_test.cpp
    octree_hostile_test.cpp
    octree_writer_test.cpp
    octree_queries_test.cpp
    scene_text_test.cpp
  LIBS radiance_octree radiance_internal)
