# SPDX-License-Identifier: Apache-2.0
# Octree cross-checks against Radiance's oconv, getinfo and rpict.
foreach(check check_octrees_with_oconv check_damaged_octrees)
  radiance_test(radiance_${check} LABELS radiance octree
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${check}.py
            --radiance-io $<TARGET_FILE:radiance-io> --shared ${RADIANCE_SHARED_DIR})
endforeach()
