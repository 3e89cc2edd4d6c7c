# SPDX-License-Identifier: Apache-2.0
# What `cmake --install` puts in place besides the targets (whose rules sit with them: the rooms in
# cmake/RadianceRooms.cmake, radiance-io in lib/cli, the plugin in plugin/):
#   include/radiance/                 the public headers, version.hpp among them
#   <libdir>/cmake/radiance/          radianceConfig.cmake, its version file, the exported targets
#   <libdir>/pkgconfig/radiance.pc
#   share/radiance-oiio/ocio/         radiance.ocio, the config the plugin builds in memory
#   share/doc/radiance-oiio/          README.md, CHANGELOG.md, LICENSE
# Every path written into these files is relative to where they are installed, so the tree can
# be installed with any --prefix (or DESTDIR) and moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY ${RADIANCE_PUBLIC_INCLUDE_DIR}/radiance ${RADIANCE_GENERATED_INCLUDE_DIR}/radiance
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

get_property(rooms GLOBAL PROPERTY RADIANCE_ROOMS)
get_property(RADIANCE_OCIO_LIBRARY GLOBAL PROPERTY RADIANCE_OCIO_LIBRARY)

# The CMake package: find_package(radiance CONFIG) and the radiance:: targets.
set(RADIANCE_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/radiance" CACHE PATH
    "Where radianceConfig.cmake is installed")
install(EXPORT radianceTargets NAMESPACE radiance:: DESTINATION ${RADIANCE_CMAKE_INSTALL_DIR})
set(RADIANCE_PACKAGE_ROOMS "${rooms}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/radianceConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/radianceConfig.cmake
                              INSTALL_DESTINATION ${RADIANCE_CMAKE_INSTALL_DIR})
# The same major version is compatible: SOVERSION is the major version too.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/radianceConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/radianceConfig.cmake
              ${PROJECT_BINARY_DIR}/package/radianceConfigVersion.cmake
        DESTINATION ${RADIANCE_CMAKE_INSTALL_DIR})

# radiance.pc: prefix is found from the file's own place (${pcfiledir}), so no path is compiled in.
set(pc_libs "")
foreach(room IN LISTS rooms)  # a room after the rooms it uses: link it before them
  string(PREPEND pc_libs "-lradiance_${room} ")
endforeach()
set(pc_libs_private "-pthread")
if(RADIANCE_OCIO_LIBRARY)
  string(APPEND pc_libs_private " -lOpenColorIO")
endif()
set(pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
if(IS_ABSOLUTE "${pc_dir}")
  set(pc_prefix "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH pc_up "/prefix/${pc_dir}" "/prefix")
  string(REGEX REPLACE "/$" "" pc_up "${pc_up}")
  set(pc_prefix "\${pcfiledir}/${pc_up}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/radiance.pc.in ${PROJECT_BINARY_DIR}/package/radiance.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/radiance.pc DESTINATION ${pc_dir})

install(FILES ${PROJECT_SOURCE_DIR}/plugin/ocio/radiance.ocio
        DESTINATION ${CMAKE_INSTALL_DATADIR}/radiance-oiio/ocio)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md
              ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/radiance-oiio)
