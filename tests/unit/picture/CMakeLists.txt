# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_picture (pixel and scanline codecs, what pixel values mean, reader,
# writer). The expectations come from the format spec's worked examples and from the tests'
# RGBE reference (tests/support/rgbe_reference.hpp), written from the spec and sharing nothing
# with the library.
radiance_gtest(picture_unit_tests LABELS unit
  SOURCES
    pixel_codec_test.cpp
    pixel_values_test.cpp
    scanline_codec_test.cpp
    picture_reader_test.cpp
    picture_writer_test.cpp
    picture_threads_test.cpp
    thread_use_test.cpp
    scanline_markers_test.cpp
    simd_levels_test.cpp
  # scanline_markers_test checks an internal kernel, simd_levels_test the kernels' dispatch
  LIBS radiance_picture radiance_internal)
