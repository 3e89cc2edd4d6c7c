# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_core (status, byte sources and sinks, information header, views), with
# expectations taken from the format spec and from headers Radiance 6.0a wrote.
radiance_gtest(core_unit_tests LABELS unit
  SOURCES
    status_test.cpp
    byte_io_test.cpp
    info_header_parse_test.cpp
    info_header_variables_test.cpp
    info_header_write_test.cpp
    view_test.cpp
  LIBS radiance_picture)
