# SPDX-License-Identifier: Apache-2.0
# The benchmark (issue 4): radiance-bench times one path per process; bench_driver.py prepares the
# inputs, interleaves the peers and writes the report. scripts/bench.sh is the single command. Here
# ctest only checks that a tiny quick run still works (label "bench"); nothing asserts a time.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(BENCH_OIIO QUIET IMPORTED_TARGET OpenImageIO)
endif()
if(NOT BENCH_OIIO_FOUND)
  message(STATUS "benchmark: OpenImageIO not found through pkg-config, radiance-bench not built")
  return()
endif()

add_executable(radiance-bench
  bench_main.cpp
  options.cpp
  path_spec.cpp
  command_support.cpp
  measure_commands.cpp
  tool_commands.cpp
  timing.cpp
  raw_image.cpp
  accuracy.cpp
  json_line.cpp
  library_paths.cpp
  oiio_paths.cpp
  verify.cpp
)
target_link_libraries(radiance-bench PRIVATE radiance_picture PkgConfig::BENCH_OIIO)
radiance_warnings(radiance-bench)

# Whole programs are measured through this launcher; see spawn_main.cpp for why it is separate.
# The driver finds it next to radiance-bench, so building one builds both.
add_executable(radiance-bench-spawn spawn_main.cpp json_line.cpp)
radiance_warnings(radiance-bench-spawn)
add_dependencies(radiance-bench radiance-bench-spawn)

set(bench_plugin_dir "")
if(TARGET radiance_imageio)
  set(bench_plugin_dir "$<TARGET_FILE_DIR:radiance_imageio>")
endif()
radiance_test(bench_quick_smoke LABELS bench TIMEOUT 600
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench_driver.py --quick
          --bench $<TARGET_FILE:radiance-bench> --plugin-dir "${bench_plugin_dir}"
          --shared "${RADIANCE_SHARED_DIR}" --work ${CMAKE_CURRENT_BINARY_DIR}/quick
          --report ${CMAKE_CURRENT_BINARY_DIR}/quick/report)
