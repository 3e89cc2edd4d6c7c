# SPDX-License-Identifier: Apache-2.0
# Cross build for 64-bit Arm Linux with Debian's cross compiler (g++-aarch64-linux-gnu). What the
# build runs of its own programs (GoogleTest's discovery) and what ctest runs goes through
# qemu-aarch64 (qemu-user), with the cross root as the root its dynamic loader and libraries are
# taken from, so no binfmt registration is needed:
#   cmake -S . -B build-aarch64 -G Ninja \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-aarch64-linux-gnu.cmake -DRADIANCE_UNIT_TESTS_ONLY=ON \
#     -DRADIANCE_BUILD_PLUGIN=OFF -DRADIANCE_GTEST_SOURCE_DIR=/usr/src/googletest
#   cmake --build build-aarch64 && ctest --test-dir build-aarch64 -L unit
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(radiance_cross_triple aarch64-linux-gnu)
# Debian's cross packages put the target's headers and libraries here, and the cross compiler
# looks there by itself (so no CMAKE_SYSROOT, which would expect a whole /usr below it).
set(radiance_cross_root /usr/${radiance_cross_triple})
set(CMAKE_C_COMPILER ${radiance_cross_triple}-gcc)
set(CMAKE_CXX_COMPILER ${radiance_cross_triple}-g++)

# Libraries, headers and CMake packages of the target only; programs (ninja, python, qemu) of the
# build machine. Debian's arm64 multiarch packages, when installed, live in the usual /usr.
set(CMAKE_FIND_ROOT_PATH ${radiance_cross_root})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Header-only packages of the build machine serve the target as they are: CLI11 and nlohmann-json
# (radiance-io's), through a root of links that holds them and nothing else, so the search still
# finds none of the build machine's x86-64 libraries.
set(radiance_cross_headers ${CMAKE_BINARY_DIR}/cross-header-packages)
foreach(entry include/CLI include/nlohmann share/cmake/CLI11 share/cmake/nlohmann_json)
  if(EXISTS /usr/${entry} AND NOT EXISTS ${radiance_cross_headers}/usr/${entry})
    get_filename_component(radiance_parent ${radiance_cross_headers}/usr/${entry} DIRECTORY)
    file(MAKE_DIRECTORY ${radiance_parent})
    file(CREATE_LINK /usr/${entry} ${radiance_cross_headers}/usr/${entry} SYMBOLIC)
  endif()
endforeach()
list(APPEND CMAKE_FIND_ROOT_PATH ${radiance_cross_headers})
# pkg-config would otherwise offer the build machine's x86-64 libraries (OpenColorIO).
set(ENV{PKG_CONFIG_PATH} "")
set(ENV{PKG_CONFIG_LIBDIR}
    "/usr/lib/${radiance_cross_triple}/pkgconfig:${radiance_cross_root}/lib/pkgconfig")

find_program(radiance_qemu qemu-${CMAKE_SYSTEM_PROCESSOR} REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${radiance_qemu} -L ${radiance_cross_root})
