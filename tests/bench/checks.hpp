// SPDX-License-Identifier: Apache-2.0
// What each measured call gives, found before anything is timed. Every call runs twice untimed: the
// first loads what a process loads once (OIIO's plugin, the file into the page cache), the second
// is measured for resident memory and its output judged: decoders against the exact values,
// encoders by decoding what they wrote (with the library's Radiance decode, so every encoder is
// judged by the same decoder; OpenEXR through OIIO, lossless for what was stored) and comparing
// its bytes with Radiance's own file of the same values.
#pragma once

#include <nlohmann/json.hpp>

#include "manifest.hpp"
#include "raw_image.hpp"
#include "whole_calls.hpp"

namespace bench {

// Fields of the results: err_max, err_mean, err_bias, err_pixels, err_black (see accuracy.hpp),
// rss_peak_kib, rss_extra_kib, input_bytes or output_bytes, and for RGBE encoders
// pixels_differing_from_reference and records_identical_to_reference. On failure: "error".
nlohmann::json check_decode(const Manifest& manifest, const Input& input, const Peer& peer,
                            int threads, const FloatImage& exact);
// Leaves its output at encoded_file(...), for comparing the bytes of one and two threads.
nlohmann::json check_encode(const Manifest& manifest, const Input& input, const Peer& peer,
                            int threads, const FloatImage& exact);
nlohmann::json check_open_close(const Input& input, const Peer& peer, int threads);
// A whole program's outputs (Input::processes): its raw float decode, or the picture it encoded.
nlohmann::json check_process_decode(const Input& input, const std::string& raw,
                                    const FloatImage& exact);
nlohmann::json check_process_encode(const Input& input, const std::string& file,
                                    const FloatImage& exact);

std::string encoded_file(const Manifest& manifest, const Input& input, const Peer& peer,
                         int threads);

}  // namespace bench
