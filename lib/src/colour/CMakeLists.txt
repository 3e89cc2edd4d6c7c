# SPDX-License-Identifier: Apache-2.0
# Chromaticity matrices and the catalogue of the project's colour spaces: pure C++, no OpenColorIO.
# Of radiance_core only the Chromaticities type and the C-locale number text are used.
radiance_add_room(colour
  SOURCES
    colour_matrix.cpp
    colour_catalog.cpp
    colour_space.cpp
  ROOMS core)
