# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_layers (encoded depth and normals, identifier maps, z-buffers), with
# expectations worked out from the format spec; the comparisons with Radiance's own encoders and
# decoders are in tests/radiance/layers.
radiance_gtest(layers_unit_tests LABELS unit
  SOURCES
    depth_map_test.cpp
    normal_map_test.cpp
    identifier_map_test.cpp
    zbuffer_test.cpp
    layer_threads_test.cpp
  LIBS radiance_layers)
