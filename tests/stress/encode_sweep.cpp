// SPDX-License-Identifier: Apache-2.0
// Encode pixels built from every float bit pattern (or every stride-th one) with the library's
// encode_pixels and compare the bytes with the tests' RGBE reference,
// tests/support/rgbe_reference.hpp (exact truncation in long double). Each pattern x is the largest
// channel, in the position x % 3; the other two channels are derived from x's bits (smaller
// exponents, scrambled mantissas, sometimes negative, NaN or zero), so the secondary truncations
// see every shift too. Then spectral pixels of 4..24 samples. Prints how many pixels were checked.
//
//   encode_sweep            every one of the 2^32 patterns (the stress run)
//   encode_sweep 4099       every 4099th pattern (the CI subset)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "rgbe_reference.hpp"

namespace {

using radiance::test::bits_float;

uint32_t scramble(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// A channel below x: same sign class mostly, exponent lowered by 0..31, random mantissa.
float companion(uint32_t x, uint32_t salt) {
    const uint32_t h = scramble(x ^ salt);
    switch (h & 15) {
        case 0: return 0.0f;
        case 1: return -bits_float(x & 0x7fffffffu);
        case 2: return bits_float(0x7fc00000u);  // NaN
        default: break;
    }
    const uint32_t exponent = (x >> 23) & 0xff;
    const uint32_t drop = (h >> 4) & 31;
    const uint32_t lowered = exponent > drop ? exponent - drop : 0;
    return bits_float((lowered << 23) | ((h >> 9) & 0x7fffffu));
}

struct Counter {
    uint64_t checked = 0, failures = 0;
    void compare(const float* px, int channels, const uint8_t* got) {
        uint8_t want[radiance::kMaxSpectralChannels + 1];
        radiance::test::reference_encode(px, channels, want);
        if (std::memcmp(got, want, static_cast<size_t>(channels) + 1) != 0 && failures++ < 20) {
            std::printf("FAIL: pixel");
            for (int c = 0; c < channels; ++c) std::printf(" %.9g", static_cast<double>(px[c]));
            std::printf(":");
            for (int c = 0; c <= channels; ++c) std::printf(" %d/%d", got[c], want[c]);
            std::printf(" (got/want)\n");
        }
        ++checked;
    }
};

}  // namespace

int main(int argc, char** argv) {
    const uint64_t stride = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1;
    if (stride == 0) {
        std::fprintf(stderr, "usage: encode_sweep [stride >= 1]\n");
        return 2;
    }
    Counter rgb;
    const size_t block = 1 << 16;
    std::vector<float> px(block * 3);
    std::vector<uint8_t> bytes(block * 4);
    uint64_t next = 0;
    while (next < (uint64_t(1) << 32)) {
        size_t n = 0;
        for (; n < block && next < (uint64_t(1) << 32); ++n, next += stride) {
            const uint32_t x = static_cast<uint32_t>(next);
            const int pos = static_cast<int>(x % 3);
            for (int c = 0; c < 3; ++c)
                px[3 * n + c] = c == pos ? bits_float(x) : companion(x, static_cast<uint32_t>(c));
        }
        radiance::encode_pixels(px.data(), n, 3, bytes.data());
        for (size_t i = 0; i < n; ++i) rgb.compare(&px[3 * i], 3, &bytes[4 * i]);
    }
    Counter spectral;
    const uint64_t spectral_pixels = (uint64_t(1) << 32) / stride / 64;
    std::vector<float> spx(radiance::kMaxSpectralChannels);
    std::vector<uint8_t> sbytes(radiance::kMaxSpectralChannels + 1);
    for (uint64_t i = 0; i < spectral_pixels; ++i) {
        const uint32_t x = scramble(static_cast<uint32_t>(i) * 2654435761u);
        constexpr int kChoices =
            radiance::kMaxSpectralChannels - radiance::kMinSpectralChannels + 1;
        const int n = radiance::kMinSpectralChannels + static_cast<int>(x % kChoices);
        const int largest = static_cast<int>(x % static_cast<uint32_t>(n));
        for (int c = 0; c < n; ++c)
            spx[c] = c == largest ? bits_float(x) : companion(x, static_cast<uint32_t>(c));
        radiance::encode_pixels(spx.data(), 1, n, sbytes.data());
        spectral.compare(spx.data(), n, sbytes.data());
    }
    std::printf(
        "encode sweep: %llu RGB pixels (every %llu%s float bit pattern as the largest "
        "channel), %llu spectral pixels (4..24 samples); %llu mismatches\n",
        static_cast<unsigned long long>(rgb.checked), static_cast<unsigned long long>(stride),
        stride == 1 ? "st" : "th", static_cast<unsigned long long>(spectral.checked),
        static_cast<unsigned long long>(rgb.failures + spectral.failures));
    return rgb.failures + spectral.failures == 0 ? 0 : 1;
}
