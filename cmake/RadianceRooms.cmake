# SPDX-License-Identifier: Apache-2.0
# The library's rooms and how each becomes a product target.
#
# radiance_add_room(<room> SOURCES <file>... [ROOMS <room>...] [PUBLIC_LIBS <target>...]
#                   [PRIVATE_LIBS <target>...])
#
# Compiles the sources once (position independent) and links them twice:
#   radiance_<room>          static libradiance_<room>.a, exported as radiance::<room>; what the
#                            plugin, radiance-io and the tests link
#   radiance_<room>_shared   shared libradiance_<room>.so.<major>, exported as
#                            radiance::<room>_shared; only with RADIANCE_SHARED_LIBS
# ROOMS are the rooms this one's headers or sources use (each variant links the same variant of
# them), PUBLIC_LIBS other libraries its public headers need, PRIVATE_LIBS libraries only its
# sources use. The room joins the umbrella targets radiance::radiance and
# radiance::radiance_shared, the install tree, the CMake package and radiance.pc: a new room is
# this call in lib/src/<room>/CMakeLists.txt and its name in lib/CMakeLists.txt, nothing else.
include_guard(GLOBAL)
include(GNUInstallDirs)

set(RADIANCE_PUBLIC_INCLUDE_DIR "${PROJECT_SOURCE_DIR}/lib/include")
# radiance/version.hpp is generated here (lib/src/core/CMakeLists.txt).
set(RADIANCE_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")

# radiance_internal: the rooms' own headers (lib/src/<room>/*.hpp), never installed. The rooms'
# sources and the tests that check internals link it and write #include "<room>/<header>.hpp".
add_library(radiance_internal INTERFACE)
target_include_directories(radiance_internal INTERFACE ${PROJECT_SOURCE_DIR}/lib/src)

function(radiance_add_room room)
  cmake_parse_arguments(R "" "" "SOURCES;ROOMS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(objects radiance_${room}_objects)
  add_library(${objects} OBJECT ${R_SOURCES})
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${objects} PUBLIC cxx_std_17)
  target_include_directories(${objects} PUBLIC ${RADIANCE_PUBLIC_INCLUDE_DIR}
                             ${RADIANCE_GENERATED_INCLUDE_DIR})
  foreach(dep IN LISTS R_ROOMS)
    target_link_libraries(${objects} PUBLIC radiance_${dep})
  endforeach()
  target_link_libraries(${objects} PUBLIC ${R_PUBLIC_LIBS} PRIVATE ${R_PRIVATE_LIBS}
                        radiance_internal)
  radiance_warnings(${objects})

  set(variants radiance_${room})
  add_library(radiance_${room} STATIC $<TARGET_OBJECTS:${objects}>)
  set_target_properties(radiance_${room} PROPERTIES EXPORT_NAME ${room})
  if(RADIANCE_SHARED_LIBS)
    list(APPEND variants radiance_${room}_shared)
    add_library(radiance_${room}_shared SHARED $<TARGET_OBJECTS:${objects}>)
    set_target_properties(radiance_${room}_shared PROPERTIES
      EXPORT_NAME ${room}_shared
      OUTPUT_NAME radiance_${room}
      VERSION ${PROJECT_VERSION}
      SOVERSION ${PROJECT_VERSION_MAJOR})
    if(R_ROOMS)  # the rooms it links sit in the same folder once installed
      set_target_properties(radiance_${room}_shared PROPERTIES INSTALL_RPATH "$ORIGIN")
    endif()
  endif()
  foreach(target IN LISTS variants)
    string(REPLACE "radiance_${room}" "" suffix "${target}")
    target_compile_features(${target} PUBLIC cxx_std_17)
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${RADIANCE_PUBLIC_INCLUDE_DIR}>
      $<BUILD_INTERFACE:${RADIANCE_GENERATED_INCLUDE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    foreach(dep IN LISTS R_ROOMS)
      target_link_libraries(${target} PUBLIC radiance_${dep}${suffix})
    endforeach()
    target_link_libraries(${target} PUBLIC ${R_PUBLIC_LIBS} PRIVATE ${R_PRIVATE_LIBS})
    add_library(radiance::${room}${suffix} ALIAS ${target})
  endforeach()
  if(RADIANCE_INSTALL)
    install(TARGETS ${variants} EXPORT radianceTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  # In a parent project's build only what the parent links is built.
  if(NOT radiance_top_level)
    set_target_properties(${objects} ${variants} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
  set_property(GLOBAL APPEND PROPERTY RADIANCE_ROOMS ${room})
endfunction()

# radiance_add_umbrella(): radiance::radiance (and radiance::radiance_shared), every room there is.
# Called once, after the last room.
function(radiance_add_umbrella)
  get_property(rooms GLOBAL PROPERTY RADIANCE_ROOMS)
  set(suffixes "")
  if(RADIANCE_SHARED_LIBS)
    list(APPEND suffixes _shared)
  endif()
  foreach(suffix "" ${suffixes})
    set(target radiance${suffix})
    add_library(${target} INTERFACE)
    set_target_properties(${target} PROPERTIES EXPORT_NAME radiance${suffix})
    foreach(room IN LISTS rooms)
      target_link_libraries(${target} INTERFACE radiance_${room}${suffix})
    endforeach()
    add_library(radiance::radiance${suffix} ALIAS ${target})
    if(RADIANCE_INSTALL)
      install(TARGETS ${target} EXPORT radianceTargets)
    endif()
  endforeach()
endfunction()
