// SPDX-License-Identifier: Apache-2.0
#include "hostile_util.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace radiance::hostile {

std::string corpus_file(const std::string& relative) {
    const char* env = std::getenv("RADIANCE_SHARED_DIR");
    const std::string shared = env && *env ? env : RADIANCE_SHARED_DIR;
    const std::string path = shared + "/corpus/" + relative;
    std::ifstream probe(path, std::ios::binary);
    return probe ? path : std::string();
}

std::vector<uint8_t> file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
}

}  // namespace radiance::hostile
