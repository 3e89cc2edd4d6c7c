// SPDX-License-Identifier: Apache-2.0
// Raw z-buffers (.zbf), as rpict -z, rtpict -z and rxpict -z (without -d) write them: no header
// at all, one 4-byte float per pixel in the machine's own byte order (little-endian on every
// machine Radiance runs on today), in the scanline order of the picture rendered with it.
//
// The file cannot say its own size, so it comes from elsewhere: the picture it was rendered with
// (by default the one of the same name, see find_zbuffer_picture), or the caller.
#pragma once

#include <memory>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/layer_options.hpp"
#include "radiance/resolution.hpp"
#include "radiance/status.hpp"

namespace radiance {

// The picture a z-buffer was rendered with, looked for beside it under the same name with the
// extensions of Radiance pictures (.hdr, .pic, .hsr, .rgbe, .xyze, .unf, any case): "view.zbf"
// gives "view.hdr" when that exists. Fails (naming the paths tried) when none exists.
Status find_zbuffer_picture(const std::string& zbuffer_path, std::string* picture_path);
// The resolution of a Radiance picture (its resolution line), for a z-buffer rendered with it.
Status picture_resolution(const std::string& picture_path, Resolution* out);

class ZBufferReader {
public:
    // The source must hold exactly 4 bytes for each pixel of `resolution`.
    static Status open(std::shared_ptr<const ByteSource> source, const Resolution& resolution,
                       const LayerReaderOptions& options, std::unique_ptr<ZBufferReader>* out);
    // A file, sized by the picture find_zbuffer_picture finds.
    static Status open_file(const std::string& path, const LayerReaderOptions& options,
                            std::unique_ptr<ZBufferReader>* out);
    ~ZBufferReader();

    const Resolution& resolution() const;
    int scanline_length() const { return resolution().scanline_length(); }
    int scanline_count() const { return resolution().scanline_count(); }
    const ByteSource& source() const;
    // File scanlines [begin, end), one depth per pixel. Several threads may read at once.
    Status read_depths(int begin, int end, float* out) const;

private:
    struct Impl;
    explicit ZBufferReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

class ZBufferWriter {
public:
    static Status open(ByteSink* sink, const Resolution& resolution,
                       std::unique_ptr<ZBufferWriter>* out);
    ~ZBufferWriter();
    Status write_depths(int count, const float* depths);
    Status finish();
    int scanlines_written() const;

private:
    struct Impl;
    explicit ZBufferWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace radiance
