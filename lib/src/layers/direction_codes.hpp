// SPDX-License-Identifier: Apache-2.0
// Internal: the normal map reader's bulk decode of direction codes.
#pragma once

#include <cstdint>

namespace radiance::detail {

// `count` big-endian direction codes at `codes` to x, y, z floats at `out`: for each, the floats
// of decode_direction() of the code, bit for bit (-0 and all), without its per-code calls
// and branches so that the compiler can vectorise the loop.
void decode_direction_codes(const uint8_t* codes, int64_t count, float* out);

}  // namespace radiance::detail
