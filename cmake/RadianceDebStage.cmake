# SPDX-License-Identifier: Apache-2.0
# Run by cpack (CPACK_PRE_BUILD_SCRIPTS) on the staged tree before the .deb is made: what a Debian
# package has where a plain install has something else, and what dh_strip would do.
#   /usr/share/doc/radiance-oiio/copyright     the licence in Debian's format, instead of LICENSE
#   /usr/share/doc/radiance-oiio/changelog.gz  a Debian changelog entry for the version
#   binaries without .comment and .note, static libraries without debug information
set(root "${CPACK_TEMPORARY_INSTALL_DIRECTORY}${CPACK_PACKAGING_INSTALL_PREFIX}")
set(doc "${root}/share/doc/radiance-oiio")
file(REMOVE "${doc}/LICENSE")
file(COPY_FILE "${CPACK_RADIANCE_DEBIAN_DIR}/copyright" "${doc}/copyright")
execute_process(COMMAND gzip -9n -c "${CPACK_RADIANCE_DEBIAN_DIR}/changelog"
                OUTPUT_FILE "${doc}/changelog.gz" COMMAND_ERROR_IS_FATAL ANY)

file(GLOB_RECURSE files LIST_DIRECTORIES false "${root}/*")
foreach(f IN LISTS files)
  if(IS_SYMLINK "${f}")
    continue()
  endif()
  if(f MATCHES "\\.a$")
    execute_process(COMMAND "${CPACK_RADIANCE_STRIP}" --strip-debug --remove-section=.comment
                            --remove-section=.note --enable-deterministic-archives "${f}"
                    COMMAND_ERROR_IS_FATAL ANY)
  elseif(f MATCHES "\\.so(\\.[0-9]+)*$|/bin/")
    execute_process(COMMAND "${CPACK_RADIANCE_STRIP}" --remove-section=.comment
                            --remove-section=.note "${f}"
                    COMMAND_ERROR_IS_FATAL ANY)
  endif()
endforeach()
