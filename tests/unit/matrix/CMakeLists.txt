# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_matrix, with expectations written out from the format spec; the
# comparisons with rmtxop are in tests/radiance/matrix.
radiance_gtest(matrix_unit_tests LABELS unit
  SOURCES matrix_test.cpp
  LIBS radiance_matrix)
