// SPDX-License-Identifier: Apache-2.0
// Header numbers: EXPOSURE products over many lines, and the print/parse round trip of the
// values the writer prints with Radiance's %.4e. The expected products are computed here from the
// printed text with strtod, independently of the library's parser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "radiance/info_header.hpp"

namespace radiance {
namespace {

InfoHeader reparse(const InfoHeader& h) {
    const std::string text = h.serialize() + "-Y 1 +X 1\n";
    auto source = memory_source(text.data(), text.size(), "header");
    InfoHeader out;
    int64_t end = 0;
    EXPECT_TRUE(read_info_header(*source, 0, &out, &end).ok());
    return out;
}

// Deterministic exposures spread over [0.5, 2) with all four printed digits in play.
std::vector<double> exposures(size_t n) {
    std::vector<double> v;
    uint64_t x = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < n; ++i) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        v.push_back(0.5 + 1.5 * static_cast<double>(x >> 11) / 9007199254740992.0);
    }
    return v;
}

double printed(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4e", v);
    return std::strtod(buf, nullptr);
}

TEST(HeaderNumbers, ExposureProductOfAThousandLinesIsTheProductOfThePrintedValues) {
    InfoHeader h;
    double product = 1;
    long double careful = 1;
    for (double v : exposures(1000)) {
        h.add_exposure(v);
        product *= printed(v);
        careful *= printed(v);
    }
    EXPECT_EQ(h.exposure(), product);  // same values, same order: the same double
    const InfoHeader back = reparse(h);
    EXPECT_EQ(back.exposure(), product);
    EXPECT_EQ(back.lines().size(), 1000u);
    // And the double product is as good as double allows: within 1000 roundings of the exact one.
    EXPECT_LE(std::fabs(static_cast<long double>(product) - careful) / careful, 1000 * 1.2e-16L);
}

TEST(HeaderNumbers, PrintedExposureKeepsFourDecimalDigits) {
    for (double v : {5.5866e-03, 1.7825, 0.24992, 1.0 / 179, 123456.789, 1e-300, 1.7e308}) {
        InfoHeader h;
        h.add_exposure(v);
        const InfoHeader back = reparse(h);
        EXPECT_EQ(back.exposure(), printed(v)) << v;
        EXPECT_LE(std::fabs(back.exposure() - v) / v, 0.5e-4) << v;  // the digits written
    }
}

TEST(HeaderNumbers, ColorcorrAndPixaspectProductsOverManyLines) {
    InfoHeader h;
    std::array<double, 3> cc{1, 1, 1};
    double aspect = 1;
    const std::vector<double> v = exposures(600);
    for (size_t i = 0; i + 2 < v.size(); i += 3) {
        h.add_colorcorr({v[i], v[i + 1], v[i + 2]});
        h.add_pixaspect(v[i]);
        char buf[64];
        for (int c = 0; c < 3; ++c) {
            std::snprintf(buf, sizeof buf, "%f", v[i + c]);
            cc[c] *= std::strtod(buf, nullptr);
        }
        std::snprintf(buf, sizeof buf, "%f", v[i]);
        aspect *= std::strtod(buf, nullptr);
    }
    const InfoHeader back = reparse(h);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.colorcorr()[c], cc[c]);
    EXPECT_EQ(back.pixaspect(), aspect);
}

// A product of individually sensible lines can leave the range of double. Dividing pixels by an
// EXPOSURE of 0 or Inf gives Inf or 0 for every pixel, so the derived product must stay a finite
// positive number (lines that would push it out are ignored with a warning).
TEST(HeaderNumbers, ExposureProductStaysFinite) {
    InfoHeader tiny, huge;
    for (int i = 0; i < 4; ++i) {
        tiny.add_line("EXPOSURE=1e-200");
        huge.add_line("EXPOSURE=1e+200");
    }
    // 1e-200 twice is 1e-400 (below double's range): the first line counts, the other three not.
    EXPECT_EQ(tiny.exposure(), 1e-200);
    EXPECT_EQ(huge.exposure(), 1e+200);
    for (const InfoHeader* h : {&tiny, &huge}) {
        EXPECT_TRUE(std::isnormal(h->exposure())) << h->exposure();
        EXPECT_EQ(h->warnings().size(), 3u);
        EXPECT_EQ(h->lines().size(), 4u);  // the lines themselves are kept, as history
    }
    InfoHeader colour;
    colour.add_line("COLORCORR= 1e300 1 1");
    colour.add_line("COLORCORR= 1e300 1 1");
    colour.add_line("PIXASPECT=1e-300");
    colour.add_line("PIXASPECT=1e-300");
    EXPECT_EQ(colour.colorcorr()[0], 1e300);
    EXPECT_EQ(colour.pixaspect(), 1e-300);
}

}  // namespace
}  // namespace radiance
