# SPDX-License-Identifier: Apache-2.0
# `cpack -G DEB` in the build folder: radiance-oiio_<version>_<arch>.deb, the install tree under
# /usr, binaries stripped, Depends from what the binaries link (dpkg-shlibdeps).
set(RADIANCE_PACKAGE_MAINTAINER "radiance-oiio maintainers <maintainers@radiance-oiio.invalid>"
    CACHE STRING "The Maintainer field of the Debian package")

# Debian's own files, filled in here and put in place by cmake/RadianceDebStage.cmake.
set(CPACK_RADIANCE_DEBIAN_DIR "${PROJECT_BINARY_DIR}/package/debian")
# Now, or SOURCE_DATE_EPOCH when set (reproducible builds).
string(TIMESTAMP RADIANCE_PACKAGE_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
string(TIMESTAMP RADIANCE_PACKAGE_YEAR "%Y" UTC)
configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/changelog.in
               ${CPACK_RADIANCE_DEBIAN_DIR}/changelog @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/copyright.in
               ${CPACK_RADIANCE_DEBIAN_DIR}/copyright @ONLY)
set(CPACK_RADIANCE_STRIP "${CMAKE_STRIP}")
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/RadianceDebStage.cmake)

set(CPACK_PACKAGE_NAME radiance-oiio)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Radiance pictures and octrees for OpenImageIO, as a plugin and a C++ library")
# Lines under 80 characters, none starting with a dot (Debian's rules for the Description).
set(CPACK_PACKAGE_DESCRIPTION
"Reads and writes Radiance's file formats exactly as Radiance 6.0a does:
pictures (RGBE, XYZE and spectral; .hdr, .pic, .hsr) and octrees (.oct).
Contains the OpenImageIO plugin with a preload library for OIIO's stock
tools, the radiance-io command, an OpenColorIO config with Radiance's
colour spaces, and the C++ library with its headers, CMake package and
pkg-config file.")
set(CPACK_PACKAGE_CONTACT "${RADIANCE_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")  # the soname changes with the major version
# The shared libraries are in /usr/lib: ldconfig runs through its trigger.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/debian/triggers)
set(CPACK_GENERATOR DEB)
include(CPack)
