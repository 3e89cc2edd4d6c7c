// SPDX-License-Identifier: Apache-2.0
// The resolution line (spec A.3): three writer styles, the eight orientations with their flags
// and TIFF/EXIF orientation, the pix2loc mapping, and malformed lines.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "radiance/resolution.hpp"

namespace radiance {
namespace {

Resolution parsed(const std::string& line) {
    Resolution r;
    Status s = parse_resolution(line, &r);
    EXPECT_TRUE(s.ok()) << "'" << line << "': " << s.describe();
    return r;
}

TEST(Resolution, ThreeWriterStylesParseAlike) {
    for (const char* line : {"-Y 24 +X 32", "-Y       24 +X       32", "-Y 24       +X 32      "}) {
        Resolution r = parsed(line);
        EXPECT_EQ(r.flags, kStandardOrientation) << line;
        EXPECT_EQ(r.xres, 32) << line;
        EXPECT_EQ(r.yres, 24) << line;
        EXPECT_EQ(r.scanline_length(), 32);
        EXPECT_EQ(r.scanline_count(), 24);
    }
}

TEST(Resolution, WritesEachStyle) {
    Resolution r{kStandardOrientation, 32, 24};
    EXPECT_EQ(r.to_string(), "-Y       24 +X       32");
    EXPECT_EQ(r.to_string(ResolutionStyle::RightAligned), "-Y       24 +X       32");
    EXPECT_EQ(r.to_string(ResolutionStyle::LeftAligned), "-Y 24       +X 32      ");
    EXPECT_EQ(r.to_string(ResolutionStyle::Compact), "-Y 24 +X 32");
    // rle20.hdr's line, written by Radiance 6.0a.
    EXPECT_EQ((Resolution{kStandardOrientation, 20, 2}).to_string(), "-Y        2 +X       20");
    // Column-major pictures put X first (protate output).
    EXPECT_EQ((Resolution{0, 20, 2}).to_string(ResolutionStyle::Compact), "+X 20 +Y 2");
    EXPECT_EQ((Resolution{kXDecreasing | kYDecreasing, 20, 2}).to_string(),
              "-X       20 -Y        2");
    EXPECT_EQ((Resolution{kStandardOrientation, 123456789, 1}).to_string(),
              "-Y        1 +X 123456789");
}

struct Orientation {
    const char* line;
    int flags;
    int exif;
};

// The table of spec A.3 (N = yres = 2, M = xres = 3).
const Orientation kOrientations[] = {
    {"-Y 2 +X 3", 6, 1}, {"-Y 2 -X 3", 7, 2}, {"+Y 2 -X 3", 5, 3}, {"+Y 2 +X 3", 4, 4},
    {"+X 3 +Y 2", 0, 8}, {"-X 3 +Y 2", 1, 7}, {"-X 3 -Y 2", 3, 6}, {"+X 3 -Y 2", 2, 5},
};

TEST(Resolution, EightOrientations) {
    std::set<int> exifs;
    for (const Orientation& o : kOrientations) {
        Resolution r = parsed(o.line);
        EXPECT_EQ(r.flags, o.flags) << o.line;
        EXPECT_EQ(r.xres, 3) << o.line;
        EXPECT_EQ(r.yres, 2) << o.line;
        EXPECT_EQ(r.exif_orientation(), o.exif) << o.line;
        EXPECT_EQ(Resolution::flags_for_exif_orientation(o.exif), o.flags) << o.line;
        EXPECT_EQ(r.to_string(ResolutionStyle::Compact), o.line);
        EXPECT_EQ(parsed(r.to_string()), r) << o.line;
        EXPECT_EQ(parsed(r.to_string(ResolutionStyle::LeftAligned)), r) << o.line;
        exifs.insert(o.exif);
        const bool ymajor = (o.flags & 4) != 0;
        EXPECT_EQ(r.scanline_length(), ymajor ? 3 : 2) << o.line;
        EXPECT_EQ(r.scanline_count(), ymajor ? 2 : 3) << o.line;
    }
    EXPECT_EQ(exifs.size(), 8u);
    EXPECT_EQ(Resolution::flags_for_exif_orientation(0), 0);
    EXPECT_EQ(Resolution::flags_for_exif_orientation(9), 0);
}

// pix2loc, written out from the spec, then turned into a top-down (column, row).
std::pair<int, int> expected_image_position(const Resolution& r, int s, int p) {
    int xp, yp;
    if (r.flags & kYMajor) {
        xp = p;
        yp = s;
    } else {
        xp = s;
        yp = p;
    }
    const int x = (r.flags & kXDecreasing) ? r.xres - 1 - xp : xp;
    const int y = (r.flags & kYDecreasing) ? r.yres - 1 - yp : yp;
    return {x, r.yres - 1 - y};
}

TEST(Resolution, StoredToImageIsPix2Loc) {
    for (int flags = 0; flags < 8; ++flags) {
        Resolution r{flags, 5, 3};
        std::set<std::pair<int, int>> seen;
        for (int s = 0; s < r.scanline_count(); ++s)
            for (int p = 0; p < r.scanline_length(); ++p) {
                int column = -1, row = -1;
                r.stored_to_image(s, p, &column, &row);
                EXPECT_EQ(std::make_pair(column, row), expected_image_position(r, s, p))
                    << "flags " << flags << " s " << s << " p " << p;
                seen.insert({column, row});
            }
        EXPECT_EQ(seen.size(), 15u) << "a permutation, flags " << flags;
    }
    // Spot checks against the table: standard is top row first; +Y is bottom row first.
    int c, rw;
    Resolution{kStandardOrientation, 5, 3}.stored_to_image(0, 0, &c, &rw);
    EXPECT_EQ(std::make_pair(c, rw), std::make_pair(0, 0));
    Resolution{kYMajor, 5, 3}.stored_to_image(0, 0, &c, &rw);
    EXPECT_EQ(std::make_pair(c, rw), std::make_pair(0, 2));
    // "+X M +Y N" (protate): file scanline 0 is image column 0 read bottom to top.
    Resolution{0, 5, 3}.stored_to_image(0, 1, &c, &rw);
    EXPECT_EQ(std::make_pair(c, rw), std::make_pair(0, 1));
}

TEST(Resolution, StoredToLocationIsThePixelCentreFromTheLowerLeft) {
    // Standard order: file scanline 0 is the top row, so its first pixel's centre is at
    // (0.5/5, 2.5/3) of the image measured from the lower left.
    double x = -1, y = -1;
    Resolution{kStandardOrientation, 5, 3}.stored_to_location(0, 0, &x, &y);
    EXPECT_EQ(x, 0.5 / 5);
    EXPECT_EQ(y, 2.5 / 3);
    // "+X 5 +Y 3": scanlines are columns from the left, each read bottom to top.
    Resolution{0, 5, 3}.stored_to_location(4, 2, &x, &y);
    EXPECT_EQ(x, 4.5 / 5);
    EXPECT_EQ(y, 2.5 / 3);
    // Every orientation agrees with stored_to_image.
    for (int flags = 0; flags < 8; ++flags) {
        Resolution r{flags, 5, 3};
        for (int sl = 0; sl < r.scanline_count(); ++sl)
            for (int p = 0; p < r.scanline_length(); ++p) {
                int column, row;
                r.stored_to_image(sl, p, &column, &row);
                r.stored_to_location(sl, p, &x, &y);
                EXPECT_EQ(x, (column + 0.5) / 5) << flags;
                EXPECT_EQ(y, (2 - row + 0.5) / 3) << flags;
            }
    }
}

TEST(Resolution, ReadFromASource) {
    const std::string text = "head\n-Y 3 +X 5\nrest";
    auto src = memory_source(text.data(), text.size(), "r.hdr");
    Resolution r;
    std::string line;
    int64_t next = 0;
    ASSERT_TRUE(read_resolution(*src, 5, &r, &line, &next).ok());
    EXPECT_EQ(r, (Resolution{kStandardOrientation, 5, 3}));
    EXPECT_EQ(line, "-Y 3 +X 5");
    EXPECT_EQ(next, 15);
    Status s = read_resolution(*src, 0, &r, &line, &next);
    EXPECT_EQ(s.error().kind, ErrorKind::BadResolution);
    EXPECT_EQ(s.error().offset, 0);
    EXPECT_EQ(s.error().source, "r.hdr");
    s = read_resolution(*src, 15, &r, &line, &next);  // "rest": no end of line
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated);
    EXPECT_EQ(s.error().offset, 15);
    s = read_resolution(*src, 19, &r, &line, &next);
    EXPECT_EQ(s.error().message, "missing resolution line");
}

TEST(Resolution, LargestSizes) {
    Resolution r = parsed("-Y 2147483647 +X 1");
    EXPECT_EQ(r.yres, 2147483647);
    Resolution wide = parsed("-Y 2 +X 33000");
    EXPECT_EQ(wide.scanline_length(), 33000);
}

TEST(Resolution, LongestLineRadianceReads) {
    // 30 characters plus '\n' fit Radiance's 32-byte buffer; 31 do not.
    std::string fits = "-Y" + std::string(13, ' ') + "24 +X" + std::string(8, ' ') + "32";
    ASSERT_EQ(fits.size() + 1, static_cast<size_t>(kMaxResolutionLine));
    EXPECT_EQ(parsed(fits), (Resolution{kStandardOrientation, 32, 24}));
    Resolution r;
    Status s = parse_resolution(" " + fits, &r);
    EXPECT_FALSE(s.ok()) << "31 characters";
    if (!s.ok()) {
        EXPECT_EQ(s.error().kind, ErrorKind::BadResolution);
    }
}

TEST(Resolution, MalformedLines) {
    for (const char* bad : {"",
                            "\n",
                            "-Y 24",
                            "+X 32",
                            "-Y 24 +Y 32",
                            "-X 24 +X 32",
                            "*Y 24 +X 32",
                            "-Y 24 #X 32",
                            "-Y 0 +X 32",
                            "-Y 24 +X 0",
                            "-Y -3 +X 32",
                            "-Y abc +X 32",
                            "-Y 24 +X",
                            "-Y 24 +X 32 junk",
                            "-Y 24 +X 32x",
                            "-Y 2147483648 +X 1",
                            "-Y 1 +X 99999999999",
                            "-y 24 +x 32",
                            "-Z 24 +X 32",
                            "Y 24 X 32",
                            "-Y 24 +X 3 2"}) {
        Resolution r;
        Status s = parse_resolution(bad, &r);
        EXPECT_FALSE(s.ok()) << "'" << bad << "'";
        if (!s.ok()) {
            EXPECT_EQ(s.error().kind, ErrorKind::BadResolution) << "'" << bad << "'";
        }
    }
}

// Axes alone, as radiance-io encode --resolution takes them: the flags of spec A.3's table.
TEST(Resolution, AxesWithoutSizes) {
    const std::pair<const char*, int> cases[] = {
        {"-Y +X", kYMajor | kYDecreasing},
        {"-Y -X", kYMajor | kYDecreasing | kXDecreasing},
        {"+Y -X", kYMajor | kXDecreasing},
        {"+Y +X", kYMajor},
        {"+X +Y", 0},
        {"-X +Y", kXDecreasing},
        {"-X -Y", kXDecreasing | kYDecreasing},
        {"  +X -Y  ", kYDecreasing},
        {"-Y+X", kYMajor | kYDecreasing},
    };
    for (const auto& [axes, flags] : cases) {
        int got = -1;
        const Status s = parse_resolution_axes(axes, &got);
        EXPECT_TRUE(s.ok()) << axes << ": " << s.describe();
        EXPECT_EQ(got, flags) << axes;
    }
    for (const char* bad :
         {"", "-Y", "-Y -Y", "+X +X", "-Y 24 +X 32", "Y X", "-Y +X junk", "*Y +X", "-y +x"}) {
        int got = -1;
        const Status s = parse_resolution_axes(bad, &got);
        EXPECT_FALSE(s.ok()) << "'" << bad << "'";
        EXPECT_EQ(got, -1) << "'" << bad << "'";
    }
}

// The spacing a line was written with, from the three of spec A.3.
TEST(Resolution, StyleOfALine) {
    const Resolution r = parsed("-Y 24 +X 32");
    EXPECT_EQ(r.style_of_line("-Y       24 +X       32"), ResolutionStyle::RightAligned);
    EXPECT_EQ(r.style_of_line("-Y 24       +X 32      "), ResolutionStyle::LeftAligned);
    EXPECT_EQ(r.style_of_line("-Y 24 +X 32"), ResolutionStyle::Compact);
    // Hand-made spacing is written back in today's style.
    EXPECT_EQ(r.style_of_line("-Y  24  +X  32"), ResolutionStyle::RightAligned);
    // With 8 digits all three styles give one line: today's style is the answer.
    const Resolution wide = parsed("-Y 12345678 +X 12345678");
    EXPECT_EQ(wide.style_of_line("-Y 12345678 +X 12345678"), ResolutionStyle::RightAligned);
}

}  // namespace
}  // namespace radiance
