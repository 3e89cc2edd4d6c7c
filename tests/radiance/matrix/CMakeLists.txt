# SPDX-License-Identifier: Apache-2.0
# Matrices against rmtxop, on matrices and pictures made at test time.
radiance_programs_test(radiance_matrix_crosscheck
  SOURCES matrix_crosscheck_test.cpp
  LIBS radiance_matrix)
