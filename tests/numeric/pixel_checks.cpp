// SPDX-License-Identifier: Apache-2.0
#include "pixel_checks.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "rgbe_reference.hpp"

namespace radiance::numeric {
namespace {

using test::reference_decode;
using test::reference_encode;

long double sanitised(float x) {
    if (std::isnan(x) || std::signbit(x) || x == 0) return 0;
    return x;
}

std::string bits_of(const float* in, int channels) {
    std::string s = "input bits";
    for (int i = 0; i < channels; ++i) {
        uint32_t u;
        std::memcpy(&u, &in[i], 4);
        char buf[16];
        std::snprintf(buf, sizeof buf, " %08x", u);
        s += buf;
    }
    return s;
}

std::string bytes_of(const uint8_t* b, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        char buf[8];
        std::snprintf(buf, sizeof buf, " %02x", b[i]);
        s += buf;
    }
    return s;
}

}  // namespace

std::string check_pixel(const float* in, int channels) {
    const int nb = channels + 1;
    uint8_t expected[kMaxChannels + 1], scalar[kMaxChannels + 1], batch[kMaxChannels + 1];
    reference_encode(in, channels, expected);
    encode_pixel_reference(in, channels, scalar);
    encode_pixels(in, 1, channels, batch);
    // Built only when something failed: the checks run billions of times.
    auto where = [&] { return bits_of(in, channels); };
    if (std::memcmp(scalar, expected, nb) != 0)
        return where() + ": encode_pixel_reference gave" + bytes_of(scalar, nb) +
               ", exact truncation is" + bytes_of(expected, nb);
    if (std::memcmp(batch, expected, nb) != 0)
        return where() + ": encode_pixels gave" + bytes_of(batch, nb) + ", exact truncation is" +
               bytes_of(expected, nb);

    const uint8_t exponent = expected[channels];
    float decoded[kMaxChannels], decoded_batch[kMaxChannels], decoded_plain[kMaxChannels];
    decode_pixel_reference(expected, channels, decoded, DecodeMode::Radiance);
    decode_pixels(expected, 1, channels, decoded_batch, DecodeMode::Radiance);
    decode_pixels(expected, 1, channels, decoded_plain, DecodeMode::NoOffset);
    for (int i = 0; i < channels; ++i) {
        const float want = reference_decode(expected[i], exponent);
        if (std::memcmp(&decoded[i], &want, 4) != 0 ||
            std::memcmp(&decoded_batch[i], &want, 4) != 0)
            return where() + ": decoding" + bytes_of(expected, nb) + " channel " +
                   std::to_string(i) + " differs from (m + 0.5) * 2^(E-136)";
        const float want_plain = reference_decode(expected[i], exponent, false);
        if (std::memcmp(&decoded_plain[i], &want_plain, 4) != 0)
            return where() + ": NoOffset decoding channel " + std::to_string(i) +
                   " differs from m * 2^(E-136)";
        if (!std::isfinite(decoded[i]) || decoded[i] < 0)
            return where() + ": decoded channel " + std::to_string(i) + " is not finite and >= 0";
    }

    // decode(encode(x)) lies within half a step of the brightest channel of every channel of x.
    long double max = 0;
    for (int i = 0; i < channels; ++i) max = std::fmax(max, sanitised(in[i]));
    if (exponent == 0) {
        if (static_cast<double>(max) > 1e-32) return where() + ": written as black above 1e-32";
    } else if (exponent == 255 && max >= std::ldexp(1.0L, 127)) {
        // Clamped: channels at or above 2^127 saturate; the others keep the half-step bound.
        const long double half_step = std::ldexp(0.5L, 255 - 136);
        for (int i = 0; i < channels; ++i) {
            const long double v = sanitised(in[i]);
            if (v >= std::ldexp(1.0L, 127)) {
                if (expected[i] != 255)
                    return where() + ": a channel at or above 2^127 did not saturate";
            } else if (std::fabs(static_cast<long double>(decoded[i]) - v) > half_step) {
                return where() + ": channel " + std::to_string(i) +
                       " of a clamped pixel decodes further than half a step from the input";
            }
        }
    } else {
        const long double half_step = std::ldexp(0.5L, exponent - 136);
        for (int i = 0; i < channels; ++i)
            if (std::fabs(static_cast<long double>(decoded[i]) - sanitised(in[i])) > half_step)
                return where() + ": channel " + std::to_string(i) +
                       " decodes further than half a step from the input";
    }

    // Encoding what was decoded gives the same bytes again, with one exception inherited from
    // Radiance: the lowest bin (E = 22, largest mantissa 207) is centred below the 1e-32 black
    // threshold, so its decoded value re-encodes as black.
    uint8_t again[kMaxChannels + 1];
    encode_pixel_reference(decoded, channels, again);
    float decoded_max = 0;
    for (int i = 0; i < channels; ++i) decoded_max = std::fmax(decoded_max, decoded[i]);
    const bool below_threshold = exponent != 0 && static_cast<double>(decoded_max) <= 1e-32;
    if (below_threshold) {
        if (exponent != 22 || again[channels] != 0)
            return where() + ": only the lowest bin may decode below the black threshold";
    } else if (std::memcmp(again, expected, nb) != 0)
        return where() + ": encode(decode(" + bytes_of(expected, nb) + ")) gave" +
               bytes_of(again, nb);
    return "";
}

std::string check_batch(const float* in, size_t count, int channels) {
    const size_t nb = static_cast<size_t>(channels) + 1;
    std::vector<uint8_t> expected(count * nb), got(count * nb);
    for (size_t p = 0; p < count; ++p)
        reference_encode(in + p * channels, channels, &expected[p * nb]);
    encode_pixels(in, count, channels, got.data());
    for (size_t p = 0; p < count; ++p)
        if (std::memcmp(&got[p * nb], &expected[p * nb], nb) != 0)
            return bits_of(in + p * channels, channels) + ": encode_pixels of " +
                   std::to_string(count) + " pixels gave" +
                   bytes_of(&got[p * nb], static_cast<int>(nb)) + " for pixel " +
                   std::to_string(p) + ", exact truncation is" +
                   bytes_of(&expected[p * nb], static_cast<int>(nb));
    std::vector<float> decoded(count * channels);
    for (bool offset : {true, false}) {
        decode_pixels(expected.data(), count, channels, decoded.data(),
                      offset ? DecodeMode::Radiance : DecodeMode::NoOffset);
        for (size_t p = 0; p < count; ++p)
            for (int i = 0; i < channels; ++i) {
                const float want =
                    reference_decode(expected[p * nb + i], expected[p * nb + channels], offset);
                if (std::memcmp(&decoded[p * channels + i], &want, 4) != 0)
                    return "decode_pixels of " + std::to_string(count) + " pixels: pixel " +
                           std::to_string(p) + bytes_of(&expected[p * nb], static_cast<int>(nb)) +
                           " channel " + std::to_string(i) + " differs from the exact value";
            }
    }
    return "";
}

std::string BatchCollector::add(const float* px) {
    std::memcpy(pixels_ + held_ * channels_, px, sizeof(float) * channels_);
    return ++held_ == kBatch ? flush() : "";
}

std::string BatchCollector::flush() {
    const size_t n = held_;
    held_ = 0;
    return n ? check_batch(pixels_, n, channels_) : "";
}

}  // namespace radiance::numeric
