# SPDX-License-Identifier: Apache-2.0
# One source file per subcommand, each listed once in main.cpp's command table. CLI11 parses the
# command line and nlohmann-json writes info --json; both are header-only (Debian's libcli11-dev
# and nlohmann-json3-dev), so nothing of them is installed or linked at run time.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.9 REQUIRED CONFIG)
add_executable(radiance-io
  main.cpp
  cmd_info.cpp
  cmd_decode.cpp
  cmd_encode.cpp
  cmd_colourspace.cpp
  cmd_colour_input.cpp
  cmd_octree_info.cpp
  cmd_octree_copy.cpp
  cmd_layer_info.cpp
  cmd_layer_decode.cpp
)
target_link_libraries(radiance-io PRIVATE radiance_picture radiance_colour radiance_octree
                      radiance_layers radiance_matrix CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET radiance_colour_ocio)
  target_sources(radiance-io PRIVATE cmd_colour_ocio_config.cpp)
  target_link_libraries(radiance-io PRIVATE radiance_colour_ocio)
  target_compile_definitions(radiance-io PRIVATE RADIANCE_HAVE_OCIO)
endif()
radiance_warnings(radiance-io)
if(NOT RADIANCE_INSTALL)
  return()
endif()
install(TARGETS radiance-io RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The manual page, made by help2man from what --help-all and --version print, so the usage text
# has one home. It runs the program, so a cross build goes without.
find_program(RADIANCE_HELP2MAN help2man)
if(RADIANCE_HELP2MAN AND NOT CMAKE_CROSSCOMPILING)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/radiance-io.1)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${RADIANCE_HELP2MAN} --no-info --help-option=--help-all --output ${page}
            --name "read, write and inspect Radiance pictures, octrees, render layers and matrices"
            $<TARGET_FILE:radiance-io>
    COMMAND gzip -9nf ${page}
    DEPENDS radiance-io VERBATIM)
  add_custom_target(radiance-io-manual ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: radiance-io gets no manual page")
endif()
