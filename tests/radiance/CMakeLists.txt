# SPDX-License-Identifier: Apache-2.0
# Cross-checks against Radiance 6.0a's own programs (pvalue, getinfo, rpict, rtrace, pflip,
# protate, ra_xyze, ra_rgbe, rmtxop) and of the radiance-io command's contract, run by
# ${RADIANCE_PYTHON}, which must have pyradiance and numpy. Without them, or without the shared
# corpus where a check needs it, a check skips with a message (fails in strict mode). Each prints
# how many files and values it covered.
foreach(check
    check_corpus_decode
    check_rendered_decode
    check_encode_identical
    check_tools_read_ours
    check_all_patterns_pvalue
    check_damaged_agree
    check_handmade_rle
    check_cli_contract
    check_cli_file_change)
  string(REPLACE "check_" "radiance_" test_name "${check}")
  radiance_test(${test_name} LABELS radiance
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${check}.py
            --radiance-io $<TARGET_FILE:radiance-io> --shared ${RADIANCE_SHARED_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

add_subdirectory(octree)
add_subdirectory(programs)
add_subdirectory(layers)
add_subdirectory(matrix)

# radiance-io on render layers and matrices, against the reference tools built by the test
# radiance_reference_tools (and rmtxop).
radiance_test(radiance_cli_layers LABELS radiance
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_layers.py
          --radiance-io $<TARGET_FILE:radiance-io> --shared ${RADIANCE_SHARED_DIR}
  ENVIRONMENT "RADIANCE_REF_DIR=${RADIANCE_REF_DIR}"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(radiance_cli_layers PROPERTIES FIXTURES_REQUIRED radiance_reference_tools)
