# SPDX-License-Identifier: Apache-2.0
# One source file per subcommand, each listed once in main.cpp's command table.
add_executable(radiance-io
  main.cpp
  json_writer.cpp
  cmd_info.cpp
  cmd_decode.cpp
  cmd_encode.cpp
  cmd_colourspace.cpp
  cmd_colour_input.cpp
  cmd_octree_info.cpp
  cmd_octree_copy.cpp
)
target_link_libraries(radiance-io PRIVATE radiance_picture radiance_colour radiance_octree)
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

