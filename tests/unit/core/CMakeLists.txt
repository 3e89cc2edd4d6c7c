# SPDX-License-Identifier: Apache-2.0
# Unit tests of radiance_core (status, byte sources and sinks, information header, views, view
# rays, the resolution line, file identification), with expectations taken from the format spec,
# from headers Radiance 6.0a wrote and from the shared corpus's files of other formats; and numbers
# as text under a host's comma-decimal locale (the header's and the colour-space names').
radiance_gtest(core_unit_tests LABELS unit
  SOURCES
    status_test.cpp
    byte_io_test.cpp
    info_header_parse_test.cpp
    info_header_variables_test.cpp
    info_header_write_test.cpp
    view_test.cpp
    resolution_test.cpp
    calendar_time_test.cpp
    spectral_bands_test.cpp
    file_kind_test.cpp
    geometry_test.cpp
    host_locale_test.cpp
  LIBS radiance_picture radiance_colour)
