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
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "RADIANCE_ASAN_RUNTIME=${RADIANCE_ASAN_RUNTIME}")
set(colour_checks shipped_config oiiotool_matrices ra_xyze aces_extension plugin_colour read_hint)
# OCIO's built-in configs exist in OIIO 2.5 and later (the 3.x wheels); Debian's 2.4 has none.
get_property(oiio_version GLOBAL PROPERTY RADIANCE_OIIO_VERSION)
if(oiio_version AND oiio_version VERSION_GREATER_EQUAL 2.5)
  list(APPEND colour_checks builtin_configs)
endif()
foreach(check ${colour_checks})
  # Those that run OpenImageIO also run on every OIIO version the test command builds for.
  set(labels colour oiio)
  if(check STREQUAL "shipped_config")
    set(labels colour)
  endif()
  radiance_test(colour_${check} LABELS ${labels}
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
    ENVIRONMENT ${radiance_colour_env})
endforeach()
