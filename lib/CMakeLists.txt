# SPDX-License-Identifier: Apache-2.0
# The core library knows nothing of OpenImageIO. Each room is a library of its own
# (cmake/RadianceRooms.cmake says what a room becomes):
#   radiance_core         status, byte sources and sinks, information header, views, view-ray
#                         geometry, spectral bands, the readers' limits, version, the
#                         resolution line, what kind of file a source holds, the shared pool
#                         of helper threads the multi-threaded reads and writes run on
#   radiance_picture      pixel and scanline codecs, picture reader and writer
#   radiance_octree       octree reader and writer, scene text (depends on core only)
#   radiance_colour       chromaticity matrices and the catalogue of colour spaces
#   radiance_colour_ocio  OpenColorIO configs and conversion, only when OpenColorIO is found
#   radiance_layers       render layers: encoded depth and normals, identifier maps, z-buffers
#   radiance_matrix       matrices in every FORMAT rmtxop reads and writes
# and the radiance-io command uses the picture, octree and colour rooms (colour_ocio when built).
foreach(room core picture octree colour colour_ocio layers matrix)
  add_subdirectory(src/${room})
endforeach()
radiance_add_umbrella()
if(RADIANCE_BUILD_CLI)
  add_subdirectory(cli)
endif()
