# SPDX-License-Identifier: Apache-2.0
add_library(radiance_core STATIC
  status.cpp
  byte_io.cpp
  byte_cursor.cpp
  info_header.cpp
  header_variables.cpp
  view.cpp
)
target_include_directories(radiance_core PUBLIC ${PROJECT_SOURCE_DIR}/lib/include)
target_link_libraries(radiance_core PUBLIC Threads::Threads)
radiance_warnings(radiance_core)
