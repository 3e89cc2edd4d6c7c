# SPDX-License-Identifier: Apache-2.0
# The benchmark: radiance-bench times whole calls in one process with Google Benchmark; bench.py
# makes the inputs, runs it and Radiance's programs, and writes the report. scripts/bench.sh is the
# single command. Here ctest only checks that a quick run makes a complete report (label "bench");
# nothing asserts a time.
find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)
# The OIIO the plugin is built for (radiance_openimageio, plugin/CMakeLists.txt), so a build for
# OIIO 3.x (scripts/oiio-sdk.sh) measures 3.x; pkg-config's only when the plugin is not built.
if(TARGET radiance_openimageio)
  set(bench_oiio radiance_openimageio)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BENCH_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  set(bench_oiio PkgConfig::BENCH_OIIO)
endif()

add_executable(radiance-bench
  bench_main.cpp
  manifest.cpp
  whole_calls.cpp
  layer_calls.cpp
  prepare.cpp
  checks.cpp
  timed.cpp
  accuracy.cpp
  memory_probe.cpp
  raw_image.cpp
)
target_link_libraries(radiance-bench PRIVATE radiance_picture radiance_layers ${bench_oiio} benchmark::benchmark
                      nlohmann_json::nlohmann_json)
radiance_warnings(radiance-bench)

set(bench_plugin_dir "")
if(TARGET radiance_imageio)
  set(bench_plugin_dir "$<TARGET_FILE_DIR:radiance_imageio>")
endif()
# Also labelled oiio, so the test command runs it in its builds for OIIO 3.x as well.
radiance_test(bench_quick_report LABELS bench oiio TIMEOUT 600
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
          ${CMAKE_CURRENT_SOURCE_DIR}/bench.py --bench $<TARGET_FILE:radiance-bench>
          --plugin-dir "${bench_plugin_dir}" --shared "${RADIANCE_SHARED_DIR}"
          --work ${CMAKE_CURRENT_BINARY_DIR}/quick)
