# SPDX-License-Identifier: Apache-2.0
# radiance/version.hpp is generated from project(VERSION), next to the other public headers.
set(RADIANCE_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${RADIANCE_GENERATED_INCLUDE_DIR}/radiance/version.hpp @ONLY)

add_library(radiance_core STATIC
  status.cpp
  byte_io.cpp
  byte_cursor.cpp
  info_header.cpp
  header_variables.cpp
  view.cpp
  version.cpp
)
target_include_directories(radiance_core PUBLIC ${PROJECT_SOURCE_DIR}/lib/include
                           ${RADIANCE_GENERATED_INCLUDE_DIR})
target_link_libraries(radiance_core PUBLIC Threads::Threads)
radiance_warnings(radiance_core)
