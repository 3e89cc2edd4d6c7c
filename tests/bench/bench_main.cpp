// SPDX-License-Identifier: Apache-2.0
// radiance-bench: one measurement per process, so the driver (tests/bench/bench_driver.py) can
// read each path's peak memory from the operating system and interleave the peers.
//
//   radiance-bench decode --path P --input F [--threads N] [--exact X.f32] [--save OUT.f32]
//   radiance-bench encode --path P --exact X.f32 --width W --height H --output F [--threads N]
//                         [--compression none|zip|piz] [--half] [--reference R.hdr] [--no-verify]
//   radiance-bench header --path P --input F
//   radiance-bench check  --exact X.f32 --width W --height H (--decoded Y.f32 | --picture P.hdr
//                         [--reference R.hdr])
//   radiance-bench exr-to-raw --input F.exr --output X.f32
//
// Timed commands also take --min-runs N and --min-seconds S (see timing.hpp).
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.hpp"

namespace {

struct Command {
    const char* name;
    int (*run)(const bench::Options&);
};

constexpr Command kCommands[] = {
    {"decode", bench::run_decode},         {"encode", bench::run_encode},
    {"header", bench::run_header},         {"check", bench::run_check},
    {"exr-to-raw", bench::run_exr_to_raw},
};

int usage() {
    std::fprintf(stderr,
                 "usage: radiance-bench decode|encode|header|check|exr-to-raw --options...\n"
                 "(see the comment at the top of tests/bench/bench_main.cpp)\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    for (const Command& c : kCommands) {
        if (std::strcmp(argv[1], c.name) != 0) continue;
        bench::Options options;
        std::string error;
        if (!options.parse(argc, argv, 2, &error)) {
            std::fprintf(stderr, "radiance-bench %s: %s\n", c.name, error.c_str());
            return 2;
        }
        return c.run(options);
    }
    return usage();
}
