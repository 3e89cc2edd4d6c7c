# SPDX-License-Identifier: Apache-2.0
# Numerical stability: the pixel codec against an exact reference over the special float classes
# and a sampled subset of all 2^32 patterns (default run), all 2^32 patterns (label `stress`),
# threaded versus single-threaded identity, and the numbers in headers.
add_library(radiance_numeric_reference STATIC exact_rgbe.cpp float_patterns.cpp)
target_link_libraries(radiance_numeric_reference PUBLIC radiance_picture)
radiance_warnings(radiance_numeric_reference)

radiance_unit_test(numeric_pixel_test pixel_properties_test.cpp LIBS radiance_numeric_reference)
radiance_unit_test(numeric_threads_test threaded_identity_test.cpp LIBS radiance_numeric_reference)
radiance_unit_test(numeric_header_test header_numbers_test.cpp LIBS radiance_core)

add_executable(numeric_full_sweep_test full_sweep_test.cpp)
target_link_libraries(numeric_full_sweep_test PRIVATE radiance_numeric_reference GTest::gtest
                      GTest::gtest_main)
radiance_warnings(numeric_full_sweep_test)
gtest_discover_tests(numeric_full_sweep_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS stress TIMEOUT 14400)
