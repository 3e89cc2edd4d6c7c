// SPDX-License-Identifier: Apache-2.0
// A plain main for a fuzz target: runs every file named on the command line, or found under a
// directory named there, through LLVMFuzzerTestOneInput once. With the sanitizer build this replays
// the committed regression inputs and the seed corpus as an ordinary ctest test. A path that does
// not exist (the shared corpus's seeds) is reported and left out, or fails the run in strict mode
// (tests/support/test_support.hpp).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// Optional, as in libFuzzer: one-time set-up before the first input.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs_under(const fs::path& root) {
    std::vector<fs::path> found;
    std::error_code ec;
    if (fs::is_regular_file(root, ec)) {
        found.push_back(root);
    } else if (fs::is_directory(root, ec)) {
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(root, ec))
            if (e.is_regular_file(ec)) found.push_back(e.path());
    }
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace

int main(int argc, char** argv) {
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    size_t runs = 0;
    for (int i = 1; i < argc; ++i) {
        std::error_code ec;
        if (!fs::exists(argv[i], ec)) {
            if (radiance::test::strict_mode()) {
                std::printf("FAIL: %s\n",
                            radiance::test::missing_reference_message(argv[i]).c_str());
                return 1;
            }
            std::printf("left out %s: not there\n", argv[i]);
            continue;
        }
        for (const fs::path& p : inputs_under(argv[i])) {
            std::ifstream in(p, std::ios::binary);
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
            std::printf("%s (%zu bytes)\n", p.c_str(), bytes.size());
            std::fflush(stdout);  // so a crash shows which input caused it
            LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
            ++runs;
        }
    }
    std::printf("%zu inputs replayed\n", runs);
    return 0;
}
