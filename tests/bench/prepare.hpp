// SPDX-License-Identifier: Apache-2.0
// Files the measurements need that only a library can make: the exact values of an OpenEXR photo,
// a flat-scanline copy of a picture, and the OpenEXR files the OpenEXR decode peers read.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "manifest.hpp"
#include "whole_calls.hpp"

namespace bench {

// "exr_to_raw": the photo's first three channels as exact values, with what RGBE cannot hold
// (negative, NaN, infinite) replaced by 0; reports width, height and replaced_values.
// "flatten": the same RGBE pixels with every scanline stored flat (no run-length encoding), as
// rgbe.c's plain writer, GEGL and others write them; reports width and height.
// On failure the result holds "error".
nlohmann::json run_task(const Task& task);

// Where the OpenEXR decode peer reads this input's pixels, written from its exact values.
std::string openexr_reference(const Manifest& manifest, const Input& input, const Peer& peer);
// Writes every OpenEXR reference of the inputs that ask for them; returns what failed, or "".
std::string make_openexr_references(const Manifest& manifest);

// Where an output named `relative` goes in the work directory (which it makes).
std::string output_path(const Manifest& manifest, const std::string& relative);
// Encoders are timed writing a new file: writing over an earlier one would add the file system's
// truncation of it (several ms for a few MB on ext4), which is no part of encoding.
void remove_earlier_output(const std::string& path);

}  // namespace bench
