# SPDX-License-Identifier: Apache-2.0
# radiance_oiio_plugin_dir(<out> VERSION <OIIO version> [HINTS <dir>...])
#
# The default folder for radiance.imageio.so and its two helper libraries:
#   - OIIO's own plugin search path, when the OIIO built against has one (the "plugin_searchpath"
#     attribute, whose default is the PLUGIN_SEARCH_PATH OIIO was built with): taken from its CMake
#     package (OpenImageIO_PLUGIN_SEARCH_PATH) or else asked of that OIIO's own oiiotool, found by
#     walking up from HINTS (OIIO's CMake package folder, library folder or prefix). Inside OIIO's
#     prefix it is made relative to it, so an install into another prefix keeps the same layout;
#   - otherwise <libdir>/radiance-oiio/OpenImageIO-<major>.<minor>: the plugin ABI changes with
#     OIIO's minor version, so builds for several OIIO versions install side by side.
# Debian 12's OIIO 2.4.7 and the PyPI wheels of OIIO 3.0 and 3.2 have an empty search path: there
# OIIO finds the plugin only through OIIO_LIBRARY_PATH (or OPENIMAGEIO_PLUGIN_PATH from 2.6.5).
include_guard(GLOBAL)
include(GNUInstallDirs)

function(radiance_oiio_plugin_dir out)
  cmake_parse_arguments(P "" "VERSION" "HINTS" ${ARGN})
  string(REGEX MATCH "^[0-9]+\\.[0-9]+" major_minor "${P_VERSION}")
  set(fallback "${CMAKE_INSTALL_LIBDIR}/radiance-oiio/OpenImageIO-${major_minor}")

  # OIIO's prefix: the first folder above a hint that has bin/oiiotool.
  set(oiio_prefix "")
  foreach(hint IN LISTS P_HINTS)
    get_filename_component(dir "${hint}" ABSOLUTE)
    while(dir AND NOT dir STREQUAL "/" AND NOT oiio_prefix)
      if(EXISTS "${dir}/bin/oiiotool")
        set(oiio_prefix "${dir}")
      endif()
      get_filename_component(dir "${dir}" DIRECTORY)
    endwhile()
  endforeach()

  set(search_path "")
  if(DEFINED OpenImageIO_PLUGIN_SEARCH_PATH)
    set(search_path "${OpenImageIO_PLUGIN_SEARCH_PATH}")
  elseif(oiio_prefix AND NOT CMAKE_CROSSCOMPILING)
    # The query runs without the caller's OPENIMAGEIO_OPTIONS, which could override the default.
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env --unset=OPENIMAGEIO_OPTIONS "${oiio_prefix}/bin/oiiotool"
              --echo "{getattribute(version)}|{getattribute(plugin_searchpath)}"
      OUTPUT_VARIABLE answer ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE failed TIMEOUT 30)
    # Only the oiiotool of the same minor version speaks for this OIIO.
    if(NOT failed AND answer MATCHES "^${major_minor}[.0-9]*\\|(.*)$")
      set(search_path "${CMAKE_MATCH_1}")
    endif()
  endif()
  string(REPLACE ":" ";" search_path "${search_path}")
  list(FILTER search_path EXCLUDE REGEX "^$")
  if(NOT search_path)
    set(${out} "${fallback}" PARENT_SCOPE)
    return()
  endif()
  list(GET search_path 0 first)
  string(LENGTH "${oiio_prefix}/" prefix_length)
  string(SUBSTRING "${first}" 0 ${prefix_length} head)
  if(oiio_prefix AND head STREQUAL "${oiio_prefix}/")
    string(SUBSTRING "${first}" ${prefix_length} -1 first)
  endif()
  message(STATUS "radiance plugin: OpenImageIO ${P_VERSION} searches ${first} for plugins")
  set(${out} "${first}" PARENT_SCOPE)
endfunction()
