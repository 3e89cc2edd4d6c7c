# SPDX-License-Identifier: Apache-2.0
# radiance/version.hpp, generated from project(VERSION), joins the public headers.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${RADIANCE_GENERATED_INCLUDE_DIR}/radiance/version.hpp @ONLY)

radiance_add_room(core
  SOURCES
    status.cpp
    byte_io.cpp
    byte_cursor.cpp
    info_header.cpp
    calendar_time.cpp
    header_variables.cpp
    resolution.cpp
    spectral_bands.cpp
    file_kind.cpp
    view.cpp
    version.cpp
    geometry.cpp
    limits.cpp
    parallel_run.cpp
  PUBLIC_LIBS Threads::Threads)
# World points must equal Radiance's to the bit: no fused multiply-adds in its arithmetic.
set_source_files_properties(geometry.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
