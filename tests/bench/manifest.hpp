// SPDX-License-Identifier: Apache-2.0
// What one run of radiance-bench is asked to do, as tests/bench/bench.py writes it (JSON):
//
//   {"work": DIR, "results": FILE, "checks": bool, "threads": [1, 2], "peers": [KEY...],
//    "tasks":  [{"task": "exr_to_raw" or "flatten", "from": F, "to": F}],
//    "inputs": [{"name": N, "picture": F, "exact": F, "width": W, "height": H,
//                "openexr": bool, "limit": bool,
//                "processes": {KEY: {"decoded": RAW, "encoded": F}}}],
//    "layers": [{"name": N, "kind": "depth" or "normal", "file": F, "exact": F, "width": W,
//                "height": H, "reference_depth": "1/meter",
//                "processes": {KEY: {"decoded": RAW, "encoded": F}}}]}
#pragma once

#include <cstddef>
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

// A render layer in Radiance's own encoding (a .dpt or .nrm rcode_depth or rcode_norm wrote), with
// the floats it was encoded from.
struct Layer {
    std::string name;   // no '/', as for inputs
    std::string kind;   // "depth" (one float a pixel) or "normal" (three)
    std::string file;   // what the decoders read
    std::string exact;  // the floats the encoders are given: what rcode_* encoded into `file`
    int width = 0;
    int height = 0;
    std::string reference_depth;  // depth only: REFDEPTH=, as given to rcode_depth -d
    // Radiance's programs' outputs, timed by bench.py: the raw float decode of `file` (rcode_* -r)
    // and an encode of `exact`. The library's decode and encode must give the same bytes.
    std::map<std::string, Input::ProcessOutputs> processes;
    int channels() const { return kind == "normal" ? 3 : 1; }
    size_t floats() const {
        return static_cast<size_t>(width) * static_cast<size_t>(height) *
               static_cast<size_t>(channels());
    }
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
    std::vector<Layer> layers;
};

// Returns what is wrong with the file, or "".
std::string read_manifest(const std::string& path, Manifest* out);

}  // namespace bench
