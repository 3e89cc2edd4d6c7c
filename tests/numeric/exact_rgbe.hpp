// SPDX-License-Identifier: Apache-2.0
// An independent reference for the shared-exponent pixel codec, and the properties every encoded
// pixel must have.
//
// The reference does not look at float bits at all: it classifies with <cmath>, finds the exponent
// with frexp and scales with ldexpl/floorl in x86-64's 80-bit long double. That is exact, not an
// approximation: a float has a 24-bit significand and a binary exponent in [-149, 127], the scale
// factor 2^(8-e) has e in [-105, 128], so every product v * 2^(8-e) is a 24-bit significand times
// a power of two well inside long double's 64-bit significand and [-16382, 16383] exponent range;
// ldexpl and floorl of such values are exact operations. The static_assert below refuses a
// platform whose long double is narrower.
//
// The rule implemented is the library's documented one (pixel_codec.hpp): Radiance's truncation
// with its 1e-32 black threshold, NaN/negative/-0 read as 0, and max >= 2^127 (or +Inf) clamped to
// exponent byte 255 with saturated mantissas instead of wrapping to black.
#pragma once

#include <cfloat>
#include <cstdint>
#include <string>

namespace radiance::numeric {

static_assert(LDBL_MANT_DIG >= 64 && LDBL_MAX_EXP >= 16384,
              "the exact reference needs an 80-bit (or wider) long double");

constexpr int kMaxChannels = 24;

// Expected bytes (channels mantissas + exponent) for `in`.
void reference_encode(const float* in, int channels, uint8_t* out);
// (m + 0.5) * 2^(E - 136), or m * 2^(E - 136) without the offset; 0 when E = 0.
float reference_decode(uint8_t mantissa, uint8_t exponent, bool with_offset = true);

// Check every property of encoding `in` with the library's scalar and batch encoders and decoding
// the result with its scalar and batch decoders. Returns "" when all hold, otherwise a description
// of the first that failed (with the input bits, so a failure is reproducible).
std::string check_pixel(const float* in, int channels);

// The batch paths (SIMD lanes and their scalar tails): encode_pixels over `count` packed pixels
// must give each pixel's exact-truncation bytes, and decode_pixels over those bytes each pixel's
// exact values. Returns "" or the first failure.
std::string check_batch(const float* in, size_t count, int channels);

// Gathers pixels into batches of an odd size (so both SIMD lanes and scalar tails are used) and
// checks each full batch with check_batch.
class BatchCollector {
public:
    explicit BatchCollector(int channels) : channels_(channels) {}
    // Returns "" or a failure of the batch this pixel completed.
    std::string add(const float* px);
    std::string flush();

private:
    static constexpr size_t kBatch = 7;
    int channels_;
    size_t held_ = 0;
    float pixels_[kBatch * kMaxChannels];
};

}  // namespace radiance::numeric
