# SPDX-License-Identifier: Apache-2.0
# Radiance's render layers: encoded depth, encoded normals, identifier maps and raw z-buffers.
# Uses the picture room for the z-buffer's companion picture.
radiance_add_room(layers
  SOURCES
    coded_raster.cpp
    depth_codec.cpp
    depth_map_reader.cpp
    depth_map_writer.cpp
    normal_codec.cpp
    normal_map_reader.cpp
    normal_map_writer.cpp
    identifier_map_reader.cpp
    identifier_map_writer.cpp
    zbuffer.cpp
  ROOMS picture)
# Codes and depths must equal Radiance's to the bit: no fused multiply-adds in the codecs.
set_source_files_properties(depth_codec.cpp depth_map_reader.cpp normal_codec.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
