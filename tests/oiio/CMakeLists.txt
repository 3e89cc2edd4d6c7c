# SPDX-License-Identifier: Apache-2.0
# The plugin inside OpenImageIO: a C++ API test, and Python checks that run OIIO's own tools
# (oiiotool, iinfo, iconvert, idiff) against Radiance's (rpict, pvalue, getinfo, pflip, protate).
if(NOT TARGET radiance_imageio)
  return()
endif()

radiance_gtest(plugin_api_test LABELS oiio SOURCES plugin_api_test.cpp LIBS radiance_oiio)

add_executable(oiio_pixels oiio_pixels.cpp)
target_link_libraries(oiio_pixels PRIVATE radiance_oiio)  # for OIIO; it never registers
radiance_warnings(oiio_pixels)

# Stock OIIO tools do not carry the sanitizer runtime, which must come first in a process that
# loads an instrumented plugin: the checks put it at the front of LD_PRELOAD.
set(asan_runtime "")
if(RADIANCE_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

add_executable(oiio_which oiio_which.cpp)
target_link_libraries(oiio_which PRIVATE radiance_oiio)  # registers only with --register
radiance_warnings(oiio_which)

foreach(check metadata pixels exr_roundtrip openexr_corpus orientation tools repeated_roundtrip
              precedence python_module limits channels primaries_on_write)
  radiance_test(oiio_${check} LABELS oiio
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
            --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>
            --preload $<TARGET_FILE:radiance_oiio_preload>
            --pixels $<TARGET_FILE:oiio_pixels> --which $<TARGET_FILE:oiio_which>
    ENVIRONMENT "RADIANCE_ASAN_RUNTIME=${asan_runtime}")
endforeach()

# Other writers' habits, also through the CLI, which the check runs as RADIANCE_IO.
radiance_test(oiio_real_world LABELS oiio
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_real_world.py
          --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>
          --preload $<TARGET_FILE:radiance_oiio_preload>
          --pixels $<TARGET_FILE:oiio_pixels> --which $<TARGET_FILE:oiio_which>
  ENVIRONMENT "RADIANCE_ASAN_RUNTIME=${asan_runtime};RADIANCE_IO=$<TARGET_FILE:radiance-io>")

# A build for another OIIO than the one on PATH (the 3.x builds): that OIIO must not take this
# plugin in silence.
get_property(oiio_version GLOBAL PROPERTY RADIANCE_OIIO_VERSION)
if(oiio_version VERSION_GREATER_EQUAL 2.5)
  radiance_test(oiio_abi_mismatch LABELS oiio
    COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_abi_mismatch.py)
endif()

# The plugin in a host's process: files changed under open inputs and caches, thread counts.
radiance_gtest(host_safety_test LABELS oiio SOURCES host_safety_test.cpp LIBS radiance_oiio)

# Eight threads reading 300 pictures through a small ImageCache, against Radiance's decodes.
add_executable(imagecache_load imagecache_load.cpp)
target_link_libraries(imagecache_load PRIVATE radiance_oiio)
radiance_warnings(imagecache_load)
radiance_test(oiio_imagecache_load LABELS oiio
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_imagecache_load.py
          --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>
          --loader $<TARGET_FILE:imagecache_load>)

# Render layers and matrices through OIIO against Radiance's decoders (the reference tools).
radiance_test(oiio_layers LABELS oiio
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>
          --preload $<TARGET_FILE:radiance_oiio_preload>
          --pixels $<TARGET_FILE:oiio_pixels> --which $<TARGET_FILE:oiio_which>
  ENVIRONMENT "RADIANCE_ASAN_RUNTIME=${asan_runtime}" "RADIANCE_REF_DIR=${RADIANCE_REF_DIR}"
  TIMEOUT 600)
set_tests_properties(oiio_layers PROPERTIES FIXTURES_REQUIRED radiance_reference_tools)
