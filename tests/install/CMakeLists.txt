# SPDX-License-Identifier: Apache-2.0
# The product as a user gets it (label "install"): the version everywhere it is shown, then the
# tree `cmake --install` makes (installed once into a scratch prefix by install_tree, which the
# other tests need) used from outside: its headers alone, CMake and pkg-config consumers, a
# FetchContent parent, stock OIIO with the installed plugin, the .deb. The tests that face OIIO
# (and the install they need) also carry the label oiio, so they run for every OIIO version.
set(asan_env "RADIANCE_ASAN_RUNTIME=${RADIANCE_ASAN_RUNTIME}")
set(plugin_args)
if(TARGET radiance_imageio)
  set(plugin_args --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>)
endif()
radiance_test(install_version LABELS install oiio
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_version.py
          --source-dir ${PROJECT_SOURCE_DIR} --radiance-io $<TARGET_FILE:radiance-io>
          ${plugin_args}
  ENVIRONMENT ${asan_env})

if(NOT RADIANCE_INSTALL)
  return()
endif()
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
get_property(rooms GLOBAL PROPERTY RADIANCE_ROOMS)
string(REPLACE ";" "," rooms "${rooms}")
set(tree_args)
if(TARGET radiance_colour_ocio)
  list(APPEND tree_args --ocio)
endif()
if(TARGET radiance_imageio)
  list(APPEND tree_args --plugin-dir ${RADIANCE_PLUGIN_INSTALL_DIR})
endif()
if(TARGET radiance-io-manual)
  list(APPEND tree_args --manual ${CMAKE_INSTALL_MANDIR}/man1/radiance-io.1.gz)
endif()
radiance_test(install_tree LABELS install oiio
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_install_tree.py
          --cmake ${CMAKE_COMMAND} --build-dir ${PROJECT_BINARY_DIR}
          --source-dir ${PROJECT_SOURCE_DIR}
          --prefix ${prefix} --libdir ${CMAKE_INSTALL_LIBDIR} --rooms "${rooms}" ${tree_args}
  ENVIRONMENT ${asan_env})
set_tests_properties(install_tree PROPERTIES FIXTURES_SETUP install_prefix)

radiance_test(install_headers LABELS install
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_headers.py
          --cxx ${CMAKE_CXX_COMPILER} --prefix ${prefix})
set_tests_properties(install_headers PROPERTIES FIXTURES_REQUIRED install_prefix)

string(REPLACE ";" " " consumer_flags "${RADIANCE_SANITIZER_FLAGS}")
set(kinds cmake-static cmake-shared pkg-config)
if(NOT RADIANCE_SANITIZE)  # it compiles the library itself: a sanitizer build would repeat it
  list(APPEND kinds subproject)
endif()
foreach(kind IN LISTS kinds)
  radiance_test(install_consumer_${kind} LABELS install
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_consumers.py
            --kind ${kind} --prefix ${prefix} --libdir ${CMAKE_INSTALL_LIBDIR}
            --source-dir ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/consumer-${kind}
            --cmake ${CMAKE_COMMAND} --cxx ${CMAKE_CXX_COMPILER} --generator ${CMAKE_GENERATOR}
            "--cxx-flags=${consumer_flags}" "--launcher=${CMAKE_CXX_COMPILER_LAUNCHER}"
    ENVIRONMENT ${asan_env})
  if(NOT kind STREQUAL "subproject")
    set_tests_properties(install_consumer_${kind} PROPERTIES FIXTURES_REQUIRED install_prefix)
  endif()
endforeach()

# The .deb, from the normal build only: a package of sanitizer builds is of no use.
if(TARGET radiance_imageio AND NOT RADIANCE_SANITIZE)
  radiance_test(install_deb LABELS install
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.py
            --build-dir ${PROJECT_BINARY_DIR} --cpack ${CMAKE_CPACK_COMMAND}
            --work ${CMAKE_CURRENT_BINARY_DIR}/deb --version ${PROJECT_VERSION}
            --plugin-dir ${RADIANCE_PLUGIN_INSTALL_DIR})
endif()

if(TARGET radiance_imageio)
  radiance_test(install_oiiotool LABELS install oiio
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_plugin.py
            --prefix ${prefix} --plugin-dir ${RADIANCE_PLUGIN_INSTALL_DIR}
            --work ${CMAKE_CURRENT_BINARY_DIR}/oiiotool --version ${PROJECT_VERSION}
    ENVIRONMENT ${asan_env})
  set_tests_properties(install_oiiotool PROPERTIES FIXTURES_REQUIRED install_prefix)
endif()
