# SPDX-License-Identifier: Apache-2.0
# radiance_warnings(target): the project's warning set, fatal when RADIANCE_WERROR is on (CI).
function(radiance_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(RADIANCE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
