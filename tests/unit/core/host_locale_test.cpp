// SPDX-License-Identifier: Apache-2.0
// A host program that calls setlocale(LC_ALL, "") in a country writing decimal commas must read and
// write the same headers as any other: numbers in Radiance's files are always C's. The locale is
// compiled here with localedef (Debian's `locales` package has its sources) into a folder of the
// test's own, named through LOCPATH.
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/colour_space.hpp"
#include "radiance/info_header.hpp"
#include "radiance/view.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

namespace fs = std::filesystem;

class CommaDecimalLocale : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("radiance_locale_" +
                   std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
        fs::create_directories(folder_);
        const std::string compile = "localedef -i de_DE -f UTF-8 '" +
                                    (folder_ / "de_DE.UTF-8").string() + "' >/dev/null 2>&1";
        const bool compiled = std::system(compile.c_str()) == 0;
        RADIANCE_REQUIRE_REFERENCE(compiled,
                                   "localedef and the de_DE locale source (Debian's locales)");
        setenv("LOCPATH", folder_.c_str(), 1);
        ASSERT_NE(std::setlocale(LC_ALL, "de_DE.UTF-8"), nullptr);
        char text[16];
        std::snprintf(text, sizeof text, "%.1f", 0.5);
        ASSERT_STREQ(text, "0,5") << "the test's locale must write decimal commas";
    }
    void TearDown() override {
        std::setlocale(LC_ALL, "C");
        unsetenv("LOCPATH");
        std::error_code ignored;
        fs::remove_all(folder_, ignored);
    }
    fs::path folder_;
};

TEST_F(CommaDecimalLocale, HeaderNumbersAreReadAsC) {
    const std::string text =
        "#?RADIANCE\n"
        "rpict -vp 0.5 -2.25 1 -vd 0 1 0 -vh 40.5\n"
        "EXPOSURE=0.5\n"
        "COLORCORR= 1.5 0.75 2.5\n"
        "PRIMARIES= 0.708 0.292 0.170 0.797 0.131 0.046 0.3127 0.3290\n"
        "VIEW= -vtv -vv 30.25\n"
        "LATLONG= 37.5 -122.25\n"
        "FORMAT=32-bit_rle_rgbe\n\n";
    auto source = memory_source(text.data(), text.size(), "comma.hdr");
    InfoHeader header;
    int64_t end = 0;
    ASSERT_TRUE(read_info_header(*source, 0, &header, &end).ok());
    EXPECT_TRUE(header.warnings().empty()) << header.warnings().front();
    EXPECT_EQ(header.exposure(), 0.5);
    EXPECT_EQ(header.colorcorr(), (std::array<double, 3>{1.5, 0.75, 2.5}));
    ASSERT_TRUE(header.primaries());
    EXPECT_EQ((*header.primaries())[0], 0.708);
    EXPECT_EQ((*header.primaries())[7], 0.3290);
    ASSERT_TRUE(header.has_view());
    EXPECT_EQ(header.view().position, (std::array<double, 3>{0.5, -2.25, 1}));
    EXPECT_EQ(header.view().horizontal, 40.5);
    EXPECT_EQ(header.view().vertical, 30.25);
    ASSERT_TRUE(header.latlong());
    EXPECT_EQ(header.latlong()->longitude, -122.25);
}

TEST_F(CommaDecimalLocale, HeaderNumbersAreWrittenAsC) {
    EXPECT_EQ(format_number("%f", 0.5), "0.500000");
    InfoHeader header;
    header.add_exposure(0.25);
    header.add_colorcorr({1.5, 0.75, 2.5});
    View view;
    view.position = {0.5, -2.25, 1};
    view.horizontal = 40.5;
    header.add_view(view);
    EXPECT_EQ(header.lines().at(0), "EXPOSURE=2.5000e-01");
    EXPECT_EQ(header.lines().at(1), "COLORCORR= 1.500000 0.750000 2.500000");
    EXPECT_NE(header.lines().at(2).find("-vp 0.5 -2.25 1 "), std::string::npos)
        << header.lines().at(2);
    EXPECT_NE(header.lines().at(2).find("-vh 40.5 "), std::string::npos) << header.lines().at(2);
}

TEST_F(CommaDecimalLocale, GeneratedColourSpaceNamesAreC) {
    const Chromaticities p{0.708, 0.292, 0.170, 0.797, 0.131, 0.046, 0.3127, 0.3290};
    const std::string name = generated_colour_space_name(p);
    EXPECT_NE(name.find("0.708_0.292_0.17_0.797"), std::string::npos) << name;
    const auto back = parse_generated_colour_space_name(name);
    ASSERT_TRUE(back) << name;
    EXPECT_EQ(*back, p);
}

}  // namespace
}  // namespace radiance
