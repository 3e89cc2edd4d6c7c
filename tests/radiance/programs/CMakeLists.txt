# SPDX-License-Identifier: Apache-2.0
# Radiance's own layer tools (rcode_depth, rcode_norm, rcode_ident, vwright, rtpict, rxpict),
# which pyradiance does not carry, built from the shared folder's unmodified sources into the build
# folder by the test radiance_reference_tools (once; about 30 s). Tests that use them require the
# fixture radiance_reference_tools and find them in RADIANCE_REF_DIR.
set(RADIANCE_REF_DIR "${PROJECT_BINARY_DIR}/radiance-ref" CACHE INTERNAL
    "Where radiance_reference_tools builds Radiance's reference tools")
radiance_test(radiance_reference_tools LABELS radiance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_reference_tools.sh ${RADIANCE_SHARED_DIR}
          ${RADIANCE_REF_DIR}
  TIMEOUT 900)
set_tests_properties(radiance_reference_tools PROPERTIES FIXTURES_SETUP radiance_reference_tools)

# Running those programs and pyradiance's from GoogleTest tests, in scratch folders.
add_library(radiance_programs_support STATIC radiance_programs.cpp)
target_include_directories(radiance_programs_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
radiance_warnings(radiance_programs_support)

# A GoogleTest cross-check that runs Radiance's programs: one ctest test (so that it can wait for
# the tools), with what it needs to find them.
#   radiance_programs_test(name SOURCES file... LIBS target...)
function(radiance_programs_test name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES})
  target_link_libraries(${name} PRIVATE ${P_LIBS} radiance_programs_support radiance_test_support
                        GTest::gtest GTest::gtest_main)
  radiance_warnings(${name})
  radiance_test(${name} LABELS radiance
    COMMAND ${name}
    ENVIRONMENT "RADIANCE_REF_DIR=${RADIANCE_REF_DIR}" "RADIANCE_PYTHON=${RADIANCE_PYTHON}"
    TIMEOUT 600)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED radiance_reference_tools)
endfunction()
