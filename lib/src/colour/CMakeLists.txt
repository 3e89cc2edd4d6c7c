# SPDX-License-Identifier: Apache-2.0
# Chromaticity matrices and the catalogue of the project's colour spaces: pure C++, no OpenColorIO.
add_library(radiance_colour STATIC
  colour_matrix.cpp
  colour_catalog.cpp
  colour_space.cpp
)
# Only the Chromaticities type of radiance_core is used.
target_link_libraries(radiance_colour PUBLIC radiance_core)
radiance_warnings(radiance_colour)
