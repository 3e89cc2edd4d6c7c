# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.20)
project(radiance_oiio VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RADIANCE_WERROR "Treat compiler warnings as errors" OFF)
option(RADIANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RADIANCE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RADIANCE_BUILD_PLUGIN "Build the OpenImageIO plugin" ON)
option(RADIANCE_BUILD_TESTS "Build the tests" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RadianceWarnings)
include(RadianceSanitizers)

find_package(Threads REQUIRED)

add_subdirectory(lib)
if(RADIANCE_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
if(RADIANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
