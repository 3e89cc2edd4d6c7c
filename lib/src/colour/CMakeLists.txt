# SPDX-License-Identifier: Apache-2.0
# Chromaticity matrices and the catalogue of the project's colour spaces: pure C++, no OpenColorIO.
# Only the Chromaticities type of radiance_core is used.
radiance_add_room(colour
  SOURCES
    colour_matrix.cpp
    colour_catalog.cpp
    colour_space.cpp
  ROOMS core)
