// SPDX-License-Identifier: Apache-2.0
// Checks inside fuzz targets: a broken property must stop the run loudly (libFuzzer records the
// input as a crash), in the fuzzer and in the plain replay executables alike.
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond)                                                                          \
    do {                                                                                          \
        if (!(cond)) {                                                                            \
            std::fprintf(stderr, "%s:%d: fuzz property failed: %s\n", __FILE__, __LINE__, #cond); \
            std::abort();                                                                         \
        }                                                                                         \
    } while (0)
