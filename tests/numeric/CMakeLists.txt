# SPDX-License-Identifier: Apache-2.0
# Numerical stability: the pixel codec against the tests' exact RGBE reference
# (tests/support/rgbe_reference.hpp) over the special float classes
# and a sampled subset of all 2^32 patterns (default run), all 2^32 patterns (label `stress`,
# registered only with RADIANCE_STRESS_TESTS), threaded versus single-threaded identity, and the
# numbers in headers.
add_library(radiance_numeric_checks STATIC pixel_checks.cpp float_patterns.cpp)
target_link_libraries(radiance_numeric_checks PUBLIC radiance_picture radiance_test_support)
radiance_warnings(radiance_numeric_checks)

radiance_gtest(numeric_pixel_test LABELS numeric
  SOURCES pixel_properties_test.cpp LIBS radiance_numeric_checks)
radiance_gtest(numeric_threads_test LABELS numeric
  SOURCES threaded_identity_test.cpp LIBS radiance_numeric_checks)
radiance_gtest(numeric_header_test LABELS numeric
  SOURCES header_numbers_test.cpp LIBS radiance_core)
radiance_gtest(numeric_full_sweep_test LABELS stress TIMEOUT 14400
  SOURCES full_sweep_test.cpp LIBS radiance_numeric_checks)
