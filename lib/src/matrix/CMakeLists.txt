# SPDX-License-Identifier: Apache-2.0
# Radiance's matrices (ascii, float, double, RGBE, XYZE, spectra), as rmtxop reads and writes them.
# Uses the picture room's RGBE scanline and pixel codecs.
radiance_add_room(matrix
  SOURCES
    matrix_rows.cpp
    matrix_reader.cpp
    matrix_writer.cpp
  ROOMS picture)
