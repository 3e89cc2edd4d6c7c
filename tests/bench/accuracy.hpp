// SPDX-License-Identifier: Apache-2.0
// How far decoded pixels are from the exact values that were encoded, measured on the brightest
// channel of each exact pixel: the channel whose relative error RGBE bounds (0.39% with Radiance's
// +0.5 decode, 0.78% without). Other channels have unbounded relative error and are not reported.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bench {

struct ErrorStats {
    double max_abs_relative = 0;   // max |got - exact| / exact
    double mean_abs_relative = 0;  // mean of the same
    double bias = 0;               // mean signed (got - exact) / exact: < 0 means darker
    int64_t pixels = 0;            // pixels compared (exact brightest channel > 0)
    int64_t black = 0;             // pixels skipped because the exact pixel is black
};

// exact and got: `pixels` RGB triples each.
ErrorStats brightest_channel_error(const float* exact, const float* got, size_t pixels);

}  // namespace bench
