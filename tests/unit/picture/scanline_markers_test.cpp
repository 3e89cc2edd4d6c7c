// SPDX-License-Identifier: Apache-2.0
// find_markers (an internal kernel) finds exactly the positions a byte-by-byte search finds,
// whatever the range's alignment and wherever the matches fall against its vector blocks.
#include <gtest/gtest.h>

#include <random>

#include "picture/scanline_markers.hpp"

namespace radiance {
namespace {

std::vector<int64_t> search_bytewise(const std::vector<uint8_t>& d, size_t from, size_t to,
                                     ScanlineMarker m) {
    std::vector<int64_t> out;
    for (size_t p = from; p < to && p + 4 <= d.size(); ++p)
        if (d[p] == m.bytes[0] && d[p + 1] == m.bytes[1] && d[p + 2] == m.bytes[2] &&
            d[p + 3] == m.bytes[3])
            out.push_back(static_cast<int64_t>(p));
    return out;
}

TEST(ScanlineMarkers, MarkerSpellsTheRecordStart) {
    const ScanlineMarker m = new_rle_marker(300);
    EXPECT_EQ(std::vector<int>(m.bytes, m.bytes + 4), (std::vector<int>{2, 2, 1, 44}));
}

TEST(ScanlineMarkers, SameAsBytewiseSearch) {
    std::mt19937 rng(5);
    const ScanlineMarker m = new_rle_marker(4096);
    for (int trial = 0; trial < 200; ++trial) {
        // Small byte values make partial matches (2, 2, 16 then not 0, or 16, 0 after something
        // other than 2, 2) common. Up to 700 bytes span several 64-position blocks.
        std::vector<uint8_t> d(1 + rng() % 700);
        for (auto& b : d) b = static_cast<uint8_t>(rng() % 4 == 0 ? 2 : rng() % 20);
        for (int k = 0; k < 6; ++k) {
            const size_t at = rng() % d.size();
            for (size_t i = 0; i < 4 && at + i < d.size(); ++i) d[at + i] = m.bytes[i];
        }
        const size_t from = rng() % (d.size() + 1), to = from + rng() % (d.size() + 8);
        std::vector<int64_t> found;
        ASSERT_TRUE(find_markers(d.data(), d.size(), from, to, m, d.size(), &found));
        EXPECT_EQ(found, search_bytewise(d, from, to, m)) << "trial " << trial;
    }
}

TEST(ScanlineMarkers, StopsPastTheBound) {
    std::vector<uint8_t> d;
    for (int k = 0; k < 100000; ++k) d.insert(d.end(), {2, 2, 0, 8});
    std::vector<int64_t> found;
    EXPECT_FALSE(find_markers(d.data(), d.size(), 0, d.size(), new_rle_marker(8), 1000, &found));
    EXPECT_GT(found.size(), 1000u);
    EXPECT_LT(found.size(), 100000u);
}

}  // namespace
}  // namespace radiance
