// SPDX-License-Identifier: Apache-2.0
// What the benchmark times: the whole calls a program makes to decode, encode, or open and close a
// picture, through this project's library or through OpenImageIO by format name (this project's
// plugin "radiance", OIIO's builtin "hdr", "openexr" for the reference points). Whole means from
// nothing to nothing: create, open, read or write, close and destroy, as a user pays it.
#pragma once

#include <string>
#include <vector>

#include "radiance/pixel_codec.hpp"
#include "raw_image.hpp"

namespace bench {

struct Peer {
    std::string key;  // as benchmark names and the report show it: lib, plugin, builtin, ...
    bool library = false;
    radiance::DecodeMode decode_mode = radiance::DecodeMode::Radiance;  // library only
    std::string format;                                                 // OIIO format name
    std::string compression;                                            // OpenEXR only
    bool half = false;                                                  // OpenEXR only
    bool one_thread = false;  // a reference point, measured on one thread only
    bool openexr() const { return format == "openexr"; }
};

// The peers of each operation. OpenEXR half and float, uncompressed, zip and piz, are what other
// storage costs and gives on the same pixels; they read OpenEXR files written from the exact
// values.
std::vector<Peer> decode_peers(bool with_openexr);
std::vector<Peer> encode_peers(bool with_openexr);
std::vector<Peer> open_close_peers();
Peer openexr_peer(bool half, const std::string& compression);

// OIIO's "threads" attribute (and OpenEXR's "exr_threads"), which the plugin and OIIO's readers
// follow; the library takes the count in its options instead.
void use_oiio_threads(int threads);

// Each call returns "" on success, or what failed, naming the file.
// Size of the picture as the peer sees it: scanline length and count.
std::string probe(const Peer& peer, const std::string& file, int* width, int* height);
// Decode the whole picture into out: width * height * 3 floats in file scanline order.
std::string decode_whole(const Peer& peer, const std::string& file, int threads, float* out,
                         size_t floats);
// Encode image as a new standard-orientation file.
std::string encode_whole(const Peer& peer, const FloatImage& image, int threads,
                         const std::string& file);
// Create and open (header and resolution only), then close.
std::string open_close(const Peer& peer, const std::string& file, int threads);

}  // namespace bench
