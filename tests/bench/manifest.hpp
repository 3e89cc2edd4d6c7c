// SPDX-License-Identifier: Apache-2.0
// What one run of radiance-bench is asked to do, as tests/bench/bench.py writes it (JSON):
//
//   {"work": DIR, "results": FILE, "checks": bool, "threads": [1, 2], "peers": [KEY...],
//    "tasks":  [{"task": "exr_to_raw" or "flatten", "from": F, "to": F}],
//    "inputs": [{"name": N, "picture": F, "exact": F, "width": W, "height": H,
//                "openexr": bool, "limit": bool,
//                "processes": {KEY: {"decoded": RAW, "encoded": F}}}]}
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bench {

struct Input {
    std::string name;     // no '/': it is one part of each benchmark's name
    std::string picture;  // the RGBE file every decoder reads
    std::string exact;    // the float RGB raster encoders are given and errors are measured against
    int width = 0;        // scanline length
    int height = 0;       // scanline count
    bool openexr = false;  // also time OpenEXR half and float on these pixels
    bool limit = false;    // also time the physical limit: memcpy + memset of the same byte sizes
    // What whole programs (Radiance's pvalue) made of this input, timed by bench.py: a raw float
    // decode of the picture and an encode of the exact values, judged here like every other peer.
    struct ProcessOutputs {
        std::string decoded;
        std::string encoded;
    };
    std::map<std::string, ProcessOutputs> processes;
};

// Files made before anything is measured.
struct Task {
    std::string kind;  // "exr_to_raw": exact values of an OpenEXR photo; "flatten": a flat copy
    std::string from;
    std::string to;
};

struct Manifest {
    std::string work;     // where outputs are written
    std::string results;  // where what the tasks made and the checks found is written (JSON)
    bool checks = true;   // without checks every call is timed, and failures show as errors
    std::vector<int> threads;
    // The peers measured (whole_calls.hpp's keys, "memcpy+memset" for the limit); empty: all.
    std::vector<std::string> peers;
    bool wants(const std::string& peer) const;
    std::vector<Task> tasks;
    std::vector<Input> inputs;
};

// Returns what is wrong with the file, or "".
std::string read_manifest(const std::string& path, Manifest* out);

}  // namespace bench
