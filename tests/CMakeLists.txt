# SPDX-License-Identifier: Apache-2.0
# Tests mirror the rooms: tests/unit/<room> (GoogleTest), tests/radiance (cross-checks against
# Radiance's own tools), tests/oiio (the plugin in OpenImageIO's tools), tests/fuzz.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the read-only shared material lives; tests that need it skip cleanly when it is absent.
set(RADIANCE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")
# The Python with pyradiance and numpy that scripts/test.sh prepares.
set(RADIANCE_PYTHON "python3" CACHE FILEPATH "Python interpreter with pyradiance and numpy")

# radiance_unit_test(name sources... LIBS libs...)
function(radiance_unit_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RADIANCE_SHARED_DIR="${RADIANCE_SHARED_DIR}")
  radiance_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RADIANCE_SHARED_DIR=${RADIANCE_SHARED_DIR}")
endfunction()

foreach(dir unit/core unit/picture unit/octree unit/colour radiance oiio fuzz hostile numeric bench stress colour
            install)
  add_subdirectory(${dir})
endforeach()
