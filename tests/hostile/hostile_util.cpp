// SPDX-License-Identifier: Apache-2.0
#include "hostile_util.hpp"

#include <fstream>
#include <iterator>

#include "test_support.hpp"

namespace radiance::hostile {

std::string corpus_file(const std::string& relative) {
    const std::string path = test::shared_path("corpus/" + relative);
    std::ifstream probe(path, std::ios::binary);
    return probe ? path : std::string();
}

std::vector<uint8_t> file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
}

}  // namespace radiance::hostile
