# SPDX-License-Identifier: Apache-2.0
# With RADIANCE_SANITIZE every target is built and linked with ASan and UBSan, and UBSan findings
# abort, so a test that triggers undefined behaviour fails instead of printing a warning.
if(RADIANCE_SANITIZE)
  # Also what programs built against this tree in the tests compile with (tests/install).
  set(RADIANCE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${RADIANCE_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # Stock programs (oiiotool, iinfo, Python) that load an instrumented plugin need the ASan
  # runtime first in the process: tests that run them put this at the front of LD_PRELOAD (with
  # ASAN_OPTIONS=detect_leaks=0, since the stock programs' own leaks are not ours).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE RADIANCE_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

# With RADIANCE_FUZZ (clang only) everything is also instrumented for libFuzzer's coverage
# feedback, so the library code under test guides the fuzzer; only the fuzz_<name> executables
# link libFuzzer itself (tests/fuzz/CMakeLists.txt), the rest stay ordinary programs.
if(RADIANCE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RADIANCE_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
