// SPDX-License-Identifier: Apache-2.0
#include "library_paths.hpp"

#include <memory>

#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"

namespace bench {
namespace {

bool failed(const radiance::Status& s, std::string* error) {
    if (s.ok()) return false;
    *error = s.describe();
    return true;
}

bool open_rgb_picture(const std::string& path, const radiance::ReaderOptions& options,
                      std::unique_ptr<radiance::PictureReader>* reader, std::string* error) {
    if (failed(radiance::PictureReader::open_file(path, options, reader), error)) return false;
    if ((*reader)->channels() != 3) {
        *error = path + ": has " + std::to_string((*reader)->channels()) +
                 " channels; the benchmark compares 3-channel pictures";
        return false;
    }
    return true;
}

}  // namespace

bool library_probe(const std::string& path, int* width, int* height, std::string* error) {
    std::unique_ptr<radiance::PictureReader> reader;
    if (!open_rgb_picture(path, {}, &reader, error)) return false;
    *width = reader->scanline_length();
    *height = reader->scanline_count();
    return true;
}

bool library_decode(const std::string& path, int threads, radiance::DecodeMode mode, float* out,
                    size_t floats, std::string* error) {
    radiance::ReaderOptions options;
    options.threads = threads;
    options.decode_mode = mode;
    std::unique_ptr<radiance::PictureReader> reader;
    if (!open_rgb_picture(path, options, &reader, error)) return false;
    const size_t needed = static_cast<size_t>(reader->scanline_length()) *
                          static_cast<size_t>(reader->scanline_count()) * 3;
    if (needed != floats) {
        *error = path + ": picture size changed between runs";
        return false;
    }
    return !failed(reader->read_scanlines(0, reader->scanline_count(), out), error);
}

bool library_encode(const FloatImage& image, int threads, const std::string& path,
                    std::string* error) {
    std::unique_ptr<radiance::ByteSink> sink;
    if (failed(radiance::open_file_sink(path, &sink), error)) return false;
    radiance::InfoHeader header;
    header.add_line("radiance-bench encode");
    radiance::Resolution resolution;
    resolution.xres = image.width;
    resolution.yres = image.height;
    radiance::WriterOptions options;
    options.threads = threads;
    std::unique_ptr<radiance::PictureWriter> writer;
    if (failed(radiance::PictureWriter::open(sink.get(), header, radiance::PixelFormat{},
                                             resolution, options, &writer),
               error))
        return false;
    if (failed(writer->write_scanlines(image.height, image.rgb.data()), error)) return false;
    return !failed(writer->finish(), error);
}

bool library_open_header(const std::string& path, std::string* error) {
    std::unique_ptr<radiance::PictureReader> reader;
    return !failed(radiance::PictureReader::open_file(path, {}, &reader), error);
}

bool library_read_rgbe(const std::string& path, int* width, int* height,
                       std::vector<uint8_t>* bytes, std::string* error) {
    std::unique_ptr<radiance::PictureReader> reader;
    if (!open_rgb_picture(path, {}, &reader, error)) return false;
    *width = reader->scanline_length();
    *height = reader->scanline_count();
    bytes->assign(static_cast<size_t>(*width) * static_cast<size_t>(*height) * 4, 0);
    return !failed(reader->read_scanline_bytes(0, *height, bytes->data()), error);
}

bool library_read_scanline_records(const std::string& path, std::vector<uint8_t>* bytes,
                                   std::string* error) {
    std::unique_ptr<radiance::PictureReader> reader;
    if (failed(radiance::PictureReader::open_file(path, {}, &reader), error)) return false;
    const radiance::ByteSource& source = reader->source();
    const int64_t start = reader->data_offset();
    if (source.size() < start) {
        *error = path + ": cannot tell where its data ends";
        return false;
    }
    bytes->assign(static_cast<size_t>(source.size() - start), 0);
    size_t got = 0;
    if (failed(source.read_at(start, bytes->data(), bytes->size(), &got), error)) return false;
    if (got != bytes->size()) {
        *error = path + ": shorter than its size";
        return false;
    }
    return true;
}

}  // namespace bench
