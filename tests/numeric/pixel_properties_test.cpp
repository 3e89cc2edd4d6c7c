// SPDX-License-Identifier: Apache-2.0
// Numerical stability of the pixel codec over the special float classes and a sampled subset of
// all 2^32 patterns (the full sweep is full_sweep_test.cpp, labelled `stress`). Every pixel is
// checked against the exact RGBE reference (tests/support) for every property in check_pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "float_patterns.hpp"
#include "pixel_checks.hpp"
#include "radiance/pixel_codec.hpp"

namespace radiance::numeric {
namespace {

// Collects failures and reports the first few, so a broken property names concrete inputs.
// Each pixel is checked alone (check_pixel) and as part of a batch (the SIMD paths).
class FailureLog {
public:
    void check(const float* in, int channels, const std::string& what) {
        ++checked_;
        record(what, check_pixel(in, channels));
        BatchCollector& batch = batch_for(channels);
        record(what + " (in a batch)", batch.add(in));
    }
    void expect_none() {
        for (auto& b : batches_) record("last batch", b.second.flush());
        EXPECT_GT(checked_, 0u);
        EXPECT_EQ(failed_, 0u) << "of " << checked_ << " pixels; first failures:\n" << joined();
    }

private:
    void record(const std::string& what, const std::string& failure) {
        if (failure.empty()) return;
        if (failures_.size() < 10) failures_.push_back(what + ": " + failure);
        ++failed_;
    }
    BatchCollector& batch_for(int channels) {
        for (auto& b : batches_)
            if (b.first == channels) return b.second;
        batches_.emplace_back(channels, BatchCollector(channels));
        return batches_.back().second;
    }
    std::vector<std::pair<int, BatchCollector>> batches_;
    std::string joined() const {
        std::string s;
        for (const std::string& f : failures_) s += "  " + f + "\n";
        return s;
    }
    size_t checked_ = 0, failed_ = 0;
    std::vector<std::string> failures_;
};

// The value as a grey pixel and beside each companion set: in every channel, or (for the large
// samples, to keep the run short) in one channel that rotates with `rotation`.
void check_shapes(FailureLog& log, float value, const std::string& what, int channels,
                  bool every_slot, uint32_t rotation = 0) {
    float px[kMaxChannels];
    grey_pixel(value, channels, px);
    log.check(px, channels, what + " as grey");
    for (size_t set = 0; set < companion_sets().size(); ++set)
        for (int slot = 0; slot < channels; ++slot) {
            if (!every_slot && slot != static_cast<int>((rotation + set) % channels)) continue;
            channel_pixel(value, slot, companion_sets()[set], channels, px);
            log.check(px, channels,
                      what + " in channel " + std::to_string(slot) + " with companions " +
                          std::to_string(set));
        }
}

TEST(PixelNumerics, SpecialClassesInRgb) {
    FailureLog log;
    for (const NamedPattern& p : special_patterns())
        check_shapes(log, float_from_bits(p.bits), p.name, 3, true);
    log.expect_none();
}

TEST(PixelNumerics, SpecialClassesInSpectralPixels) {
    FailureLog log;
    for (int channels : {4, 7, 24})
        for (const NamedPattern& p : special_patterns())
            check_shapes(log, float_from_bits(p.bits), p.name, channels, true);
    log.expect_none();
}

TEST(PixelNumerics, EveryPattern4099thInRgb) {
    FailureLog log;
    for (uint32_t u : sampled_patterns(4099))
        check_shapes(log, float_from_bits(u), "bits " + std::to_string(u), 3, false, u);
    log.expect_none();
}

TEST(PixelNumerics, EveryPattern65521stInSpectralPixels) {
    FailureLog log;
    for (uint32_t u : sampled_patterns(65521))
        check_shapes(log, float_from_bits(u), "bits " + std::to_string(u), 9, false, u);
    log.expect_none();
}

TEST(PixelNumerics, MixedMagnitudesInOnePixel) {
    FailureLog log;
    const std::vector<float> values = {1e30f,  1e-30f, 1.0f,   3.4e38f, 1e-38f, 1.1e-32f,
                                       9e-33f, 0.0f,   -1e30f, 1e-45f,  2e-32f, 6e37f};
    for (float a : values)
        for (float b : values)
            for (float c : values) {
                const float px[3] = {a, b, c};
                log.check(px, 3, "mixed pixel");
            }
    log.expect_none();
}

// Expectations written from the format specification, independent of the reference above.
TEST(PixelNumerics, KnownEncodings) {
    auto encode = [](float r, float g, float b) {
        const float in[3] = {r, g, b};
        uint8_t out[4];
        encode_pixel_reference(in, 3, out);
        return std::vector<int>(out, out + 4);
    };
    EXPECT_EQ(encode(1, 0.5f, 0.25f), (std::vector<int>{128, 64, 32, 129}));
    EXPECT_EQ(encode(0.99999994f, 0, 0), (std::vector<int>{255, 0, 0, 128}));
    EXPECT_EQ(encode(1, 1, 1), (std::vector<int>{128, 128, 128, 129}));
    EXPECT_EQ(encode(7.77e-33f, 7.77e-33f, 0), (std::vector<int>{0, 0, 0, 0}));
    EXPECT_EQ(encode(1.00000002e-32f, 0, 0)[3], 22);  // the smallest exponent Radiance writes
    EXPECT_EQ(encode(NAN, -1, -0.0f), (std::vector<int>{0, 0, 0, 0}));
    // The lowest bin Radiance writes is centred below its own black threshold: 207.5 * 2^-114 is
    // about 9.98e-33, so a decoded pixel of that bin encodes as black the second time round.
    EXPECT_EQ(encode(1.00000002e-32f, 1.00000002e-32f, 0), (std::vector<int>{207, 207, 0, 22}));
    EXPECT_LT(207.5 * std::ldexp(1.0, 22 - 136), 1e-32);
    EXPECT_EQ(encode(207.5f * std::ldexp(1.0f, -114), 0, 0), (std::vector<int>{0, 0, 0, 0}));
    EXPECT_EQ(encode(208.5f * std::ldexp(1.0f, -114), 0, 0), (std::vector<int>{208, 0, 0, 22}));
    // The library clamps where Radiance wraps to black (pixel_codec.hpp).
    EXPECT_EQ(encode(INFINITY, 0, 0), (std::vector<int>{255, 0, 0, 255}));
    EXPECT_EQ(encode(3e38f, 3e38f, 3e38f), (std::vector<int>{255, 255, 255, 255}));
}

}  // namespace
}  // namespace radiance::numeric
