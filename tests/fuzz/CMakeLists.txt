# SPDX-License-Identifier: Apache-2.0
# Fuzz targets. Each target's LLVMFuzzerTestOneInput is built twice:
#   fuzz_replay_<name>  always: a plain main (replay_main.cpp) that runs the committed regression
#                       inputs (regressions/<name>/), the target's own seeds (seeds/<name>/) and the
#                       shared seed corpus through it once, registered as ctest fuzz_replay.<name>
#                       (label hostile; so the sanitizer build covers every past finding); inputs
#                       of findings not yet fixed wait in regressions/<name>-unfixed/ behind a
#                       disabled test;
#   fuzz_<name>         with RADIANCE_FUZZ=ON (clang): the libFuzzer binary, plus a short smoke run
#                       labelled `fuzz` (ctest -L fuzz) that never writes into the seed folders.
# scripts/fuzz.sh builds the fuzz tree and runs every target for longer.
set(RADIANCE_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in the fuzz smoke test")
add_custom_target(fuzz_targets)

# radiance_fuzz_target(name source LIBS libs... [SHARED_SEEDS corpus subfolders...])
function(radiance_fuzz_target name source)
  cmake_parse_arguments(F "" "" "LIBS;SHARED_SEEDS" ${ARGN})
  set(seeds)
  foreach(dir "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}" "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}")
    if(EXISTS "${dir}")
      list(APPEND seeds "${dir}")
    endif()
  endforeach()
  set(shared_seeds)
  foreach(sub ${F_SHARED_SEEDS})
    list(APPEND shared_seeds "${RADIANCE_SHARED_DIR}/corpus/${sub}")
  endforeach()

  add_executable(fuzz_replay_${name} replay_main.cpp ${source})
  target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${F_LIBS} radiance_test_support)
  radiance_warnings(fuzz_replay_${name})
  # The shared folders are passed even when absent: the replay reports them (strict: fails).
  radiance_test(fuzz_replay.${name} LABELS hostile
    COMMAND fuzz_replay_${name} ${seeds} ${shared_seeds})
  # Findings not fixed yet (reported, with a minimal input in regressions/<name>-unfixed/): a
  # registered but disabled test, to enable together with the fix by moving the inputs over.
  set(unfixed "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}-unfixed")
  if(EXISTS "${unfixed}")
    radiance_test(fuzz_replay.${name}.unfixed LABELS hostile
      COMMAND fuzz_replay_${name} "${unfixed}")
    set_tests_properties(fuzz_replay.${name}.unfixed PROPERTIES DISABLED TRUE)
  endif()

  if(RADIANCE_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    radiance_warnings(fuzz_${name})
    add_dependencies(fuzz_targets fuzz_${name})
    # libFuzzer refuses a corpus folder that does not exist, so run_fuzzer.sh passes on the shared
    # ones ("shared:DIR") only when they exist; new inputs go to the first folder, a scratch one
    # in the build tree.
    set(work "${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${name}")
    file(MAKE_DIRECTORY "${work}")
    list(TRANSFORM shared_seeds PREPEND "shared:" OUTPUT_VARIABLE marked_shared)
    math(EXPR timeout "${RADIANCE_FUZZ_SMOKE_SECONDS} + 300")
    set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}/")
    file(MAKE_DIRECTORY "${artifacts}")
    radiance_test(fuzz_smoke.${name} LABELS fuzz TIMEOUT ${timeout}
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh"
              "${CMAKE_CURRENT_BINARY_DIR}/logs/${name}.log" $<TARGET_FILE:fuzz_${name}>
              -max_total_time=${RADIANCE_FUZZ_SMOKE_SECONDS} -max_len=65536
              -rss_limit_mb=2048 -timeout=10 -error_exitcode=1 -print_final_stats=1
              -artifact_prefix=${artifacts} "${work}" ${seeds} ${marked_shared})
  endif()
endfunction()

set(pictures radiance-tools real)
radiance_fuzz_target(header targets/header_fuzz.cpp LIBS radiance_core SHARED_SEEDS ${pictures})
radiance_fuzz_target(resolution targets/resolution_fuzz.cpp LIBS radiance_core)
radiance_fuzz_target(scanline4 targets/scanline4_fuzz.cpp LIBS radiance_picture)
radiance_fuzz_target(scanline_flat targets/scanline_flat_fuzz.cpp LIBS radiance_picture)
radiance_fuzz_target(picture targets/picture_fuzz.cpp LIBS radiance_picture SHARED_SEEDS ${pictures})
radiance_fuzz_target(identify targets/identify_fuzz.cpp LIBS radiance_picture
                     SHARED_SEEDS ${pictures} real-world openexr radiance-aov/layers)

# Render layers and matrices, seeded with Radiance's own (the shared render-layer fixtures) and
# small hand-made ones.
set(layers radiance-aov/layers radiance-aov/pipeline radiance-aov/pictures radiance-aov/synthetic)
radiance_fuzz_target(layers targets/layers_fuzz.cpp LIBS radiance_layers SHARED_SEEDS ${layers})
radiance_fuzz_target(matrix targets/matrix_fuzz.cpp LIBS radiance_matrix
                     SHARED_SEEDS radiance-aov/matrices)

# The plugin, read through an in-memory IOProxy (radiance_oiio registers the format in-process).
if(TARGET radiance_oiio)
  radiance_fuzz_target(plugin targets/plugin_fuzz.cpp LIBS radiance_oiio SHARED_SEEDS ${pictures})
endif()

foreach(name octree scene)
  radiance_fuzz_target(${name} ${name}_fuzz.cpp LIBS radiance_octree radiance_internal
                       SHARED_SEEDS radiance-tools)
endforeach()
