// SPDX-License-Identifier: Apache-2.0
// The subcommands of radiance-bench. Each prints one JSON line on standard output (the driver's
// input) and returns the process exit status: 0 on success, 1 when the measured path failed, 2 on
// a usage error.
#pragma once

#include "options.hpp"

namespace bench {

int run_decode(const Options& options);      // time a whole-file decode to float RGB
int run_encode(const Options& options);      // time a whole-file encode from float RGB
int run_header(const Options& options);      // time a header-only open
int run_check(const Options& options);       // errors of another program's output (pvalue)
int run_exr_to_raw(const Options& options);  // exact values of an OpenEXR photo

}  // namespace bench
