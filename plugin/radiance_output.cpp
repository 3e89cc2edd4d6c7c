// SPDX-License-Identifier: Apache-2.0
// RadianceOutput: OpenImageIO's ImageOutput over radiance::PictureWriter.
//
// Scanlines are written in order (Radiance pictures have no index to allow otherwise); a tiled
// request is accepted and buffered whole, then written at close. The colour channels (RGB, XYZ or
// spectral bands, see select_channels) are stored, and any others left out with a warning on
// stderr. Several subimages are written one after another in the same file, as Radiance's
// animation tools do.
// The header comes from the spec through the metadata table. A file named .dpt or .nrm (or an
// image saying rad:Layer=depth or normal) becomes a depth or normal map instead (layer_output.hpp).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "channel_selection.hpp"
#include "image_colour.hpp"
#include "layer_output.hpp"
#include "metadata_map.hpp"
#include "oiio_threads.hpp"
#include "plugin_factories.hpp"
#include "radiance/byte_io.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::Status;

// The writer finishes its sink at the end of every picture; the frames of one file share the
// file's sink, which must only be finished once, when the file closes.
class FrameSink final : public radiance::ByteSink {
public:
    explicit FrameSink(radiance::ByteSink* file) : file_(file) {}
    const std::string& name() const override { return file_->name(); }
    Status write(const void* src, size_t n) override { return file_->write(src, n); }
    Status finish() override { return Status(); }

private:
    radiance::ByteSink* file_;
};

class RadianceOutput final : public OIIO::ImageOutput {
public:
    ~RadianceOutput() override { close(); }
    const char* format_name() const override { return kFormatName; }
    // "alpha" is answered yes although an alpha channel is left out, not stored: oiiotool cuts
    // every image of more than 3 channels down to its first three for a writer without "alpha",
    // even one with "nchannels", which would lose the bands of spectral pictures. The writer
    // warns about what it leaves out itself, as oiiotool would have.
    int supports(OIIO::string_view feature) const override {
        return feature == "ioproxy" || feature == "multiimage" || feature == "appendsubimage" ||
               feature == "nchannels" || feature == "alpha" || feature == "arbitrary_metadata";
    }
    bool open(const std::string& name, const ImageSpec& spec, OpenMode mode = Create) override;
    bool open(const std::string& name, int subimages, const ImageSpec* specs) override;
    bool close() override;
    bool write_scanline(int y, int z, TypeDesc format, const void* data,
                        OIIO::stride_t xstride) override;
    bool write_scanlines(int ybegin, int yend, int z, TypeDesc format, const void* data,
                         OIIO::stride_t xstride, OIIO::stride_t ystride) override;
    bool write_tile(int x, int y, int z, TypeDesc format, const void* data, OIIO::stride_t xstride,
                    OIIO::stride_t ystride, OIIO::stride_t zstride) override;

private:
    bool fail(const Status& status) {
        errorfmt("{}", status.describe());
        return false;
    }
    bool start_picture(const ImageSpec& spec);
    bool start_layer(const ImageSpec& spec, LayerKind kind);
    bool finish_picture();
    bool put_rows(int ybegin, int yend, const float* rows);

    // "out.hdr" or "out.hdr, subimage 2": where a message is about.
    std::string where(int subimage) const;

    std::string name_;
    int subimage_ = 0;  // the subimage being written
    std::unique_ptr<radiance::ByteSink> file_;
    std::unique_ptr<FrameSink> frame_sink_;
    std::unique_ptr<radiance::PictureWriter> writer_;
    std::unique_ptr<LayerWriter> layer_;      // instead of writer_, for a depth or normal map
    std::vector<unsigned char> tile_buffer_;  // the whole image, when it comes as tiles
    std::vector<unsigned char> scratch_;
    // The spec's channel for each stored channel, when that is not simply all of them in order
    // (channels left out, spectral bands put back in wavelength order); else empty.
    std::vector<int> channel_order_;
    float to_stored_ = 1;  // multiplies the reordered values: spectral radiance to Radiance's
    std::vector<float> reordered_;
};

bool RadianceOutput::open(const std::string& name, const ImageSpec& spec, OpenMode mode) {
    if (mode == AppendMIPLevel) {
        errorfmt("{}: Radiance pictures have no MIP levels", name);
        return false;
    }
    if (mode == AppendSubimage) {
        if (!file_) {
            errorfmt("{}: cannot append a subimage to a file that is not open", name);
            return false;
        }
        if (layer_) {
            errorfmt("{}: a depth or normal map holds one image, not subimages", name);
            return false;
        }
        if (!finish_picture()) return false;
        ++subimage_;
        return start_picture(spec);
    }
    close();
    name_ = name;
    subimage_ = 0;
    // OIIO 2.4's retrieval also clears a proxy given through set_ioproxy when the spec has none.
    if (spec.find_attribute("oiio:ioproxy", TypeDesc::PTR)) ioproxy_retrieve_from_config(spec);
    if (OIIO::Filesystem::IOProxy* proxy = ioproxy()) {
        file_ = radiance::callback_sink(
            [proxy](const void* src, size_t n) { return proxy->write(src, n); }, name);
    } else if (Status s = radiance::open_file_sink(name, &file_); !s.ok()) {
        return fail(s);
    }
    frame_sink_ = std::make_unique<FrameSink>(file_.get());
    if (!start_picture(spec)) {
        writer_.reset();
        layer_.reset();
        file_.reset();
        return false;
    }
    return true;
}

// Every subimage is checked before the file is made, so that a part which cannot be written (a
// depth part of a multipart EXR) leaves no partial file behind.
bool RadianceOutput::open(const std::string& name, int subimages, const ImageSpec* specs) {
    if (subimages < 1) {
        errorfmt("{}: no subimage to write", name);
        return false;
    }
    for (int i = 0; i < subimages; ++i) {
        name_ = name;
        if (layer_kind_for(name, specs[i]) != LayerKind::None) {
            if (subimages == 1) break;  // start_layer checks the one image
            errorfmt("{}: a depth or normal map holds one image, not {} subimages", name,
                     subimages);
            return false;
        }
        ChannelSelection unused;
        if (Status s = select_channels(specs[i], where(subimages > 1 ? i : 0), &unused); !s.ok())
            return fail(s);
    }
    return open(name, specs[0], Create);
}

std::string RadianceOutput::where(int subimage) const {
    return subimage > 0 ? name_ + ", subimage " + std::to_string(subimage) : name_;
}

bool RadianceOutput::start_picture(const ImageSpec& spec) {
    if (spec.width < 1 || spec.height < 1 || spec.depth > 1) {
        errorfmt("{}: cannot write a {}x{}x{} image as a Radiance picture", name_, spec.width,
                 spec.height, spec.depth);
        return false;
    }
    const LayerKind layer = layer_kind_for(name_, spec);
    if (layer != LayerKind::None) return start_layer(spec, layer);
    ChannelSelection channels;
    if (Status s = select_channels(spec, where(subimage_), &channels); !s.ok()) return fail(s);
    PictureMetadata picture;
    picture.format = channels.format;
    // Channels named as spectral bands are described to the metadata table as a spec of those
    // bands alone.
    ImageSpec band_spec;
    if (channels.named_bands) band_spec = spectral_band_spec(spec, *channels.named_bands);
    Status s = spec_to_metadata(channels.named_bands ? band_spec : spec, &picture);
    if (!s.ok()) return fail(s.in_source(name_));
    if (picture.format.model == radiance::ColourModel::Rgb) {
        const ImageColour colour = image_colour(spec);
        if (colour.source == ImageColour::Source::Unknown)
            std::fprintf(stderr,
                         "radiance: warning: %s: the image's colours are unknown (%s): written "
                         "without PRIMARIES, which Radiance reads as its own primaries; set "
                         "chromaticities or oiio:ColorSpace to say what they are\n",
                         where(subimage_).c_str(), colour.why_unknown.c_str());
    }
    if (!channels.dropped.empty()) {
        std::vector<std::string> kept;
        for (int c : channels.stored) kept.push_back(spec.channel_name(c));
        // ImageOutput has no warning channel in any OIIO version; oiiotool prints its own
        // "saving only R,G,B" on stderr the same way.
        std::fprintf(stderr, "radiance: warning: %s: saving only %s; left out %s\n",
                     where(subimage_).c_str(), channel_list(kept).c_str(),
                     channel_list(channels.dropped).c_str());
    }

    radiance::Resolution resolution;
    resolution.flags = radiance::Resolution::flags_for_exif_orientation(picture.orientation);
    // The stored raster is width x height; the resolution line gives the true image's size.
    resolution.xres = resolution.y_major() ? spec.width : spec.height;
    resolution.yres = resolution.y_major() ? spec.height : spec.width;

    m_spec = spec;
    to_stored_ = channels.named_bands ? channels.named_bands->to_stored : 1.0f;
    if (channels.stores_all_in_order(spec.nchannels) && to_stored_ == 1) channel_order_.clear();
    else channel_order_ = channels.stored;
    m_spec.set_format(TypeDesc::FLOAT);
    m_spec.channelformats.clear();
    radiance::WriterOptions options;
    options.resolution_style = picture.resolution_style;
    options.threads = thread_count(threads());
    options.executor = oiio_executor();
    s = radiance::PictureWriter::open(frame_sink_.get(), picture.header, picture.format, resolution,
                                      options, &writer_);
    if (!s.ok()) return fail(s);
    if (m_spec.tile_width > 0) tile_buffer_.assign(m_spec.image_bytes(), 0);
    else tile_buffer_.clear();
    return true;
}

bool RadianceOutput::start_layer(const ImageSpec& spec, LayerKind kind) {
    m_spec = spec;
    m_spec.set_format(TypeDesc::FLOAT);
    m_spec.channelformats.clear();
    channel_order_.clear();
    if (Status s = open_layer_writer(frame_sink_.get(), m_spec, kind, &layer_); !s.ok())
        return fail(s);
    if (m_spec.tile_width > 0) tile_buffer_.assign(m_spec.image_bytes(), 0);
    else tile_buffer_.clear();
    return true;
}

bool RadianceOutput::put_rows(int ybegin, int yend, const float* rows) {
    if (layer_) {
        if (ybegin - m_spec.y != layer_->rows_written()) {
            errorfmt(
                "{}: scanline {} written out of order (expected {}): layers are written top "
                "to bottom",
                name_, ybegin, m_spec.y + layer_->rows_written());
            return false;
        }
        if (Status s = layer_->write_rows(yend - ybegin, rows); !s.ok()) return fail(s);
        return true;
    }
    if (ybegin - m_spec.y != writer_->scanlines_written()) {
        errorfmt(
            "{}: scanline {} written out of order (expected {}): Radiance pictures are "
            "written top to bottom",
            name_, ybegin, m_spec.y + writer_->scanlines_written());
        return false;
    }
    if (!channel_order_.empty()) {
        const size_t in_channels = size_t(m_spec.nchannels);
        const size_t pixels = size_t(yend - ybegin) * size_t(m_spec.width);
        reordered_.resize(pixels * channel_order_.size());
        float* out = reordered_.data();
        for (size_t p = 0; p < pixels; ++p)
            for (int c : channel_order_) *out++ = rows[p * in_channels + size_t(c)] * to_stored_;
        rows = reordered_.data();
    }
    if (Status s = writer_->write_scanlines(yend - ybegin, rows); !s.ok()) return fail(s);
    return true;
}

bool RadianceOutput::write_scanline(int y, int z, TypeDesc format, const void* data,
                                    OIIO::stride_t xstride) {
    return write_scanlines(y, y + 1, z, format, data, xstride, OIIO::AutoStride);
}

bool RadianceOutput::write_scanlines(int ybegin, int yend, int z, TypeDesc format, const void* data,
                                     OIIO::stride_t xstride, OIIO::stride_t ystride) {
    if (!writer_ && !layer_) {
        errorfmt("{}: write_scanlines called without an open picture", name_);
        return false;
    }
    // to_native_rectangle returns `data` itself when it is already packed float.
    const void* native =
        to_native_rectangle(m_spec.x, m_spec.x + m_spec.width, ybegin, yend, z, z + 1, format, data,
                            xstride, ystride, OIIO::AutoStride, scratch_);
    if (!native) {
        errorfmt("{}: could not convert the pixels to float", name_);
        return false;
    }
    return put_rows(ybegin, yend, static_cast<const float*>(native));
}

bool RadianceOutput::write_tile(int x, int y, int z, TypeDesc format, const void* data,
                                OIIO::stride_t xstride, OIIO::stride_t ystride,
                                OIIO::stride_t zstride) {
    if (tile_buffer_.empty()) {
        errorfmt("{}: write_tile on an image opened without tiles", name_);
        return false;
    }
    return copy_tile_to_image_buffer(x, y, z, format, data, xstride, ystride, zstride,
                                     tile_buffer_.data());
}

bool RadianceOutput::finish_picture() {
    if (!writer_ && !layer_) return true;
    bool ok = true;
    if (!tile_buffer_.empty()) {
        ok = put_rows(m_spec.y, m_spec.y + m_spec.height,
                      reinterpret_cast<const float*>(tile_buffer_.data()));
        tile_buffer_.clear();
    }
    if (ok) {
        if (Status s = layer_ ? layer_->finish() : writer_->finish(); !s.ok()) ok = fail(s);
    }
    writer_.reset();
    layer_.reset();
    return ok;
}

bool RadianceOutput::close() {
    if (!file_) return true;
    bool ok = finish_picture();
    if (Status s = file_->finish(); !s.ok() && ok) ok = fail(s);
    frame_sink_.reset();
    file_.reset();
    ioproxy_clear();
    return ok;
}

}  // namespace

OIIO::ImageOutput* create_radiance_output() { return new RadianceOutput; }

}  // namespace radiance_plugin
