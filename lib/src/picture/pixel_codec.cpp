#include "radiance/pixel_codec.hpp"

#include <array>
#include <cstring>

namespace radiance {
namespace {

uint32_t float_bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

float bits_float(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// 2^(e - 136) for e = 1..255, exactly (entries 1..9 are denormals); entry 0 is 0 so that an
// exponent byte of 0 decodes to black whatever the mantissas say.
const std::array<float, 256>& exponent_scale() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int e = 1; e < 256; ++e) {
            const int p = e - 136;  // -135 .. 119
            t[static_cast<size_t>(e)] =
                p >= -126 ? bits_float(static_cast<uint32_t>(p + 127) << 23)
                          : bits_float(uint32_t(1) << (p + 149));  // denormal: 2^p = 2^-149 << ...
        }
        return t;
    }();
    return table;
}

// The biased exponent field of a sanitised (non-negative, non-NaN) channel value.
int exponent_field(float v) { return static_cast<int>(float_bits(v) >> 23); }

// floor(v * 2^(8 - e)) where e is the frexp exponent of the pixel's maximum, given as its biased
// float exponent field max_field (e = max_field - 126). v <= max, so the result is below 256
// unless the maximum clamps.
uint32_t mantissa_byte(float v, int max_field) {
    const uint32_t bits = float_bits(v);
    const int field = static_cast<int>(bits >> 23);
    if (field == 0) return 0;  // zero or denormal: far below one step of a maximum above 1e-32
    const uint32_t significand = (bits & 0x7fffffu) | 0x800000u;
    // v = significand * 2^(field - 150); times 2^(8 - e) = 2^(134 - max_field).
    const int shift = 16 + max_field - field;
    return shift < 32 ? significand >> shift : 0;
}

// Radiance's threshold: a pixel whose largest component is at most 1e-32 is written as black.
constexpr double kBlackThreshold = 1e-32;
// Exponent field of 2^127: from here on Radiance's exponent byte would wrap to 0.
constexpr int kOverflowField = 254;

}  // namespace

void decode_pixel_reference(const uint8_t* bytes, int channels, float* out, DecodeMode mode) {
    const float scale = exponent_scale()[bytes[channels]];
    const float offset = mode == DecodeMode::Radiance ? 0.5f : 0.0f;
    for (int i = 0; i < channels; ++i) out[i] = (static_cast<float>(bytes[i]) + offset) * scale;
}

void encode_pixel_reference(const float* in, int channels, uint8_t* bytes) {
    float v[kMaxSpectralChannels];
    float max = 0;
    for (int i = 0; i < channels; ++i) {
        v[i] = in[i] > 0 ? in[i] : 0.0f;  // NaN, negatives and -0 become 0
        if (v[i] > max) max = v[i];
    }
    if (static_cast<double>(max) <= kBlackThreshold) {
        std::memset(bytes, 0, static_cast<size_t>(channels) + 1);
        return;
    }
    int max_field = exponent_field(max);
    if (max_field >= kOverflowField) {
        // Clamp: the largest exponent, and mantissas saturated at 255 (Inf lands here too).
        max_field = kOverflowField - 1;
        for (int i = 0; i < channels; ++i) {
            const uint32_t m = exponent_field(v[i]) >= kOverflowField ? 255u : mantissa_byte(v[i], max_field);
            bytes[i] = static_cast<uint8_t>(m > 255 ? 255 : m);
        }
        bytes[channels] = 255;
        return;
    }
    for (int i = 0; i < channels; ++i) bytes[i] = static_cast<uint8_t>(mantissa_byte(v[i], max_field));
    bytes[channels] = static_cast<uint8_t>(max_field + 2);  // e + 128 with e = field - 126
}

void decode_pixels(const uint8_t* bytes, size_t count, int channels, float* out, DecodeMode mode) {
    const std::array<float, 256>& scale = exponent_scale();
    const float offset = mode == DecodeMode::Radiance ? 0.5f : 0.0f;
    if (channels == 3) {
        for (size_t p = 0; p < count; ++p, bytes += 4, out += 3) {
            const float s = scale[bytes[3]];
            out[0] = (static_cast<float>(bytes[0]) + offset) * s;
            out[1] = (static_cast<float>(bytes[1]) + offset) * s;
            out[2] = (static_cast<float>(bytes[2]) + offset) * s;
        }
        return;
    }
    for (size_t p = 0; p < count; ++p, bytes += channels + 1, out += channels)
        decode_pixel_reference(bytes, channels, out, mode);
}

void encode_pixels(const float* in, size_t count, int channels, uint8_t* bytes) {
    for (size_t p = 0; p < count; ++p, in += channels, bytes += channels + 1)
        encode_pixel_reference(in, channels, bytes);
}

}  // namespace radiance
