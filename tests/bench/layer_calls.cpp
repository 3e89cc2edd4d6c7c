// SPDX-License-Identifier: Apache-2.0
#include "layer_calls.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <type_traits>

#include "memory_probe.hpp"
#include "prepare.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/normal_map.hpp"
#include "raw_image.hpp"

namespace bench {
namespace {

std::string described(const radiance::Status& s) { return s.ok() ? "" : s.describe(); }
nlohmann::json failure(const std::string& error) { return {{"error", error}}; }

template <class Reader>
std::string read_all(const Layer& layer, const std::string& file, int threads, float* out) {
    radiance::LayerReaderOptions options;
    options.threads = threads;
    std::unique_ptr<Reader> reader;
    if (std::string e = described(Reader::open_file(file, options, &reader)); !e.empty()) return e;
    if (reader->scanline_length() != layer.width || reader->scanline_count() != layer.height)
        return file + ": not " + std::to_string(layer.width) + " by " +
               std::to_string(layer.height) + " pixels";
    if constexpr (std::is_same_v<Reader, radiance::DepthMapReader>)
        return described(reader->read_depths(0, reader->scanline_count(), out));
    else return described(reader->read_normals(0, reader->scanline_count(), out));
}

std::string file_contents(const std::string& path, std::string* out) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return path + ": cannot be read";
    out->assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    return "";
}

// The codes: the last bytes of the file, 2 or 4 a pixel (nothing follows them).
std::string stored_codes(const Layer& layer, const std::string& path, std::string* out) {
    if (std::string e = file_contents(path, out); !e.empty()) return e;
    const size_t bytes =
        layer.floats() / static_cast<size_t>(layer.channels()) * (layer.kind == "depth" ? 2 : 4);
    if (out->size() < bytes) return path + ": shorter than its codes";
    out->erase(0, out->size() - bytes);
    return "";
}

int64_t file_bytes(const std::string& path) {
    std::error_code e;
    const auto size = std::filesystem::file_size(path, e);
    return e ? -1 : static_cast<int64_t>(size);
}

// What the encoding lost, over the pixels with a surface: depth as relative error (of finite
// depths), normals as the angle in degrees between the decoded and the exact direction.
void add_errors(const Layer& layer, const std::vector<float>& exact, const float* got,
                nlohmann::json* result) {
    double worst = 0, sum = 0;
    int64_t n = 0;
    if (layer.kind == "depth") {
        for (size_t i = 0; i < exact.size(); ++i) {
            if (!(exact[i] > 0) || exact[i] >= radiance::kInfiniteDepth / 2) continue;
            const double e = std::fabs(static_cast<double>(got[i]) - exact[i]) / exact[i];
            worst = std::max(worst, e);
            sum += e;
            ++n;
        }
    } else {
        for (size_t i = 0; i + 2 < exact.size(); i += 3) {
            double dot = 0, a = 0, b = 0;
            for (int c = 0; c < 3; ++c) {
                dot += static_cast<double>(exact[i + c]) * got[i + c];
                a += static_cast<double>(exact[i + c]) * exact[i + c];
                b += static_cast<double>(got[i + c]) * got[i + c];
            }
            if (a == 0 || b == 0) continue;
            const double e =
                std::acos(std::clamp(dot / std::sqrt(a * b), -1.0, 1.0)) * 180 / 3.14159265358979;
            worst = std::max(worst, e);
            sum += e;
            ++n;
        }
    }
    (*result)["err_max"] = worst;
    (*result)["err_mean"] = n ? sum / static_cast<double>(n) : 0;
    (*result)["err_pixels"] = n;
    (*result)["err_unit"] = layer.kind == "depth" ? "relative" : "degrees";
}

void add_memory(const ResidentMemory& m, nlohmann::json* result) {
    (*result)["rss_peak_kib"] = m.peak_kib;
    (*result)["rss_extra_kib"] = m.extra_kib;
}

}  // namespace

std::string load_layer_floats(const std::string& path, const Layer& layer,
                              std::vector<float>* out) {
    std::string bytes;
    if (std::string e = file_contents(path, &bytes); !e.empty()) return e;
    if (bytes.size() != layer.floats() * sizeof(float))
        return path + ": holds " + std::to_string(bytes.size()) + " bytes, not " +
               std::to_string(layer.floats()) + " floats";
    out->resize(layer.floats());
    std::memcpy(out->data(), bytes.data(), bytes.size());
    return "";
}

std::string decode_layer_whole(const Layer& layer, const std::string& file, int threads,
                               float* out) {
    return layer.kind == "depth" ? read_all<radiance::DepthMapReader>(layer, file, threads, out)
                                 : read_all<radiance::NormalMapReader>(layer, file, threads, out);
}

std::string encode_layer_whole(const Layer& layer, const std::vector<float>& values,
                               const std::string& file) {
    std::unique_ptr<radiance::ByteSink> sink;
    if (std::string e = described(radiance::open_file_sink(file, &sink)); !e.empty()) return e;
    radiance::InfoHeader header;
    header.add_line("radiance-bench encode");
    radiance::Resolution resolution;
    resolution.xres = layer.width;
    resolution.yres = layer.height;
    if (layer.kind == "depth") {
        std::unique_ptr<radiance::DepthMapWriter> writer;
        if (std::string e = described(radiance::DepthMapWriter::open(
                sink.get(), header, layer.reference_depth, resolution, {}, &writer));
            !e.empty())
            return e;
        if (std::string e = described(writer->write_depths(layer.height, values.data()));
            !e.empty())
            return e;
        return described(writer->finish());
    }
    std::unique_ptr<radiance::NormalMapWriter> writer;
    if (std::string e =
            described(radiance::NormalMapWriter::open(sink.get(), header, resolution, {}, &writer));
        !e.empty())
        return e;
    if (std::string e = described(writer->write_normals(layer.height, values.data())); !e.empty())
        return e;
    return described(writer->finish());
}

std::string layer_encoded_file(const Manifest& manifest, const Layer& layer) {
    return output_path(manifest,
                       layer.name + "/encode-lib-t1" + (layer.kind == "depth" ? ".dpt" : ".nrm"));
}

nlohmann::json check_layer_decode(const Layer& layer, int threads,
                                  const std::vector<float>& exact) {
    std::vector<float> out = warmed_buffer(layer.floats());
    std::string error = decode_layer_whole(layer, layer.file, threads, out.data());
    if (!error.empty()) return failure(error);
    nlohmann::json result = {{"input_bytes", file_bytes(layer.file)}};
    add_memory(measure_resident(
                   [&] { error = decode_layer_whole(layer, layer.file, threads, out.data()); }),
               &result);
    if (!error.empty()) return failure(error);
    add_errors(layer, exact, out.data(), &result);
    for (const auto& [key, outputs] : layer.processes) {
        if (outputs.decoded.empty()) continue;
        std::string theirs;
        if (std::string e = file_contents(outputs.decoded, &theirs); !e.empty()) return failure(e);
        result["same_as_radiance"] = theirs.size() == out.size() * sizeof(float) &&
                                     std::memcmp(theirs.data(), out.data(), theirs.size()) == 0;
    }
    return result;
}

nlohmann::json check_layer_encode(const Manifest& manifest, const Layer& layer,
                                  const std::vector<float>& exact) {
    const std::string file = layer_encoded_file(manifest, layer);
    remove_earlier_output(file);
    std::string error = encode_layer_whole(layer, exact, file);
    if (!error.empty()) return failure(error);
    remove_earlier_output(file);
    nlohmann::json result;
    add_memory(measure_resident([&] { error = encode_layer_whole(layer, exact, file); }), &result);
    if (!error.empty()) return failure(error);
    result["output_bytes"] = file_bytes(file);
    std::string mine, reference;
    if (std::string e = stored_codes(layer, file, &mine); !e.empty()) return failure(e);
    if (std::string e = stored_codes(layer, layer.file, &reference); !e.empty()) return failure(e);
    bool same = mine == reference;
    for (const auto& [key, outputs] : layer.processes) {
        if (outputs.encoded.empty()) continue;
        std::string theirs;
        if (std::string e = stored_codes(layer, outputs.encoded, &theirs); !e.empty())
            return failure(e);
        same = same && mine == theirs;
    }
    result["codes_same_as_radiance"] = same;
    return result;
}

nlohmann::json check_layer_process_decode(const Layer& layer, const std::string& raw) {
    nlohmann::json result = {{"input_bytes", file_bytes(layer.file)}};
    if (file_bytes(raw) != static_cast<int64_t>(layer.floats() * sizeof(float)))
        return failure(raw + ": not " + std::to_string(layer.floats()) + " floats");
    return result;
}

nlohmann::json check_layer_process_encode(const Layer& layer, const std::string& file) {
    nlohmann::json result = {{"output_bytes", file_bytes(file)}};
    std::string theirs, reference;
    if (std::string e = stored_codes(layer, file, &theirs); !e.empty()) return failure(e);
    if (std::string e = stored_codes(layer, layer.file, &reference); !e.empty()) return failure(e);
    result["codes_same_as_radiance"] = theirs == reference;
    return result;
}

}  // namespace bench
