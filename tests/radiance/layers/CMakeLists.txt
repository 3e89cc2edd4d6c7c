# SPDX-License-Identifier: Apache-2.0
# The render layers against Radiance's encoders and decoders, on scenes rendered at test time.
radiance_programs_test(radiance_layers_crosscheck
  SOURCES layer_crosscheck_test.cpp
  LIBS radiance_layers)
