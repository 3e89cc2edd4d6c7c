// SPDX-License-Identifier: Apache-2.0
#include "accuracy.hpp"

#include <cmath>
#include <limits>

namespace bench {

ErrorStats brightest_channel_error(const float* exact, const float* got, size_t pixels) {
    ErrorStats stats;
    double sum_abs = 0, sum_signed = 0;
    for (size_t i = 0; i < pixels; ++i) {
        const float* e = exact + 3 * i;
        int c = 0;
        if (e[1] > e[c]) c = 1;
        if (e[2] > e[c]) c = 2;
        if (!(e[c] > 0)) {
            ++stats.black;
            continue;
        }
        const double g = got[3 * i + static_cast<size_t>(c)];
        double rel = (g - e[c]) / e[c];
        // A NaN is as wrong as a value can be; count it as infinitely far off.
        if (std::isnan(rel)) rel = std::numeric_limits<double>::infinity();
        const double magnitude = std::fabs(rel);
        if (magnitude > stats.max_abs_relative) stats.max_abs_relative = magnitude;
        sum_abs += magnitude;
        sum_signed += rel;
        ++stats.pixels;
    }
    if (stats.pixels > 0) {
        stats.mean_abs_relative = sum_abs / static_cast<double>(stats.pixels);
        stats.bias = sum_signed / static_cast<double>(stats.pixels);
    }
    return stats;
}

}  // namespace bench
