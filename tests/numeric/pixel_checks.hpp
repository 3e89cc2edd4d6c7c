// SPDX-License-Identifier: Apache-2.0
// The properties every encoded pixel must have, checked against the tests' exact RGBE reference
// (tests/support/rgbe_reference.hpp) through the library's scalar and batch encoders and decoders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace radiance::numeric {

constexpr int kMaxChannels = 24;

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
