# SPDX-License-Identifier: Apache-2.0
# Octree cross-checks against Radiance's oconv, getinfo and rpict (skip, code 77, without them).
foreach(check check_octrees_with_oconv check_damaged_octrees)
  add_test(NAME radiance_${check}
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${check}.py
            --radiance-io $<TARGET_FILE:radiance-io> --shared ${RADIANCE_SHARED_DIR})
  set_tests_properties(radiance_${check} PROPERTIES SKIP_RETURN_CODE 77 LABELS "radiance;octree")
endforeach()
