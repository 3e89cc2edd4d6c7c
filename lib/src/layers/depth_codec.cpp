// SPDX-License-Identifier: Apache-2.0
// Radiance's depth codec (depthcodec.h), with its expressions kept in Radiance's order so that
// every code and depth comes out the same to the last bit.
#include <cmath>
#include <cstring>

#include "radiance/depth_map.hpp"

namespace radiance {

int depth_to_code(double d, double dref) {
    if (d > dref) return static_cast<int>(32768.001 - 32768. * dref / d) - 1;
    if (d > .0) return static_cast<int>(32767. * d / dref - 32768.999);
    return -32768;  // zero, negative and NaN depths
}

double code_to_depth(int c, double dref) {
    if (c <= -32768) return .0;
    if (c >= 32767) return kInfiniteDepth;
    if (c < -1) return dref * (32768.5 + c) * (1. / 32767.);
    return dref * 32768. / (32766.5 - c);
}

Status parse_reference_depth(const std::string& text, double* out) {
    double value = 0;
    const char* stop = nullptr;
    // C's atof: a number that does not parse is 0, which is refused below like Radiance does.
    if (!parse_number(text.data(), text.data() + text.size(), &value, &stop)) value = 0;
    if (!(value > 0) || !std::isfinite(value))
        return Status::failure(
            ErrorKind::BadHeader,
            "bad reference depth \"" + text + "\": it must start with a positive number");
    *out = value;
    return {};
}

}  // namespace radiance
