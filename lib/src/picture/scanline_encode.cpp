// Scanline encoding, following Radiance 6.0a's writer step by step so the bytes are identical.
#include <algorithm>

#include "radiance/scanline_codec.hpp"

namespace radiance {
namespace {

constexpr int kMinRun = 4;       // shorter repeats are written as literals (or short runs)
constexpr int kLongestRun = 127; // run code 128 + 127 = 255
constexpr int kLongestLiteral = 128;

}  // namespace

void encode_rle_component(const uint8_t* values, int length, int stride, std::vector<uint8_t>* out) {
    auto at = [&](int k) { return values[static_cast<size_t>(k) * static_cast<size_t>(stride)]; };
    int j = 0;  // first value not yet written
    while (j < length) {
        // Find the next run of at least kMinRun equal values at or after j.
        int beg = j;
        int cnt = 0;
        while (beg < length) {
            cnt = 1;
            while (cnt < kLongestRun && beg + cnt < length && at(beg + cnt) == at(beg)) ++cnt;
            if (cnt >= kMinRun) break;
            beg += cnt;
        }
        const bool long_run = beg < length && cnt >= kMinRun;
        // A gap of 2 or 3 equal values before that run (or the end) is written as a short run.
        const int gap = beg - j;
        if (gap > 1 && gap < kMinRun) {
            bool same = true;
            for (int k = j + 1; k < beg && same; ++k) same = at(k) == at(j);
            if (same) {
                out->push_back(static_cast<uint8_t>(128 + gap));
                out->push_back(at(j));
                j = beg;
            }
        }
        while (j < beg) {
            const int n = std::min(beg - j, kLongestLiteral);
            out->push_back(static_cast<uint8_t>(n));
            for (int k = 0; k < n; ++k) out->push_back(at(j + k));
            j += n;
        }
        if (!long_run) break;
        out->push_back(static_cast<uint8_t>(128 + cnt));
        out->push_back(at(beg));
        j = beg + cnt;
    }
}

void encode_scanline4(const uint8_t* pixels, int length, int min_rle_length,
                      std::vector<uint8_t>* out) {
    if (length < min_rle_length || length > kMaxRleLength) {
        out->insert(out->end(), pixels, pixels + static_cast<size_t>(length) * 4);
        return;
    }
    out->push_back(2);
    out->push_back(2);
    out->push_back(static_cast<uint8_t>(length >> 8));
    out->push_back(static_cast<uint8_t>(length & 255));
    for (int c = 0; c < 4; ++c) encode_rle_component(pixels + c, length, 4, out);
}

}  // namespace radiance
