// SPDX-License-Identifier: Apache-2.0
// Decode every RGBE byte pattern (2^32 of them, or the exponents named on the command line)
// with the library's decode_pixels and compare each float, bit for bit, with the tests' RGBE
// reference, tests/support/rgbe_reference.hpp: (m + 0.5) * 2^(E - 136) exactly, rounded once to
// float, E = 0 -> 0. Both decode modes. Prints how many patterns were checked.
//
//   decode_sweep                 all 256 exponents (the stress run)
//   decode_sweep 0 1 9 10 255    only these exponents (the CI subset)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "rgbe_reference.hpp"

namespace {

using radiance::DecodeMode;

// Patterns of one exponent: m0 fixed per block, (m1, m2) over all 65536 values.
uint64_t sweep_exponent(int e, DecodeMode mode, uint64_t* failures) {
    float table[256];
    for (int m = 0; m < 256; ++m)
        table[m] = radiance::test::reference_decode(
            static_cast<uint8_t>(m), static_cast<uint8_t>(e), mode == DecodeMode::Radiance);
    uint32_t table_bits[256];
    std::memcpy(table_bits, table, sizeof table);
    std::vector<uint8_t> bytes(65536 * 4);
    std::vector<float> out(65536 * 3);
    uint64_t checked = 0;
    for (int m0 = 0; m0 < 256; ++m0) {
        for (int k = 0; k < 65536; ++k) {
            bytes[4 * k] = static_cast<uint8_t>(m0);
            bytes[4 * k + 1] = static_cast<uint8_t>(k >> 8);
            bytes[4 * k + 2] = static_cast<uint8_t>(k & 255);
            bytes[4 * k + 3] = static_cast<uint8_t>(e);
        }
        radiance::decode_pixels(bytes.data(), 65536, 3, out.data(), mode);
        for (int k = 0; k < 65536; ++k) {
            for (int c = 0; c < 3; ++c) {
                uint32_t got;
                std::memcpy(&got, &out[3 * k + c], 4);
                const uint32_t want = table_bits[bytes[4 * k + c]];
                if (got != want && (*failures)++ < 20)
                    std::printf(
                        "FAIL: pattern %02x %02x %02x %02x channel %d (%s): got %08x want %08x\n",
                        bytes[4 * k], bytes[4 * k + 1], bytes[4 * k + 2], e, c,
                        mode == DecodeMode::Radiance ? "radiance" : "no-offset", got, want);
            }
        }
        checked += 65536;
    }
    return checked;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> exponents;
    for (int i = 1; i < argc; ++i) exponents.push_back(std::atoi(argv[i]));
    if (exponents.empty())
        for (int e = 0; e < 256; ++e) exponents.push_back(e);
    uint64_t failures = 0, checked = 0;
    for (DecodeMode mode : {DecodeMode::Radiance, DecodeMode::NoOffset})
        for (int e : exponents) checked += sweep_exponent(e, mode, &failures);
    std::printf(
        "decode sweep: %llu RGBE patterns (%zu exponents x 2^24 mantissa triples x 2 modes), "
        "%llu mismatches\n",
        static_cast<unsigned long long>(checked), exponents.size(),
        static_cast<unsigned long long>(failures));
    return failures == 0 ? 0 : 1;
}
