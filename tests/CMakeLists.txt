# SPDX-License-Identifier: Apache-2.0
# Tests mirror the rooms: tests/unit/<room> (GoogleTest), tests/radiance (cross-checks against
# Radiance's own tools), tests/oiio (the plugin in OpenImageIO's tools), tests/colour, tests/hostile,
# tests/numeric, tests/fuzz, tests/stress, tests/bench, tests/install. tests/README.md says how to
# add a test.
#
# Every test is registered through radiance_gtest() or radiance_test() below, which require a
# label from RADIANCE_TEST_LABELS; the test tests_are_labelled (end of this file) fails if any test
# got past them without one.
# GoogleTest: the installed one, or one built here from its sources (Debian's googletest package
# has them in /usr/src/googletest), which is how a cross build gets one for its target.
set(RADIANCE_GTEST_SOURCE_DIR "" CACHE PATH
    "Build GoogleTest from this source tree instead of finding an installed one")
if(RADIANCE_GTEST_SOURCE_DIR)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  # Its own targets define GTest::gtest and GTest::gtest_main, the names find_package gives.
  add_subdirectory(${RADIANCE_GTEST_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/googletest
                   EXCLUDE_FROM_ALL)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Where the read-only shared material lives (corpus, OCIO configs, specs, reference tools).
set(RADIANCE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")
# The Python with pyradiance and numpy that scripts/test.sh prepares.
set(RADIANCE_PYTHON "python3" CACHE FILEPATH "Python interpreter with pyradiance and numpy")
# The one switch for the long sweeps: off, they are not registered at all.
option(RADIANCE_STRESS_TESTS "Register the exhaustive sweeps (label stress; hours) with ctest" OFF)

# The groups, as README.md lists them. A test may carry several (a radiance cross-check of octrees
# is "radiance;octree").
set(RADIANCE_TEST_LABELS unit radiance oiio colour hostile numeric fuzz octree bench stress
                         install)

# What every test finds in its environment. Strictness (CI, RADIANCE_STRICT) comes from the
# environment ctest runs in and is not fixed here.
# The OIIO the build is for, with its tools and Python module (plugin/CMakeLists.txt): a test
# labelled oiio runs against each OIIO the test command builds for (tests/oiio/README.md).
get_property(radiance_oiio_environment GLOBAL PROPERTY RADIANCE_OIIO_TEST_ENVIRONMENT)
set(RADIANCE_TEST_ENVIRONMENT
  "RADIANCE_SHARED_DIR=${RADIANCE_SHARED_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  ${radiance_oiio_environment})

# The C++ side of strictness and the shared folder (tests/support/test_support.hpp), and the one
# RGBE reference of every C++ test (tests/support/rgbe_reference.hpp).
add_library(radiance_test_support STATIC support/test_support.cpp support/rgbe_reference.cpp)
target_include_directories(radiance_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(radiance_test_support PRIVATE
  RADIANCE_SHARED_DIR="${RADIANCE_SHARED_DIR}")
radiance_warnings(radiance_test_support)

# The start of both helpers: the arguments parsed into T_*, the labels checked, and a return from
# the helper for a stress test while RADIANCE_STRESS_TESTS is off. A macro, so that return() leaves
# the helper that uses it.
macro(radiance_test_arguments name one_value multi_value required)
  cmake_parse_arguments(T "" "${one_value}" "LABELS;${multi_value}" ${ARGN})
  if(T_UNPARSED_ARGUMENTS OR NOT T_${required})
    message(FATAL_ERROR "test ${name}: expected LABELS, ${required} and the options of "
                        "${CMAKE_CURRENT_FUNCTION}, got \"${T_UNPARSED_ARGUMENTS}\"")
  endif()
  if(NOT T_LABELS)
    message(FATAL_ERROR "test ${name}: LABELS is required (one of ${RADIANCE_TEST_LABELS})")
  endif()
  foreach(label ${T_LABELS})
    if(NOT label IN_LIST RADIANCE_TEST_LABELS)
      message(FATAL_ERROR "test ${name}: label \"${label}\" is not one of "
                          "${RADIANCE_TEST_LABELS} (add new groups there and to README.md)")
    endif()
  endforeach()
  if("stress" IN_LIST T_LABELS AND NOT RADIANCE_STRESS_TESTS)
    return()
  endif()
endmacro()

# A GoogleTest executable, each of its tests a ctest test:
#   radiance_gtest(name LABELS label... SOURCES file... [LIBS target...] [TIMEOUT seconds])
function(radiance_gtest name)
  radiance_test_arguments(${name} "TIMEOUT" "SOURCES;LIBS" SOURCES ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} radiance_test_support GTest::gtest
                        GTest::gtest_main)
  radiance_warnings(${name})
  set(timeout)
  if(T_TIMEOUT)
    set(timeout PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_LIST ${name}_TESTS ${timeout})
  # gtest_discover_tests's PROPERTIES loses the ';' of list values (several labels, several
  # variables) on the way through its generated script, so the labels and the environment are set
  # by a file of our own that ctest reads after the discovered list.
  set(properties_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(WRITE "${properties_file}"
       "foreach(test IN LISTS ${name}_TESTS)\n"
       "  set_tests_properties(\"\${test}\" PROPERTIES LABELS [==[${T_LABELS}]==]\n"
       "                      ENVIRONMENT [==[${RADIANCE_TEST_ENVIRONMENT}]==])\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties_file}")
endfunction()

# Any other test: a command (a Python check, a shell script, a program).
#   radiance_test(name LABELS label... COMMAND command args... [ENVIRONMENT VAR=value...]
#                 [WORKING_DIRECTORY dir] [TIMEOUT seconds])
# Exit status 77 counts as skipped; only the missing-reference helpers use it, and they fail
# instead in strict mode.
function(radiance_test name)
  radiance_test_arguments(${name} "WORKING_DIRECTORY;TIMEOUT" "COMMAND;ENVIRONMENT" COMMAND ${ARGN})
  set(where)
  if(T_WORKING_DIRECTORY)
    set(where WORKING_DIRECTORY ${T_WORKING_DIRECTORY})
  endif()
  add_test(NAME ${name} COMMAND ${T_COMMAND} ${where})
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    SKIP_RETURN_CODE 77
    ENVIRONMENT "${RADIANCE_TEST_ENVIRONMENT};${T_ENVIRONMENT}")
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

set(radiance_test_dirs unit/core unit/picture unit/octree unit/colour unit/layers unit/matrix
                       unit/cli)
if(NOT RADIANCE_UNIT_TESTS_ONLY)
  list(APPEND radiance_test_dirs radiance oiio fuzz hostile numeric bench stress colour install)
endif()
foreach(dir ${radiance_test_dirs})
  add_subdirectory(${dir})
endforeach()

# Every registered test, discovered GoogleTest cases included, carries a label from the list: a
# test of the registry itself, so one registered around the helpers fails the suite.
radiance_test(tests_are_labelled LABELS unit
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/support/check_test_labels.py
          ${PROJECT_BINARY_DIR} ${RADIANCE_TEST_LABELS})
