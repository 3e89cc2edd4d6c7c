# SPDX-License-Identifier: Apache-2.0
# radiance-io's command line: help, version, usage errors, numbers (cli_usage.sh). No reference
# needed, so they are unit tests.
set(cli_usage_ocio)
if(TARGET radiance_colour_ocio)
  set(cli_usage_ocio ocio)
endif()
# ctest puts a cross build's emulator (qemu) only before programs it builds, not before a script's
# commands: the script is told it.
string(JOIN " " cli_usage_emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
foreach(case help version usage_errors numbers)
  radiance_test(cli_usage.${case} LABELS unit
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh" $<TARGET_FILE:radiance-io>
            ${PROJECT_SOURCE_DIR} ${case} ${cli_usage_ocio}
    ENVIRONMENT "RADIANCE_EMULATOR=${cli_usage_emulator}")
endforeach()
