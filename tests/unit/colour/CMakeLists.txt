# SPDX-License-Identifier: Apache-2.0
radiance_gtest(colour_unit_tests LABELS unit colour
  SOURCES colour_matrix_test.cpp colour_space_test.cpp
  LIBS radiance_colour)
if(TARGET radiance_colour_ocio)
  radiance_gtest(colour_ocio_unit_tests LABELS unit colour
    SOURCES pixel_converter_test.cpp
    LIBS radiance_colour_ocio)
endif()
