# SPDX-License-Identifier: Apache-2.0
# Exhaustive sweeps of the pixel codec against the tests' RGBE reference in
# tests/support/rgbe_reference.hpp. A CI-sized subset of each runs in the normal suite
# (label numeric); the full sweeps (all 2^32 RGBE patterns in both decode modes, all 2^32 float
# patterns through the encoder) carry the label stress and are registered only with
# -DRADIANCE_STRESS_TESTS=ON.
foreach(sweep decode_sweep encode_sweep)
  add_executable(${sweep} ${sweep}.cpp)
  target_link_libraries(${sweep} PRIVATE radiance_picture radiance_test_support)
  radiance_warnings(${sweep})
endforeach()

# The CI subset: the exponents at the edges (black, denormal results, the normal boundary, 1.0,
# the top) with all 2^24 mantissa triples each, and every 4099th float pattern.
radiance_test(codec_decode_sweep_subset LABELS numeric
  COMMAND decode_sweep 0 1 2 9 10 11 128 129 254 255)
radiance_test(codec_encode_sweep_subset LABELS numeric COMMAND encode_sweep 4099)

radiance_test(stress_decode_sweep_all LABELS stress TIMEOUT 3600 COMMAND decode_sweep)
radiance_test(stress_encode_sweep_all LABELS stress TIMEOUT 3600 COMMAND encode_sweep)
