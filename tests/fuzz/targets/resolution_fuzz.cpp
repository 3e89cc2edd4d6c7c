// SPDX-License-Identifier: Apache-2.0
// Fuzz the resolution line parser. Properties: never crash; a parsed resolution has positive sizes
// and flags 0..7, prints in every style to a line Radiance can read (at most 31 bytes with its
// '\n') that parses back to the same value, and maps its corners inside the image.
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "radiance/resolution.hpp"

using namespace radiance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string line(reinterpret_cast<const char*>(data), size);
    Resolution r;
    if (!parse_resolution(line, &r).ok()) return 0;
    FUZZ_CHECK(r.xres > 0 && r.yres > 0);
    FUZZ_CHECK(r.flags >= 0 && r.flags <= 7);
    for (ResolutionStyle style :
         {ResolutionStyle::RightAligned, ResolutionStyle::LeftAligned, ResolutionStyle::Compact}) {
        const std::string printed = r.to_string(style);
        FUZZ_CHECK(printed.size() + 1 <= static_cast<size_t>(kMaxResolutionLine));
        Resolution back;
        FUZZ_CHECK(parse_resolution(printed, &back).ok());
        FUZZ_CHECK(back == r);
    }
    const int orientation = r.exif_orientation();
    FUZZ_CHECK(orientation >= 1 && orientation <= 8);
    FUZZ_CHECK(Resolution::flags_for_exif_orientation(orientation) == r.flags);
    for (int s : {0, r.scanline_count() - 1})
        for (int p : {0, r.scanline_length() - 1}) {
            int column = -1, row = -1;
            r.stored_to_image(s, p, &column, &row);
            FUZZ_CHECK(column >= 0 && column < r.xres && row >= 0 && row < r.yres);
        }
    return 0;
}
