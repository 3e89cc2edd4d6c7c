// SPDX-License-Identifier: Apache-2.0
// The render layers' measured calls and their checks: a depth map (.dpt) or normal map (.nrm)
// decoded to floats and encoded from them by the library, whole calls as a program pays them
// (open + read everything + close; create + write everything + close), and what each gives
// against Radiance's own rcode_depth and rcode_norm.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "manifest.hpp"

namespace bench {

// The library's DepthMapReader or NormalMapReader on `threads` threads (LayerReaderOptions): every
// value of the file, in file order, into out (layer.floats() floats). Returns "" or what failed,
// naming the file.
std::string decode_layer_whole(const Layer& layer, const std::string& file, int threads,
                               float* out);
// The library's DepthMapWriter (REFDEPTH= the layer's) or NormalMapWriter to a new file.
std::string encode_layer_whole(const Layer& layer, const std::vector<float>& values,
                               const std::string& file);

// Where the checked encode is left.
std::string layer_encoded_file(const Manifest& manifest, const Layer& layer);

// Untimed, before anything is timed. Decode: input_bytes, rss_peak_kib, rss_extra_kib, and
// same_as_radiance (the floats' bytes equal those of Radiance's -r decode, when bench.py made one),
// err_max, err_mean, err_pixels and err_unit (what the encoding lost against the exact floats:
// relative error of finite depths, degrees between normals).
// Encode: output_bytes, the memory fields, codes_same_as_radiance (the bytes after the header equal
// those of Radiance's encode of the same floats, and of the layer file). On failure: "error".
nlohmann::json check_layer_decode(const Layer& layer, int threads, const std::vector<float>& exact);
nlohmann::json check_layer_encode(const Manifest& manifest, const Layer& layer,
                                  const std::vector<float>& exact);
// Radiance's own outputs: their sizes, and (for the encode) whether its codes equal the layer
// file's.
nlohmann::json check_layer_process_decode(const Layer& layer, const std::string& raw);
nlohmann::json check_layer_process_encode(const Layer& layer, const std::string& file);

// Read the raw floats a layer is encoded from (layer.floats() of them).
std::string load_layer_floats(const std::string& path, const Layer& layer, std::vector<float>* out);

}  // namespace bench
