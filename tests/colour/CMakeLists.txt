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
set(colour_checks shipped_config exported_config oiiotool_matrices ra_xyze aces_extension
    plugin_colour read_hint spectral_exr)
# The plugin converts with the host's OpenColorIO, built-in configs included, from OIIO 3.0 on (the
# wheels' OCIO 2.4 and 2.5 have them); Debian's OIIO 2.4 and OCIO 2.1 have none.
get_property(oiio_version GLOBAL PROPERTY RADIANCE_OIIO_VERSION)
if(oiio_version AND oiio_version VERSION_GREATER_EQUAL 3.0)
  list(APPEND colour_checks builtin_configs)
endif()
foreach(check ${colour_checks})
  # Those that run OpenImageIO also run on every OIIO version the test command builds for.
  set(labels colour oiio)
  if(check STREQUAL "shipped_config" OR check STREQUAL "exported_config")
    set(labels colour)
  endif()
  radiance_test(colour_${check} LABELS ${labels}
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
    ENVIRONMENT ${radiance_colour_env})
endforeach()
