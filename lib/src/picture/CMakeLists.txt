# SPDX-License-Identifier: Apache-2.0
radiance_add_room(picture
  SOURCES
    pixel_format.cpp
    pixel_values.cpp
    pixel_codec.cpp
    scanline_decode.cpp
    scanline_encode.cpp
    picture_reader.cpp
    picture_limits.cpp
    picture_reader_threads.cpp
    float_scanline_decoder.cpp
    scanline_markers.cpp
    picture_writer.cpp
    simd_dispatch.cpp
  ROOMS core)
# The conversion and scanline loops are written to be vectorised; -O3 lets the compiler do so
# whatever the build type.
set_source_files_properties(pixel_codec.cpp scanline_decode.cpp scanline_encode.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3")
