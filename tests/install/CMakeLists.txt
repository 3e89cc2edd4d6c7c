# SPDX-License-Identifier: Apache-2.0
# The product as a user gets it: the version everywhere it is shown.
set(plugin_args)
if(TARGET radiance_imageio)
  set(plugin_args --plugin-dir $<TARGET_FILE_DIR:radiance_imageio>)
endif()
radiance_test(install_version LABELS install
  COMMAND ${RADIANCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_version.py
          --source-dir ${PROJECT_SOURCE_DIR} --radiance-io $<TARGET_FILE:radiance-io>
          ${plugin_args}
  ENVIRONMENT "RADIANCE_ASAN_RUNTIME=${RADIANCE_ASAN_RUNTIME}")
