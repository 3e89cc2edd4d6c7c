# SPDX-License-Identifier: Apache-2.0
# The OpenImageIO plugin: thin adapters from OIIO's ImageInput/ImageOutput to the core library.
#
#   radiance_imageio      radiance.imageio.so, the file OIIO finds through OIIO_LIBRARY_PATH
#   radiance_oiio         radiance_oiio::register_format(), the one-line call for C++ programs
#   radiance_oiio_preload libradiance_oiio_preload.so, for LD_PRELOAD with OIIO's stock tools
#   python/radiance_oiio  the Python module whose import does what register_format() does
#
# The last two exist because OIIO declares its builtin hdr and softimage readers before any plugin
# and the first declaration of an extension wins; see plugin/README.md.
# OpenImageIO: find_package(OpenImageIO CONFIG) first, so -DOpenImageIO_DIR=<prefix>/lib/cmake/OpenImageIO
# (or CMAKE_PREFIX_PATH) selects any installation, even with Debian's installed; pkg-config
# (PKG_CONFIG_PATH) when no CMake package is found.
set(CMAKE_MESSAGE_LOG_LEVEL_SAVED "${CMAKE_MESSAGE_LOG_LEVEL}")
# Debian 12's Imath package, which OpenImageIO's pulls in, reports a Python binding it does not
# ship in a long status message; keep configure's output to what matters here.
set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
find_package(OpenImageIO CONFIG QUIET)
set(CMAKE_MESSAGE_LOG_LEVEL "${CMAKE_MESSAGE_LOG_LEVEL_SAVED}")
if(TARGET OpenImageIO::OpenImageIO)
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES IMPORTED_GLOBAL TRUE)
  # Debian 12's package lists /usr/include/opencv4 among its include directories, which CMake
  # rejects unless OpenCV's headers happen to be installed: drop directories that do not exist.
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${property})
    if(dirs)
      set(existing "")
      foreach(dir IN LISTS dirs)
        if(EXISTS "${dir}")
          list(APPEND existing "${dir}")
        endif()
      endforeach()
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${existing}")
    endif()
  endforeach()
  set(oiio_target OpenImageIO::OpenImageIO)
  set(oiio_version ${OpenImageIO_VERSION})
  set(oiio_found_by "${OpenImageIO_DIR}")
  get_filename_component(oiio_prefix "${OpenImageIO_INCLUDE_DIR}" DIRECTORY)
  get_target_property(oiio_include_dirs OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
  set(oiio_target PkgConfig::OIIO)
  set(oiio_version ${OIIO_VERSION})
  set(oiio_found_by "pkg-config")
  set(oiio_prefix "${OIIO_PREFIX}")
  set(oiio_include_dirs ${OIIO_INCLUDE_DIRS})
endif()
# The plugin ABI: OIIO loads a plugin only if its <format>_imageio_version equals the
# OIIO_PLUGIN_VERSION OIIO itself was built with, which changes with OIIO's minor version.
find_file(oiio_version_header OpenImageIO/oiioversion.h PATHS ${oiio_include_dirs} NO_DEFAULT_PATH
          NO_CACHE)
if(NOT oiio_version_header)
  find_file(oiio_version_header OpenImageIO/oiioversion.h NO_CACHE)
endif()
file(STRINGS "${oiio_version_header}" oiio_plugin_abi REGEX "^#define OIIO_PLUGIN_VERSION ")
string(REGEX REPLACE ".* ([0-9]+).*" "\\1" oiio_plugin_abi "${oiio_plugin_abi}")
message(STATUS "radiance plugin: built for OpenImageIO ${oiio_version} (plugin ABI "
               "OIIO_PLUGIN_VERSION ${oiio_plugin_abi}; from ${oiio_found_by})")
# Everything in the project that talks to OIIO links this, so one build uses one OIIO.
add_library(radiance_openimageio INTERFACE)
target_link_libraries(radiance_openimageio INTERFACE ${oiio_target})
set_property(GLOBAL PROPERTY RADIANCE_OIIO_VERSION "${oiio_version}")
set_property(GLOBAL PROPERTY RADIANCE_OIIO_PLUGIN_ABI "${oiio_plugin_abi}")

# The tools and the Python module of the same OIIO, for the tests (tests/oiio_versions.py): a
# test of this build runs against this OIIO only. The PyPI wheels keep both under the prefix
# (bin/, python/); Debian has its tools on PATH and its module in dist-packages.
find_program(oiio_oiiotool oiiotool HINTS "${oiio_prefix}/bin" NO_DEFAULT_PATH NO_CACHE)
if(NOT oiio_oiiotool)
  find_program(oiio_oiiotool oiiotool NO_CACHE)
endif()
set(oiio_bin_dir "")
if(oiio_oiiotool)
  get_filename_component(oiio_bin_dir "${oiio_oiiotool}" DIRECTORY)
endif()
file(GLOB oiio_python_modules "${oiio_prefix}/python/OpenImageIO"
     "${oiio_prefix}/lib/python3*/*-packages/OpenImageIO*"
     "${oiio_prefix}/lib/python3/dist-packages/OpenImageIO*")
set(oiio_python_dir "")
if(oiio_python_modules)
  list(GET oiio_python_modules 0 oiio_python_module)
  get_filename_component(oiio_python_dir "${oiio_python_module}" DIRECTORY)
endif()
set_property(GLOBAL PROPERTY RADIANCE_OIIO_TEST_ENVIRONMENT
  "RADIANCE_OIIO_VERSION=${oiio_version}"
  "RADIANCE_OIIO_BIN=${oiio_bin_dir}"
  "RADIANCE_OIIO_PYTHON=${oiio_python_dir}"
  "RADIANCE_PLUGIN_DIR=${CMAKE_CURRENT_BINARY_DIR}")

include(RadiancePluginDir)
radiance_oiio_plugin_dir(plugin_dir VERSION ${oiio_version} HINTS ${oiio_prefix} ${OpenImageIO_DIR})
set(RADIANCE_PLUGIN_INSTALL_DIR "${plugin_dir}" CACHE PATH
    "Where radiance.imageio.so and its helper libraries are installed, relative to the prefix or \
absolute (default: OIIO's plugin search path, else <libdir>/radiance-oiio/OpenImageIO-<major.minor>)")

# A SHARED library rather than a MODULE so the two helper libraries can link it: then the one copy
# of the plugin that OIIO dlopens is the copy the helpers declared.
add_library(radiance_imageio SHARED
  layer_images.cpp
  layer_output.cpp
  metadata_map.cpp
  oiio_threads.cpp
  channel_selection.cpp
  image_colour.cpp
  spectral_channels.cpp
  spectral_layout.cpp
  radiance_input.cpp
  radiance_output.cpp
  plugin_exports.cpp
  abi_check.cpp
)
set_target_properties(radiance_imageio PROPERTIES
  PREFIX ""
  OUTPUT_NAME radiance.imageio
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(radiance_imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The library is linked in statically and stays private: a program that loads the plugin and has
# another copy of libradiance (another version, or the shared one) gets no symbol clashes.
target_link_options(radiance_imageio PRIVATE "LINKER:--exclude-libs,ALL")
target_link_libraries(radiance_imageio PRIVATE radiance_picture radiance_layers radiance_matrix
                      radiance_colour radiance_openimageio)
radiance_warnings(radiance_imageio)
# The radiance:colorspace read hint (colour_conversion.hpp). With OIIO 3.x it converts through
# OIIO's ColorConfig, so with the host's own OpenColorIO and its built-in configs; the plugin then
# links no OpenColorIO, and an OIIO 3.x process holds one, not Debian's beside its own. With OIIO
# 2.4 it converts with the library's OpenColorIO, which is the one OIIO 2.4 uses too.
if(oiio_version VERSION_GREATER_EQUAL 3.0)
  file(READ "${PROJECT_SOURCE_DIR}/plugin/ocio/radiance.ocio" radiance_ocio_text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               "${PROJECT_SOURCE_DIR}/plugin/ocio/radiance.ocio")
  configure_file(radiance_ocio_config.hpp.in generated/radiance_ocio_config.hpp @ONLY)
  target_sources(radiance_imageio PRIVATE colour_conversion_host.cpp)
  target_include_directories(radiance_imageio PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
  target_compile_definitions(radiance_imageio PRIVATE RADIANCE_HAVE_OCIO)
elseif(TARGET radiance_colour_ocio)
  target_sources(radiance_imageio PRIVATE colour_conversion_linked.cpp)
  target_link_libraries(radiance_imageio PRIVATE radiance_colour_ocio)
  target_compile_definitions(radiance_imageio PRIVATE RADIANCE_HAVE_OCIO)
endif()

add_library(radiance_oiio SHARED register_format.cpp)
target_include_directories(radiance_oiio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(radiance_oiio PUBLIC radiance_openimageio PRIVATE radiance_imageio)
radiance_warnings(radiance_oiio)

add_library(radiance_oiio_preload SHARED preload.cpp)
target_link_libraries(radiance_oiio_preload PRIVATE radiance_oiio)
# It calls nothing of libc itself, but a shared library is expected to name libc (Debian policy
# 10.2, lintian's library-not-linked-against-libc); --as-needed would drop it.
target_link_options(radiance_oiio_preload PRIVATE "LINKER:--push-state,--no-as-needed,-lc,--pop-state")
radiance_warnings(radiance_oiio_preload)

# The helpers find the plugin beside them.
set_target_properties(radiance_oiio radiance_oiio_preload PROPERTIES INSTALL_RPATH "$ORIGIN")

# The Python module (import radiance_oiio): <dir of libradiance_oiio.so>/python/radiance_oiio, in
# the build tree and the installed one alike, so it finds the library at ../../ from itself.
set(python_module_dir "${CMAKE_CURRENT_BINARY_DIR}/python/radiance_oiio")
configure_file(python/radiance_oiio/__init__.py "${python_module_dir}/__init__.py" COPYONLY)
configure_file(python/radiance_oiio/_build.py.in "${python_module_dir}/_build.py" @ONLY)
if(RADIANCE_INSTALL)
  install(TARGETS radiance_imageio radiance_oiio radiance_oiio_preload
          LIBRARY DESTINATION ${RADIANCE_PLUGIN_INSTALL_DIR})
  install(DIRECTORY include/radiance_oiio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES "${python_module_dir}/__init__.py" "${python_module_dir}/_build.py"
          DESTINATION ${RADIANCE_PLUGIN_INSTALL_DIR}/python/radiance_oiio)
endif()
