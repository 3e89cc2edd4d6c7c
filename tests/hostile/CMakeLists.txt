# SPDX-License-Identifier: Apache-2.0
# Policy tests against hostile input and failing outputs: truncation at every byte,
# decompression bombs, overflowing run lengths, hostile headers, writer faults; GoogleTest against
# the library, plus radiance-io checks in cli_hostile.sh.
radiance_gtest(hostile_tests LABELS hostile
  SOURCES
    hostile_util.cpp
    allocation_probe.cpp
    truncation_test.cpp
    bomb_test.cpp
    size_limit_test.cpp
    run_length_test.cpp
    header_hostile_test.cpp
    writer_fault_test.cpp
    io_error_test.cpp
    file_change_test.cpp
  LIBS radiance_picture radiance_internal)  # size_limit_test checks the limits directly

set(cli_cases truncated bomb full_disk closed_pipe)
# ASan reserves terabytes of address space, so a ulimit -v test means nothing there.
if(NOT RADIANCE_SANITIZE AND NOT RADIANCE_FUZZ)
  list(APPEND cli_cases memory_limit)
endif()
foreach(case ${cli_cases})
  radiance_test(hostile.cli.${case} LABELS hostile
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli_hostile.sh" $<TARGET_FILE:radiance-io> ${case})
endforeach()
