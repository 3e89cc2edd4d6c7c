// SPDX-License-Identifier: Apache-2.0
// Fuzz the render-layer readers: the same bytes as a depth map, a normal map, an identifier map
// and a z-buffer, with limits small enough that no input can make the fuzzer allocate much.
// Properties: never crash; errors name the source and an offset inside the input; one scanline at
// a time, all at once and through a windowed source agree to the bit; depths are non-negative,
// normals of length 1 (or 0: no surface), indices fit their width.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_sources.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/zbuffer.hpp"

using namespace radiance;

namespace {

LayerReaderOptions small_limits() {
    LayerReaderOptions o;
    o.limits.header.max_bytes = 1 << 16;
    o.limits.max_dimension = 1 << 12;
    o.limits.max_image_bytes = 1 << 22;
    o.limits.max_scanline_bytes = 1 << 16;
    return o;
}

void check_error(const Status& s, size_t size) {
    FUZZ_CHECK(!s.ok());
    FUZZ_CHECK(s.error().source == "fuzz.map");
    FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Read every scanline of `reader` with `read` three ways; returns the values.
template <class Reader, class T, class Read>
std::vector<T> read_all(const Reader& one, const Reader& windowed, size_t per_pixel, Read read) {
    const int count = one.scanline_count();
    const size_t line = size_t(one.scanline_length()) * per_pixel;
    std::vector<T> by_line(line * size_t(count)), all(by_line.size()), other(by_line.size());
    for (int s = 0; s < count; ++s) FUZZ_CHECK(read(one, s, s + 1, by_line.data() + line * s).ok());
    FUZZ_CHECK(read(one, 0, count, all.data()).ok());
    FUZZ_CHECK(read(windowed, 0, count, other.data()).ok());
    FUZZ_CHECK(same_bits(by_line, all));
    FUZZ_CHECK(same_bits(by_line, other));
    return all;
}

template <class Reader>
bool open_both(const uint8_t* data, size_t size, std::unique_ptr<Reader>* one,
               std::unique_ptr<Reader>* windowed) {
    const Status s = Reader::open(memory_source(data, size, "fuzz.map"), small_limits(), one);
    if (!s.ok()) {
        check_error(s, size);
        return false;
    }
    FUZZ_CHECK(
        Reader::open(fuzz::windowed_source(data, size, "fuzz.map"), small_limits(), windowed).ok());
    return true;
}

void depth(const uint8_t* data, size_t size) {
    std::unique_ptr<DepthMapReader> one, windowed;
    if (!open_both(data, size, &one, &windowed)) return;
    const std::vector<float> d = read_all<DepthMapReader, float>(
        *one, *windowed, 1,
        [](const DepthMapReader& r, int b, int e, float* out) { return r.read_depths(b, e, out); });
    for (float v : d) FUZZ_CHECK(v >= 0 && v <= kInfiniteDepth);
    if (one->world_position_status().ok())
        read_all<DepthMapReader, float>(*one, *windowed, 3,
                                        [](const DepthMapReader& r, int b, int e, float* out) {
                                            return r.read_world_positions(b, e, out);
                                        });
    else  // about the header as a whole, not a byte of it
        FUZZ_CHECK(one->world_position_status().error().source == "fuzz.map");
}

void normals(const uint8_t* data, size_t size) {
    std::unique_ptr<NormalMapReader> one, windowed;
    if (!open_both(data, size, &one, &windowed)) return;
    const std::vector<float> n = read_all<NormalMapReader, float>(
        *one, *windowed, 3, [](const NormalMapReader& r, int b, int e, float* out) {
            return r.read_normals(b, e, out);
        });
    for (size_t i = 0; i < n.size(); i += 3) {
        const double len =
            double(n[i]) * n[i] + double(n[i + 1]) * n[i + 1] + double(n[i + 2]) * n[i + 2];
        FUZZ_CHECK(len == 0 || std::fabs(len - 1) < 1e-5);
    }
}

void identifiers(const uint8_t* data, size_t size) {
    std::unique_ptr<IdentifierMapReader> one, windowed;
    if (!open_both(data, size, &one, &windowed)) return;
    FUZZ_CHECK(one->identifiers() == windowed->identifiers());
    FUZZ_CHECK(one->table_offset() < static_cast<int64_t>(size));
    const std::vector<uint32_t> indices = read_all<IdentifierMapReader, uint32_t>(
        *one, *windowed, 1, [](const IdentifierMapReader& r, int b, int e, uint32_t* out) {
            return r.read_indices(b, e, out);
        });
    for (uint32_t i : indices) FUZZ_CHECK(i < (uint32_t(1) << (8 * one->index_bytes())));
}

// A z-buffer has no header: take the input as one of a width its first byte gives.
void zbuffer(const uint8_t* data, size_t size) {
    if (size < 4) return;
    const int width = 1 + data[0] % 16;
    const int height = static_cast<int>(size / 4 / size_t(width));
    if (height < 1) return;
    std::unique_ptr<ZBufferReader> z;
    const Status s =
        ZBufferReader::open(memory_source(data, size, "fuzz.map"),
                            Resolution{kStandardOrientation, width, height}, small_limits(), &z);
    if (!s.ok()) {
        check_error(s, size);
        return;
    }
    FUZZ_CHECK(size == size_t(width) * size_t(height) * 4);
    std::vector<float> d(size / 4);
    FUZZ_CHECK(z->read_depths(0, height, d.data()).ok());
    FUZZ_CHECK(std::memcmp(d.data(), data, size) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    depth(data, size);
    normals(data, size);
    identifiers(data, size);
    zbuffer(data, size);
    return 0;
}
