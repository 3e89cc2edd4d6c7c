# SPDX-License-Identifier: Apache-2.0
# Policy tests against hostile input and failing outputs (issue 5): truncation at every byte,
# decompression bombs, overflowing run lengths, hostile headers, writer faults; GoogleTest against
# the library, plus radiance-io checks in cli_hostile.sh.
radiance_unit_test(hostile_tests
  hostile_util.cpp
  allocation_probe.cpp
  truncation_test.cpp
  bomb_test.cpp
  run_length_test.cpp
  header_hostile_test.cpp
  writer_fault_test.cpp
  io_error_test.cpp
  LIBS radiance_picture)

foreach(case truncated bomb full_disk closed_pipe memory_limit)
  add_test(NAME hostile.cli.${case}
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli_hostile.sh" $<TARGET_FILE:radiance-io> ${case})
  set_tests_properties(hostile.cli.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# ASan reserves terabytes of address space, so a ulimit -v test means nothing there.
if(RADIANCE_SANITIZE OR RADIANCE_FUZZ)
  set_tests_properties(hostile.cli.memory_limit PROPERTIES DISABLED TRUE)
endif()
