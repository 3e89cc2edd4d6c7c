// SPDX-License-Identifier: Apache-2.0
// The resolution line of a picture: which way the stored scanlines run through the true image.
//
// "-Y 480 +X 640" says: scanlines are stacked along Y (the major axis), going down (-), and each
// runs along X, going right (+). The true image has its origin at the lower left, x right, y up.
#pragma once

#include <cstdint>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance {

// Flag bits as Radiance defines them.
enum ResolutionFlags : int {
    kXDecreasing = 1,
    kYDecreasing = 2,
    kYMajor = 4,
    kStandardOrientation = kYMajor | kYDecreasing,  // "-Y N +X M": top row first, left to right
};

enum class ResolutionStyle {
    RightAligned,  // "-Y       24 +X       32" (Radiance since 2023-06, the default)
    LeftAligned,   // "-Y 24       +X 32      " (Radiance 2022-03 .. 2023-06)
    Compact,       // "-Y 24 +X 32" (Radiance before 2022-03)
};

struct Resolution {
    int flags = kStandardOrientation;
    int xres = 0;  // width of the true image
    int yres = 0;  // height of the true image

    bool y_major() const { return (flags & kYMajor) != 0; }
    int scanline_length() const { return y_major() ? xres : yres; }
    int scanline_count() const { return y_major() ? yres : xres; }

    // Where stored pixel `position` of file scanline `scanline` lands in the true image, as
    // (column, row) of a top-down raster of xres x yres.
    void stored_to_image(int scanline, int position, int* column, int* row) const;
    // The centre of that pixel as an image location, both coordinates in (0, 1) from the lower
    // left, as Radiance's pix2loc() computes it (the location view rays are traced through).
    void stored_to_location(int scanline, int position, double* x, double* y) const;

    // EXIF/TIFF Orientation (1..8) of the stored raster, scanlines as rows, relative to the true
    // image: 1 standard, 6 needs a 90 degree clockwise turn to display, and so on.
    int exif_orientation() const;
    // The flags whose stored raster has that EXIF orientation; 0 for an invalid value.
    static int flags_for_exif_orientation(int orientation);

    std::string to_string(ResolutionStyle style = ResolutionStyle::RightAligned) const;  // no '\n'
    // The style among Radiance's three that writes `line` for this resolution, so a picture
    // written back gets the line it came with; RightAligned (what Radiance writes today) for a
    // line spaced in none of them.
    ResolutionStyle style_of_line(const std::string& line) const;
    bool operator==(const Resolution& o) const {
        return flags == o.flags && xres == o.xres && yres == o.yres;
    }
};

// The longest resolution line Radiance reads, '\n' included.
constexpr int kMaxResolutionLine = 31;

// Parse one line (without its '\n'). Rejects a missing axis, both axes the same, signs other than
// '+'/'-', non-positive or non-numeric sizes, sizes above 2^31-1, and trailing garbage.
Status parse_resolution(const std::string& line, Resolution* out);

// Read the resolution line that starts at `offset` of `source` and parse it. *line receives the
// line without its '\n', *next the offset after it. Errors name the source and the offset.
Status read_resolution(const ByteSource& source, int64_t offset, Resolution* out, std::string* line,
                       int64_t* next);

// Parse the two axes of a resolution line without their sizes ("-Y +X", "+X -Y"), with the same
// rules, into their flags.
Status parse_resolution_axes(const std::string& axes, int* flags);

}  // namespace radiance
