# SPDX-License-Identifier: Apache-2.0
# Cross-checks against Radiance 6.0a's own programs (pvalue, getinfo, rpict, rtrace, pflip,
# protate, ra_xyze, ra_rgbe, rmtxop) and of the radiance-io command's contract, run by
# ${RADIANCE_PYTHON}, which must have pyradiance and numpy. Each check exits 77 (skipped) with a
# message when pyradiance, numpy or, where needed, the shared corpus is missing. Each prints how
# many files and values it covered.
set(RADIANCE_CROSS_CHECKS
  check_corpus_decode
  check_rendered_decode
  check_encode_identical
  check_tools_read_ours
  check_all_patterns_pvalue
  check_damaged_agree
  check_handmade_rle
  check_cli_contract
)
foreach(check ${RADIANCE_CROSS_CHECKS})
  string(REPLACE "check_" "radiance_" test_name "${check}")
  add_test(NAME ${test_name}
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${check}.py
            --radiance-io $<TARGET_FILE:radiance-io> --shared ${RADIANCE_SHARED_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test_name} PROPERTIES
    SKIP_RETURN_CODE 77
    LABELS radiance
    ENVIRONMENT "RADIANCE_SHARED_DIR=${RADIANCE_SHARED_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()

add_subdirectory(octree)
