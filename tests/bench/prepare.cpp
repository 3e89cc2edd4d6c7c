// SPDX-License-Identifier: Apache-2.0
#include "prepare.hpp"

#include <climits>
#include <cmath>
#include <filesystem>
#include <memory>

#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"
#include "raw_image.hpp"

namespace bench {
namespace {

nlohmann::json failure(const std::string& error) { return {{"error", error}}; }

nlohmann::json exr_to_raw(const Task& task) {
    const Peer exr = openexr_peer(false, "");
    FloatImage image;
    if (std::string e = probe(exr, task.from, &image.width, &image.height); !e.empty())
        return failure(e);
    image.rgb.assign(image.pixel_count() * 3, 0.0f);
    use_oiio_threads(1);
    if (std::string e = decode_whole(exr, task.from, 1, image.rgb.data(), image.rgb.size());
        !e.empty())
        return failure(e);
    int64_t replaced = 0;
    for (float& v : image.rgb) {
        if (!(std::isfinite(v) && v >= 0)) {
            v = 0;
            ++replaced;
        }
    }
    if (std::string e = save_raw_rgb(task.to, image); !e.empty()) return failure(e);
    return {{"width", image.width}, {"height", image.height}, {"replaced_values", replaced}};
}

nlohmann::json flatten(const Task& task) {
    std::unique_ptr<radiance::PictureReader> reader;
    if (radiance::Status s = radiance::PictureReader::open_file(task.from, {}, &reader); !s.ok())
        return failure(s.describe());
    const int width = reader->scanline_length(), height = reader->scanline_count();
    std::vector<uint8_t> bytes(static_cast<size_t>(width) * static_cast<size_t>(height) *
                               static_cast<size_t>(reader->format().bytes_per_pixel()));
    std::unique_ptr<radiance::ByteSink> sink;
    radiance::InfoHeader header;
    header.add_line("radiance-bench: the pixels of " +
                    std::filesystem::path(task.from).filename().string() + ", stored flat");
    radiance::Resolution resolution;
    resolution.xres = width;
    resolution.yres = height;
    radiance::WriterOptions options;
    options.min_rle_length = INT_MAX;  // no scanline is long enough to be run-length encoded
    std::unique_ptr<radiance::PictureWriter> writer;
    radiance::Status s = reader->read_scanline_bytes(0, height, bytes.data());
    if (s.ok()) s = radiance::open_file_sink(task.to, &sink);
    if (s.ok())
        s = radiance::PictureWriter::open(sink.get(), header, reader->format(), resolution, options,
                                          &writer);
    if (s.ok()) s = writer->write_scanline_bytes(height, bytes.data());
    if (s.ok()) s = writer->finish();
    if (!s.ok()) return failure(s.describe());
    return {{"width", width}, {"height", height}};
}

}  // namespace

nlohmann::json run_task(const Task& task) {
    if (task.kind == "exr_to_raw") return exr_to_raw(task);
    if (task.kind == "flatten") return flatten(task);
    return failure("unknown task \"" + task.kind + "\"");
}

std::string output_path(const Manifest& manifest, const std::string& relative) {
    const std::filesystem::path path = std::filesystem::path(manifest.work) / "out" / relative;
    std::error_code ignored;
    std::filesystem::create_directories(path.parent_path(), ignored);
    return path.string();
}

void remove_earlier_output(const std::string& path) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
}

std::string openexr_reference(const Manifest& manifest, const Input& input, const Peer& peer) {
    return output_path(manifest, input.name + "/reference-" + peer.key + ".exr");
}

std::string make_openexr_references(const Manifest& manifest) {
    use_oiio_threads(1);
    for (const Input& input : manifest.inputs) {
        if (!input.openexr) continue;
        FloatImage exact;
        if (std::string e = load_raw_rgb(input.exact, input.width, input.height, &exact);
            !e.empty())
            return e;
        for (const Peer& peer : decode_peers(true)) {
            if (!peer.openexr()) continue;
            const std::string file = openexr_reference(manifest, input, peer);
            remove_earlier_output(file);
            if (std::string e = encode_whole(peer, exact, 1, file); !e.empty()) return e;
        }
    }
    return "";
}

}  // namespace bench
