// SPDX-License-Identifier: Apache-2.0
#include "checks.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "accuracy.hpp"
#include "memory_probe.hpp"
#include "prepare.hpp"
#include "radiance/picture_reader.hpp"

namespace bench {
namespace {

nlohmann::json failure(const std::string& error) { return {{"error", error}}; }

void add_errors(const FloatImage& exact, const float* got, nlohmann::json* result) {
    const ErrorStats s = brightest_channel_error(exact.rgb.data(), got, exact.pixel_count());
    (*result)["err_max"] = s.max_abs_relative;
    (*result)["err_mean"] = s.mean_abs_relative;
    (*result)["err_bias"] = s.bias;
    (*result)["err_pixels"] = s.pixels;
    (*result)["err_black"] = s.black;
}

void add_memory(const ResidentMemory& m, nlohmann::json* result) {
    (*result)["rss_peak_kib"] = m.peak_kib;
    (*result)["rss_extra_kib"] = m.extra_kib;
}

int64_t file_bytes(const std::string& path) {
    std::error_code e;
    const auto size = std::filesystem::file_size(path, e);
    return e ? -1 : static_cast<int64_t>(size);
}

// The stored RGBE bytes of every pixel, and everything after the resolution line.
std::string read_stored(const std::string& path, const FloatImage& exact,
                        std::vector<uint8_t>* pixels, std::vector<uint8_t>* records) {
    std::unique_ptr<radiance::PictureReader> reader;
    if (radiance::Status s = radiance::PictureReader::open_file(path, {}, &reader); !s.ok())
        return s.describe();
    if (reader->scanline_length() != exact.width || reader->scanline_count() != exact.height ||
        reader->channels() != 3)
        return path + ": is not a " + std::to_string(exact.width) + "x" +
               std::to_string(exact.height) + " RGB picture";
    pixels->assign(exact.pixel_count() * 4, 0);
    if (radiance::Status s = reader->read_scanline_bytes(0, exact.height, pixels->data()); !s.ok())
        return s.describe();
    std::ifstream file(path, std::ios::binary);
    records->assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (static_cast<int64_t>(records->size()) < reader->data_offset())
        return path + ": shorter than its header";
    records->erase(records->begin(), records->begin() + reader->data_offset());
    return "";
}

std::string judge_rgbe(const std::string& file, const std::string& reference,
                       const FloatImage& exact, nlohmann::json* result) {
    std::vector<uint8_t> pixels, records, ref_pixels, ref_records;
    if (std::string e = read_stored(file, exact, &pixels, &records); !e.empty()) return e;
    if (std::string e = read_stored(reference, exact, &ref_pixels, &ref_records); !e.empty())
        return e;
    int64_t differing = 0;
    for (size_t i = 0; i < pixels.size(); i += 4)
        differing += !std::equal(&pixels[i], &pixels[i] + 4, &ref_pixels[i]);
    (*result)["pixels_differing_from_reference"] = differing;
    (*result)["records_identical_to_reference"] = records == ref_records;
    std::vector<float> decoded(exact.rgb.size());
    radiance::decode_pixels(pixels.data(), exact.pixel_count(), 3, decoded.data(),
                            radiance::DecodeMode::Radiance);
    add_errors(exact, decoded.data(), result);
    return "";
}

std::string judge_openexr(const std::string& file, const FloatImage& exact,
                          nlohmann::json* result) {
    std::vector<float> decoded(exact.rgb.size());
    if (std::string e =
            decode_whole(openexr_peer(false, ""), file, 1, decoded.data(), decoded.size());
        !e.empty())
        return e;
    add_errors(exact, decoded.data(), result);
    return "";
}

}  // namespace

std::string encoded_file(const Manifest& manifest, const Input& input, const Peer& peer,
                         int threads) {
    return output_path(manifest, input.name + "/encode-" + peer.key + "-t" +
                                     std::to_string(threads) + (peer.openexr() ? ".exr" : ".hdr"));
}

nlohmann::json check_decode(const Manifest& manifest, const Input& input, const Peer& peer,
                            int threads, const FloatImage& exact) {
    const std::string file =
        peer.openexr() ? openexr_reference(manifest, input, peer) : input.picture;
    int width = 0, height = 0;
    if (std::string e = probe(peer, file, &width, &height); !e.empty()) return failure(e);
    if (width != input.width || height != input.height)
        return failure(file + ": read as " + std::to_string(width) + "x" + std::to_string(height) +
                       ", not " + std::to_string(input.width) + "x" + std::to_string(input.height));
    std::vector<float> out = warmed_buffer(exact.rgb.size());
    std::string error = decode_whole(peer, file, threads, out.data(), out.size());
    if (!error.empty()) return failure(error);
    nlohmann::json result = {{"input_bytes", file_bytes(file)}};
    add_memory(measure_resident(
                   [&] { error = decode_whole(peer, file, threads, out.data(), out.size()); }),
               &result);
    if (!error.empty()) return failure(error);
    add_errors(exact, out.data(), &result);
    return result;
}

nlohmann::json check_encode(const Manifest& manifest, const Input& input, const Peer& peer,
                            int threads, const FloatImage& exact) {
    const std::string file = encoded_file(manifest, input, peer, threads);
    remove_earlier_output(file);
    std::string error = encode_whole(peer, exact, threads, file);
    if (!error.empty()) return failure(error);
    remove_earlier_output(file);
    nlohmann::json result;
    add_memory(measure_resident([&] { error = encode_whole(peer, exact, threads, file); }),
               &result);
    if (!error.empty()) return failure(error);
    result["output_bytes"] = file_bytes(file);
    error = peer.openexr() ? judge_openexr(file, exact, &result)
                           : judge_rgbe(file, input.picture, exact, &result);
    if (!error.empty()) return failure(error);
    return result;
}

nlohmann::json check_process_decode(const Input& input, const std::string& raw,
                                    const FloatImage& exact) {
    FloatImage decoded;
    if (std::string e = load_raw_rgb(raw, input.width, input.height, &decoded); !e.empty())
        return failure(e);
    nlohmann::json result = {{"input_bytes", file_bytes(input.picture)}};
    add_errors(exact, decoded.rgb.data(), &result);
    return result;
}

nlohmann::json check_process_encode(const Input& input, const std::string& file,
                                    const FloatImage& exact) {
    nlohmann::json result = {{"output_bytes", file_bytes(file)}};
    if (std::string e = judge_rgbe(file, input.picture, exact, &result); !e.empty())
        return failure(e);
    return result;
}

nlohmann::json check_open_close(const Input& input, const Peer& peer, int threads) {
    if (std::string e = open_close(peer, input.picture, threads); !e.empty()) return failure(e);
    return nlohmann::json::object();
}

}  // namespace bench
