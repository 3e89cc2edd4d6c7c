// SPDX-License-Identifier: Apache-2.0
#include "whole_calls.hpp"

#include <OpenImageIO/imageio.h>

#include <memory>

#include "radiance/info_header.hpp"
#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"

namespace bench {
namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

std::string described(const radiance::Status& s) { return s.ok() ? "" : s.describe(); }

std::string library_open(const std::string& file, const radiance::ReaderOptions& options,
                         std::unique_ptr<radiance::PictureReader>* reader) {
    if (std::string e = described(radiance::PictureReader::open_file(file, options, reader));
        !e.empty())
        return e;
    if ((*reader)->channels() != 3)
        return file + ": has " + std::to_string((*reader)->channels()) +
               " channels; the benchmark compares 3-channel pictures";
    return "";
}

std::unique_ptr<ImageInput> oiio_create(const Peer& peer, std::string* error) {
    auto in = ImageInput::create(peer.format);
    if (!in)
        *error =
            "OpenImageIO has no reader named \"" + peer.format +
            "\" (for the plugin, OIIO_LIBRARY_PATH must name its directory): " + OIIO::geterror();
    return in;
}

// Open and check it is a 3-channel picture of the expected size (0 = any).
std::string oiio_open(ImageInput& in, const std::string& file, size_t floats, ImageSpec* spec) {
    if (!in.open(file, *spec)) return file + ": " + in.geterror();
    if (spec->nchannels < 3)
        return file + ": has " + std::to_string(spec->nchannels) + " channels, not RGB";
    if (floats &&
        static_cast<size_t>(spec->width) * static_cast<size_t>(spec->height) * 3 != floats)
        return file + ": picture size changed between runs";
    return "";
}

Peer oiio_peer(const std::string& key, const std::string& format) {
    Peer p;
    p.key = key;
    p.format = format;
    return p;
}

Peer library_peer(const std::string& key, radiance::DecodeMode mode) {
    Peer p;
    p.key = key;
    p.library = true;
    p.decode_mode = mode;
    return p;
}

void add_openexr_peers(std::vector<Peer>* peers) {
    for (const bool half : {true, false})
        for (const char* compression : {"none", "zip", "piz"})
            peers->push_back(openexr_peer(half, compression));
}

}  // namespace

Peer openexr_peer(bool half, const std::string& compression) {
    Peer p = oiio_peer(std::string(half ? "exr-half-" : "exr-float-") + compression, "openexr");
    p.compression = compression;
    p.half = half;
    p.one_thread = true;
    return p;
}

std::vector<Peer> decode_peers(bool with_openexr) {
    std::vector<Peer> peers = {
        library_peer("lib", radiance::DecodeMode::Radiance),
        library_peer("lib-no-offset", radiance::DecodeMode::NoOffset),
        oiio_peer("plugin", "radiance"),
        oiio_peer("builtin", "hdr"),
    };
    peers[1].one_thread = true;
    if (with_openexr) add_openexr_peers(&peers);
    return peers;
}

std::vector<Peer> encode_peers(bool with_openexr) {
    std::vector<Peer> peers = {
        library_peer("lib", radiance::DecodeMode::Radiance),
        oiio_peer("plugin", "radiance"),
        oiio_peer("builtin", "hdr"),
    };
    if (with_openexr) add_openexr_peers(&peers);
    return peers;
}

std::vector<Peer> open_close_peers() {
    return {library_peer("lib", radiance::DecodeMode::Radiance), oiio_peer("plugin", "radiance"),
            oiio_peer("builtin", "hdr")};
}

void use_oiio_threads(int threads) {
    OIIO::attribute("threads", threads);
    OIIO::attribute("exr_threads", threads);
}

std::string probe(const Peer& peer, const std::string& file, int* width, int* height) {
    if (peer.library) {
        std::unique_ptr<radiance::PictureReader> reader;
        if (std::string e = library_open(file, {}, &reader); !e.empty()) return e;
        *width = reader->scanline_length();
        *height = reader->scanline_count();
        return "";
    }
    std::string error;
    auto in = oiio_create(peer, &error);
    if (!in) return error;
    ImageSpec spec;
    if (std::string e = oiio_open(*in, file, 0, &spec); !e.empty()) return e;
    *width = spec.width;
    *height = spec.height;
    return "";
}

std::string decode_whole(const Peer& peer, const std::string& file, int threads, float* out,
                         size_t floats) {
    if (peer.library) {
        radiance::ReaderOptions options;
        options.threads = threads;
        options.decode_mode = peer.decode_mode;
        std::unique_ptr<radiance::PictureReader> reader;
        if (std::string e = library_open(file, options, &reader); !e.empty()) return e;
        if (static_cast<size_t>(reader->scanline_length()) *
                static_cast<size_t>(reader->scanline_count()) * 3 !=
            floats)
            return file + ": picture size changed between runs";
        return described(reader->read_scanlines(0, reader->scanline_count(), out));
    }
    std::string error;
    auto in = oiio_create(peer, &error);
    if (!in) return error;
    ImageSpec spec;
    if (std::string e = oiio_open(*in, file, floats, &spec); !e.empty()) return e;
    if (!in->read_image(0, 0, 0, 3, TypeDesc::FLOAT, out)) return file + ": " + in->geterror();
    if (!in->close()) return file + ": " + in->geterror();
    return "";
}

std::string encode_whole(const Peer& peer, const FloatImage& image, int threads,
                         const std::string& file) {
    if (peer.library) {
        std::unique_ptr<radiance::ByteSink> sink;
        if (std::string e = described(radiance::open_file_sink(file, &sink)); !e.empty()) return e;
        radiance::InfoHeader header;
        header.add_line("radiance-bench encode");
        radiance::Resolution resolution;
        resolution.xres = image.width;
        resolution.yres = image.height;
        radiance::WriterOptions options;
        options.threads = threads;
        std::unique_ptr<radiance::PictureWriter> writer;
        if (std::string e = described(radiance::PictureWriter::open(
                sink.get(), header, radiance::PixelFormat{}, resolution, options, &writer));
            !e.empty())
            return e;
        if (std::string e = described(writer->write_scanlines(image.height, image.rgb.data()));
            !e.empty())
            return e;
        return described(writer->finish());
    }
    auto out = ImageOutput::create(peer.format);
    if (!out) return "OpenImageIO has no writer named \"" + peer.format + "\": " + OIIO::geterror();
    ImageSpec spec(image.width, image.height, 3, peer.half ? TypeDesc::HALF : TypeDesc::FLOAT);
    if (!peer.compression.empty()) spec.attribute("compression", peer.compression);
    // The pictures' own primaries, as a program converting them would pass on: the plugin then
    // writes the same header as without them, and has no "colours are unknown" warning to print
    // on every call.
    float primaries[8];
    for (int i = 0; i < 8; ++i) primaries[i] = static_cast<float>(radiance::kStandardPrimaries[i]);
    spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), primaries);
    if (!out->open(file, spec) || !out->write_image(TypeDesc::FLOAT, image.rgb.data()) ||
        !out->close())
        return file + ": " + out->geterror();
    return "";
}

std::string open_close(const Peer& peer, const std::string& file, int threads) {
    if (peer.library) {
        radiance::ReaderOptions options;
        options.threads = threads;
        std::unique_ptr<radiance::PictureReader> reader;
        return described(radiance::PictureReader::open_file(file, options, &reader));
    }
    std::string error;
    auto in = oiio_create(peer, &error);
    if (!in) return error;
    ImageSpec spec;
    if (!in->open(file, spec)) return file + ": " + in->geterror();
    if (!in->close()) return file + ": " + in->geterror();
    return "";
}

}  // namespace bench
