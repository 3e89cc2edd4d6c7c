# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.20)
# The version, here and nowhere else: radiance/version.hpp, radiance-io --version, the plugin's
# library version, the CMake and pkg-config packages and the .deb all take it from this line.
project(radiance_oiio VERSION 1.0.0 LANGUAGES CXX)

# As a subproject (add_subdirectory, FetchContent) only the library is built by default, and
# the parent's build type, tests and install are left alone.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(radiance_top_level ON)
else()
  set(radiance_top_level OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(radiance_top_level AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RADIANCE_WERROR "Treat compiler warnings as errors" OFF)
option(RADIANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RADIANCE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RADIANCE_BUILD_CLI "Build the radiance-io command" ${radiance_top_level})
option(RADIANCE_BUILD_PLUGIN "Build the OpenImageIO plugin" ${radiance_top_level})
option(RADIANCE_BUILD_TESTS "Build the tests" ${radiance_top_level})
# The unit tests need nothing outside the repository but GoogleTest: this is the test build for a
# machine without OpenImageIO, Radiance's programs or Google Benchmark, such as a cross build.
option(RADIANCE_UNIT_TESTS_ONLY "Of the tests, build only the unit tests (tests/unit)" OFF)
option(RADIANCE_SHARED_LIBS "Also build the shared libraries (radiance::<room>_shared)"
       ${radiance_top_level})
option(RADIANCE_INSTALL "Install rules and the radiance CMake and pkg-config packages"
       ${radiance_top_level})
if(RADIANCE_BUILD_TESTS AND NOT RADIANCE_BUILD_CLI)
  message(FATAL_ERROR "RADIANCE_BUILD_TESTS needs RADIANCE_BUILD_CLI: the tests run radiance-io")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RadianceWarnings)
include(RadianceSanitizers)
include(RadianceRooms)

# Compiled-in file names (debug information, __FILE__) name the source and build trees as ".",
# so nothing installed points back at either; it also lets ccache share objects between checkouts.
add_compile_options("-ffile-prefix-map=${PROJECT_SOURCE_DIR}=."
                    "-ffile-prefix-map=${PROJECT_BINARY_DIR}=.")

# GCC fuses a * b + c into one multiply-add, rounded once, wherever the target has the instruction:
# aarch64 always does, x86-64's baseline (and the AVX2 kernels' target) does not. Without fusing,
# colour matrices, band centres and header numbers come out the same to the bit on every machine.
add_compile_options(-ffp-contract=off)

find_package(Threads REQUIRED)

add_subdirectory(lib)
if(RADIANCE_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
if(RADIANCE_INSTALL)
  include(RadianceInstall)
  include(RadiancePackage)
endif()
if(RADIANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
