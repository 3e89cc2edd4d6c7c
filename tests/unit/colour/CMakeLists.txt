# SPDX-License-Identifier: Apache-2.0
radiance_unit_test(colour_unit_tests colour_matrix_test.cpp colour_space_test.cpp
  LIBS radiance_colour)
if(TARGET radiance_colour_ocio)
  radiance_unit_test(colour_ocio_unit_tests pixel_converter_test.cpp LIBS radiance_colour_ocio)
endif()
