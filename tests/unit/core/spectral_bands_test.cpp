// SPDX-License-Identifier: Apache-2.0
// Where Radiance's spectral bands lie (radiance-extra-formats.md section 6: band i covers
// splits[0] + i*step .. splits[0] + (i+1)*step, step = (splits[3] - splits[0]) / N, centre at the
// middle), with the default splits when the header has none.
#include <gtest/gtest.h>

#include "radiance/spectral_bands.hpp"

namespace radiance {
namespace {

TEST(SpectralBands, DefaultSplitsWithoutAHeaderLine) {
    InfoHeader h;
    EXPECT_EQ(wavelength_splits_of(h), (std::array<double, 4>{780, 588, 480, 380}));
    h.add_line("WAVELENGTH_SPLITS= 830 588 480 360");
    EXPECT_EQ(wavelength_splits_of(h), (std::array<double, 4>{830, 588, 480, 360}));
}

TEST(SpectralBands, CentresRunFromTheLongEnd) {
    // Six bands of 400/6 nm from 780 down to 380.
    const std::vector<double> centres = band_centres(6, kDefaultWavelengthSplits);
    const double expected[] = {746.6666666666667, 680, 613.3333333333333,
                               546.6666666666667, 480, 413.3333333333333};
    ASSERT_EQ(centres.size(), 6u);
    for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(centres[i], expected[i], 1e-9) << i;
    // Four bands of 100 nm over 800..400: 750, 650, 550, 450.
    EXPECT_EQ(band_centres(4, {800, 600, 500, 400}), (std::vector<double>{750, 650, 550, 450}));
}

TEST(SpectralBands, NoBandsNoCentres) {
    EXPECT_TRUE(band_centres(0, kDefaultWavelengthSplits).empty());
    EXPECT_TRUE(band_centres(-3, kDefaultWavelengthSplits).empty());
}

}  // namespace
}  // namespace radiance
