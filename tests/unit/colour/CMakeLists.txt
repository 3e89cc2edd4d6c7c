radiance_unit_test(colour_unit_tests colour_matrix_test.cpp colour_space_test.cpp
  LIBS radiance_colour)
