# SPDX-License-Identifier: Apache-2.0
# Radiance's colour spaces in OpenColorIO: config generation and pixel conversion.
# Optional: without OpenColorIO the rest of the library builds and this target does not exist.
find_package(OpenColorIO CONFIG QUIET)
if(TARGET OpenColorIO::OpenColorIO)
  set(radiance_ocio_library OpenColorIO::OpenColorIO)
else()
  # Debian 12 installs OpenColorIOConfig.cmake where find_package does not look; use pkg-config.
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(RADIANCE_OCIO QUIET IMPORTED_TARGET OpenColorIO>=2.1)
  endif()
  if(NOT RADIANCE_OCIO_FOUND)
    message(STATUS "OpenColorIO not found: radiance_colour_ocio and radiance-io ocio-config skipped")
    return()
  endif()
  set(radiance_ocio_library PkgConfig::RADIANCE_OCIO)
endif()

# The installed package finds OpenColorIO the same way for the static library's users.
set_property(GLOBAL PROPERTY RADIANCE_OCIO_LIBRARY ${radiance_ocio_library})
radiance_add_room(colour_ocio
  SOURCES
    ocio_colour_space.cpp
    ocio_config_generator.cpp
    pixel_converter.cpp
  ROOMS colour
  PRIVATE_LIBS ${radiance_ocio_library})
