# SPDX-License-Identifier: Apache-2.0
# A separate project that uses radiance the three ways a user can:
#   RADIANCE_FROM=package      find_package(radiance CONFIG REQUIRED) on an install prefix
#                              (CMAKE_PREFIX_PATH); RADIANCE_VARIANT "" (static) or "_shared"
#   RADIANCE_FROM=subproject   FetchContent from RADIANCE_SOURCE_DIR, as a parent project would
cmake_minimum_required(VERSION 3.20)
project(radiance_consumer LANGUAGES CXX)
set(RADIANCE_FROM "package" CACHE STRING "package or subproject")
set(RADIANCE_VARIANT "" CACHE STRING "\"\" or _shared (package only)")

if(RADIANCE_FROM STREQUAL "package")
  find_package(radiance 1.0 CONFIG REQUIRED COMPONENTS picture octree)
  message(STATUS "radiance ${radiance_VERSION} from ${radiance_DIR}")
else()
  include(FetchContent)
  FetchContent_Declare(radiance SOURCE_DIR "${RADIANCE_SOURCE_DIR}")
  FetchContent_MakeAvailable(radiance)
  foreach(option RADIANCE_BUILD_TESTS RADIANCE_BUILD_PLUGIN RADIANCE_BUILD_CLI RADIANCE_INSTALL)
    if(${option})
      message(FATAL_ERROR "${option} is on in a subproject build")
    endif()
  endforeach()
endif()

add_executable(read_files read_files.cpp)
target_link_libraries(read_files PRIVATE radiance::picture${RADIANCE_VARIANT}
                      radiance::octree${RADIANCE_VARIANT})
