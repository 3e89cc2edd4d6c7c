# SPDX-License-Identifier: Apache-2.0
# The OpenImageIO plugin: thin adapters from OIIO's ImageInput/ImageOutput to the core library.
#
#   radiance_imageio      radiance.imageio.so, the file OIIO finds through OIIO_LIBRARY_PATH
#   radiance_oiio         radiance_oiio::register_format(), the one-line call for C++ programs
#   radiance_oiio_preload libradiance_oiio_preload.so, for LD_PRELOAD with OIIO's stock tools
#
# The last two exist because OIIO declares its builtin hdr and softimage readers before any plugin
# and the first declaration of an extension wins; see plugin/README.md.
# pkg-config first: Debian 12's OpenImageIOConfig.cmake lists /usr/include/opencv4 among its
# include directories, which CMake rejects unless libopencv-dev happens to be installed.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OIIO QUIET IMPORTED_TARGET GLOBAL OpenImageIO)
endif()
if(OIIO_FOUND)
  set(RADIANCE_OIIO_TARGET PkgConfig::OIIO)
  set(RADIANCE_OIIO_VERSION ${OIIO_VERSION})
else()
  find_package(OpenImageIO CONFIG REQUIRED)
  set(RADIANCE_OIIO_TARGET OpenImageIO::OpenImageIO)
  set(RADIANCE_OIIO_VERSION ${OpenImageIO_VERSION})
endif()
message(STATUS "radiance plugin: OpenImageIO ${RADIANCE_OIIO_VERSION}")

include(GNUInstallDirs)
set(RADIANCE_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/radiance-oiio" CACHE PATH
    "Where radiance.imageio.so and its helper libraries are installed (point OIIO_LIBRARY_PATH here)")

# A SHARED library rather than a MODULE so the two helper libraries can link it: then the one copy
# of the plugin that OIIO dlopens is the copy the helpers declared.
add_library(radiance_imageio SHARED
  metadata_map.cpp
  spectral_channels.cpp
  radiance_input.cpp
  radiance_output.cpp
  plugin_exports.cpp
)
set_target_properties(radiance_imageio PROPERTIES
  PREFIX ""
  OUTPUT_NAME radiance.imageio
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(radiance_imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radiance_imageio PRIVATE radiance_picture radiance_colour
                      ${RADIANCE_OIIO_TARGET})
radiance_warnings(radiance_imageio)
# The radiance:colorspace read hint converts through OpenColorIO when the library has it.
if(TARGET radiance_colour_ocio)
  target_link_libraries(radiance_imageio PRIVATE radiance_colour_ocio)
  target_compile_definitions(radiance_imageio PRIVATE RADIANCE_HAVE_OCIO)
endif()

add_library(radiance_oiio SHARED register_format.cpp)
target_include_directories(radiance_oiio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(radiance_oiio PUBLIC ${RADIANCE_OIIO_TARGET} PRIVATE radiance_imageio)
radiance_warnings(radiance_oiio)

add_library(radiance_oiio_preload SHARED preload.cpp)
target_link_libraries(radiance_oiio_preload PRIVATE radiance_oiio)
radiance_warnings(radiance_oiio_preload)

set_target_properties(radiance_oiio radiance_oiio_preload PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS radiance_imageio radiance_oiio radiance_oiio_preload
        LIBRARY DESTINATION ${RADIANCE_PLUGIN_INSTALL_DIR})
install(DIRECTORY include/radiance_oiio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
