# SPDX-License-Identifier: Apache-2.0
# The core library knows nothing of OpenImageIO. Each room has its own target:
#   radiance_core     status, byte sources and sinks, information header, views
#   radiance_picture  resolution, pixel and scanline codecs, picture reader and writer
#   radiance_octree   octree reader and writer, scene text (depends on core only)
#   radiance_colour   chromaticity matrices (no dependencies)
# and the radiance-io command uses them all.
foreach(room core picture octree colour)
  add_subdirectory(src/${room})
endforeach()
# radiance_colour_ocio (OpenColorIO configs and conversion) is built only when OpenColorIO is found.
add_subdirectory(src/colour_ocio)
add_subdirectory(cli)
