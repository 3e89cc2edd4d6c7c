// SPDX-License-Identifier: Apache-2.0
#include "radiance/resolution.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace radiance {
namespace {

// EXIF orientation of the stored raster for each flag combination (index = flags).
constexpr int kExifForFlags[8] = {8, 7, 5, 6, 4, 3, 1, 2};

struct Axis {
    char sign;
    char name;
    int64_t size;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Parse "<sign><axis><blanks><digits>" at line[*i], or only "<sign><axis>" when !sized.
bool parse_axis(const std::string& line, size_t* i, Axis* axis, bool sized = true) {
    size_t p = *i;
    while (p < line.size() && is_blank(line[p])) ++p;
    if (p + 2 > line.size()) return false;
    axis->sign = line[p];
    axis->name = line[p + 1];
    if ((axis->sign != '+' && axis->sign != '-') || (axis->name != 'X' && axis->name != 'Y'))
        return false;
    p += 2;
    if (!sized) {
        axis->size = 0;
        *i = p;
        return true;
    }
    while (p < line.size() && is_blank(line[p])) ++p;
    int64_t n = 0;
    const size_t digits = p;
    while (p < line.size() && line[p] >= '0' && line[p] <= '9') {
        n = n * 10 + (line[p] - '0');
        if (n > INT32_MAX) return false;
        ++p;
    }
    if (p == digits) return false;
    axis->size = n;
    *i = p;
    return true;
}

// The flags of a major and a minor axis.
int axis_flags(const Axis& major, const Axis& minor) {
    const Axis& x = major.name == 'X' ? major : minor;
    const Axis& y = major.name == 'Y' ? major : minor;
    return (major.name == 'Y' ? kYMajor : 0) | (x.sign == '-' ? kXDecreasing : 0) |
           (y.sign == '-' ? kYDecreasing : 0);
}

// Blanks to the end of the line (and a '\r' as the last byte): whether nothing else follows *i.
bool only_blanks_after(const std::string& line, size_t i) {
    while (i < line.size() && (is_blank(line[i]) || (line[i] == '\r' && i + 1 == line.size()))) ++i;
    return i == line.size();
}

}  // namespace

void Resolution::stored_to_image(int scanline, int position, int* column, int* row) const {
    int x = y_major() ? position : scanline;
    int y = y_major() ? scanline : position;
    if (flags & kXDecreasing) x = xres - 1 - x;
    if (flags & kYDecreasing) y = yres - 1 - y;
    *column = x;
    *row = yres - 1 - y;
}

void Resolution::stored_to_location(int scanline, int position, double* x, double* y) const {
    int ix = y_major() ? position : scanline;
    int iy = y_major() ? scanline : position;
    if (flags & kXDecreasing) ix = xres - 1 - ix;
    if (flags & kYDecreasing) iy = yres - 1 - iy;
    *x = (ix + .5) / xres;
    *y = (iy + .5) / yres;
}

int Resolution::exif_orientation() const { return kExifForFlags[flags & 7]; }

int Resolution::flags_for_exif_orientation(int orientation) {
    for (int f = 0; f < 8; ++f)
        if (kExifForFlags[f] == orientation) return f;
    return 0;
}

std::string Resolution::to_string(ResolutionStyle style) const {
    const char* fmt = style == ResolutionStyle::RightAligned  ? "%c%c %8d %c%c %8d"
                      : style == ResolutionStyle::LeftAligned ? "%c%c %-8d %c%c %-8d"
                                                              : "%c%c %d %c%c %d";
    const char ysign = (flags & kYDecreasing) ? '-' : '+';
    const char xsign = (flags & kXDecreasing) ? '-' : '+';
    char buf[64];
    if (y_major()) std::snprintf(buf, sizeof buf, fmt, ysign, 'Y', yres, xsign, 'X', xres);
    else std::snprintf(buf, sizeof buf, fmt, xsign, 'X', xres, ysign, 'Y', yres);
    return buf;
}

Status parse_resolution(const std::string& line, Resolution* out) {
    auto bad = [&](const char* why) {
        return Status::failure(ErrorKind::BadResolution,
                               std::string(why) + " in resolution line \"" + line.substr(0, 40) +
                                   (line.size() > 40 ? "...\"" : "\""));
    };
    if (line.size() + 1 > static_cast<size_t>(kMaxResolutionLine)) return bad("too long");
    size_t i = 0;
    Axis major{}, minor{};
    if (!parse_axis(line, &i, &major) || !parse_axis(line, &i, &minor))
        return bad("expected \"-Y rows +X columns\" or another orientation");
    if (!only_blanks_after(line, i)) return bad("unexpected text");
    if (major.name == minor.name) return bad("the same axis twice");
    if (major.size <= 0 || minor.size <= 0) return bad("zero size");
    Resolution r;
    r.flags = axis_flags(major, minor);
    r.xres = static_cast<int>(major.name == 'X' ? major.size : minor.size);
    r.yres = static_cast<int>(major.name == 'Y' ? major.size : minor.size);
    *out = r;
    return {};
}

Status read_resolution(const ByteSource& source, int64_t offset, Resolution* out, std::string* line,
                       int64_t* next) {
    char buf[kMaxResolutionLine + 1];
    size_t got = 0;
    RADIANCE_TRY(source.read_at(offset, buf, sizeof buf, &got).in_source(source.name()));
    const void* nl = std::memchr(buf, '\n', std::min<size_t>(got, kMaxResolutionLine));
    auto fail = [&](ErrorKind kind, const std::string& why) {
        return Status::failure(kind, why).at_offset(offset).in_source(source.name());
    };
    if (!nl) {
        if (got < sizeof buf && !std::memchr(buf, '\n', got))
            return fail(ErrorKind::Truncated,
                        got == 0 ? "missing resolution line" : "resolution line has no end");
        return fail(ErrorKind::BadResolution,
                    "resolution line longer than " + std::to_string(kMaxResolutionLine) + " bytes");
    }
    const size_t n = static_cast<size_t>(static_cast<const char*>(nl) - buf);
    line->assign(buf, n);
    RADIANCE_TRY(parse_resolution(*line, out).at_offset(offset).in_source(source.name()));
    *next = offset + static_cast<int64_t>(n) + 1;
    return {};
}

Status parse_resolution_axes(const std::string& axes, int* flags) {
    auto bad = [&](const char* why) {
        return Status::failure(ErrorKind::InvalidArgument,
                               std::string(why) + " in axes \"" + axes.substr(0, 40) + "\"");
    };
    size_t i = 0;
    Axis major{}, minor{};
    if (!parse_axis(axes, &i, &major, false) || !parse_axis(axes, &i, &minor, false))
        return bad("expected \"-Y +X\" or another orientation");
    if (!only_blanks_after(axes, i)) return bad("unexpected text");
    if (major.name == minor.name) return bad("the same axis twice");
    *flags = axis_flags(major, minor);
    return {};
}

ResolutionStyle Resolution::style_of_line(const std::string& line) const {
    for (ResolutionStyle style :
         {ResolutionStyle::RightAligned, ResolutionStyle::LeftAligned, ResolutionStyle::Compact})
        if (to_string(style) == line) return style;
    return ResolutionStyle::RightAligned;
}

}  // namespace radiance
