// SPDX-License-Identifier: Apache-2.0
// Helpers for the octree tests: the shared corpus, and octree bytes assembled by hand (written out
// byte by byte from the format spec, independently of the library's writer).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "radiance/byte_io.hpp"
#include "radiance/octree.hpp"
#include "test_support.hpp"

namespace radiance::test {

inline std::string corpus_path(const std::string& name) {
    return shared_path("corpus/radiance-tools/" + name);
}

// The bytes of a corpus file of radiance-tools/; empty if it is absent.
inline std::vector<uint8_t> corpus_bytes(const std::string& name) {
    return shared_bytes("corpus/radiance-tools/" + name);
}

// The test needs these corpus bytes: skip without them, or fail in strict mode.
#define REQUIRE_CORPUS(bytes, name) \
    RADIANCE_REQUIRE_REFERENCE(!(bytes).empty(), ::radiance::test::corpus_path(name))

// Octree bytes built up item by item.
struct Bytes {
    std::vector<uint8_t> data;
    Bytes& text(const std::string& s) {
        data.insert(data.end(), s.begin(), s.end());
        return *this;
    }
    Bytes& str(const std::string& s) {  // NUL-terminated
        text(s);
        data.push_back(0);
        return *this;
    }
    Bytes& raw(std::initializer_list<int> bytes) {
        for (int b : bytes) data.push_back(static_cast<uint8_t>(b));
        return *this;
    }
    Bytes& be(int64_t value, int size) {  // big-endian, low `size` bytes
        for (int i = size - 1; i >= 0; --i)
            data.push_back(static_cast<uint8_t>(static_cast<uint64_t>(value) >> (8 * i)));
        return *this;
    }
    // The standard header, magic for `object_size`, a cube and a file list.
    Bytes& preamble(int object_size, const std::vector<std::string>& files,
                    const std::string& size = "4") {
        text("#?RADIANCE\noconv test\nFORMAT=Radiance_octree\n\n");
        be(283 + object_size, 2);
        str("0").str("0").str("0").str(size);
        for (const auto& f : files) str(f);
        return str("");
    }
};

inline Status read_bytes(const std::vector<uint8_t>& bytes, Octree* out, unsigned load = kOctreeAll,
                         const std::string& name = "test.oct") {
    auto source = memory_source(bytes.data(), bytes.size(), name);
    OctreeReadOptions options;
    options.load = load;
    return read_octree(*source, options, out);
}

}  // namespace radiance::test
