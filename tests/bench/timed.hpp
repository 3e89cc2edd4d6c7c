// SPDX-License-Identifier: Apache-2.0
// The timed measurements, as Google Benchmark benchmarks named <op>/<input>/<peer>/threads:<n>:
//   decode  whole-call decode to float RGB (real time)
//   encode  whole-call encode to a new file (manual time: removing the earlier file is not timed)
//   open    create, open and close (real time)
//   limit   the physical limit of a decode: memcpy of the file's bytes (from its page-cache
//           mapping) and memset of its floats, into the buffers the decoders use
// and for each render layer (a .dpt or .nrm) the library's decode and encode and the same limit.
// Each reports the median and the best ("best") over its repetitions as well as every repetition.
#pragma once

#include <nlohmann/json.hpp>

#include "manifest.hpp"

namespace bench {

std::string benchmark_name(const std::string& op, const Input& input, const std::string& peer,
                           int threads);

// Registers every measurement of the manifest's inputs; with checks, only those whose check
// passed. Returns what failed (an input's exact values cannot be read), or "".
std::string register_benchmarks(const Manifest& manifest, const nlohmann::json& checks);

}  // namespace bench
