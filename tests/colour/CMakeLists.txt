# SPDX-License-Identifier: Apache-2.0
# Colour tool tests: oiiotool with the shipped OCIO config against Radiance's ra_xyze and against
# matrices computed independently in Python. They need radiance-io's ocio-config (OpenColorIO).
if(NOT TARGET radiance_colour_ocio)
  message(STATUS "colour tool tests skipped: radiance_colour_ocio is not built")
  return()
endif()

set(radiance_colour_env
  "RADIANCE_IO=$<TARGET_FILE:radiance-io>"
  "RADIANCE_SHIPPED_OCIO=${PROJECT_SOURCE_DIR}/plugin/ocio/radiance.ocio"
  "RADIANCE_PLUGIN_DIR=${PROJECT_BINARY_DIR}/plugin"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "RADIANCE_ASAN_RUNTIME=${RADIANCE_ASAN_RUNTIME}")
foreach(check shipped_config oiiotool_matrices ra_xyze aces_extension plugin_colour read_hint)
  radiance_test(colour_${check} LABELS colour
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
    ENVIRONMENT ${radiance_colour_env})
endforeach()
