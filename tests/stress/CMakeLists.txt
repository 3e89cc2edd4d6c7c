# SPDX-License-Identifier: Apache-2.0
# Exhaustive sweeps of the pixel codec against the independent reference in
# tests/unit/picture/independent_rgbe.hpp. A CI-sized subset of each runs in the normal suite; the
# full sweeps (all 2^32 RGBE patterns in both decode modes, all 2^32 float patterns through the
# encoder) are registered only with -DRADIANCE_STRESS_TESTS=ON and carry the label "stress", so
# `ctest -L stress` runs just them and `ctest -LE stress` leaves them out.
option(RADIANCE_STRESS_TESTS "Register the full 2^32 codec sweeps (minutes) with ctest" OFF)

foreach(sweep decode_sweep encode_sweep)
  add_executable(${sweep} ${sweep}.cpp)
  target_include_directories(${sweep} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/picture)
  target_link_libraries(${sweep} PRIVATE radiance_picture)
  radiance_warnings(${sweep})
endforeach()

# The CI subset: the exponents at the edges (black, denormal results, the normal boundary, 1.0,
# the top) with all 2^24 mantissa triples each, and every 4099th float pattern.
add_test(NAME codec_decode_sweep_subset COMMAND decode_sweep 0 1 2 9 10 11 128 129 254 255)
add_test(NAME codec_encode_sweep_subset COMMAND encode_sweep 4099)

if(RADIANCE_STRESS_TESTS)
  add_test(NAME stress_decode_sweep_all COMMAND decode_sweep)
  add_test(NAME stress_encode_sweep_all COMMAND encode_sweep)
  set_tests_properties(stress_decode_sweep_all stress_encode_sweep_all PROPERTIES
    LABELS stress TIMEOUT 3600)
endif()
