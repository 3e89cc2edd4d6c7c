// SPDX-License-Identifier: Apache-2.0
// RadianceInput: OpenImageIO's ImageInput over radiance::PictureReader, and over the readers of
// render layers and matrices (layer_images.hpp), chosen by what the file holds.
//
// The image is the stored raster (scanlines as rows, as in the file) with "Orientation" telling
// how to display it; pixels are float, channels R,G,B (RGBE), X,Y,Z (XYZE) or one per band
// (spectral). Pictures concatenated in one file (animation frames) are subimages.
//
// Open-time configuration hints (the `config` ImageSpec of ImageInput::open, ImageBuf or
// ImageCache::add_file):
//   "radiance:no_offset" (int, default 0)   decode m * 2^(E-136) instead of Radiance's
//        (m + 0.5) * 2^(E-136): the values OIIO's builtin hdr reader and rgbe.c give.
//   "radiance:physical_units" (int, default 0)   divide the pixels by the EXPOSURE product and,
//        per channel, the COLORCORR product, giving radiance in W/sr/m2 (RGB) or
//        luminance-scaled XYZ (spectral pictures are divided by EXPOSURE anyway, as
//        spectral_layout.hpp says; for them the hint only drops the EXPOSURE lines); the metadata
//        says so: rad:EXPOSURE and
//        rad:COLORCORR are absent, whiteLuminance is 179 (RGB) or 1 (XYZ), and rad:Header lacks
//        the EXPOSURE and COLORCORR lines.
//   "radiance:spectral_preview" (int, default 0)   add R, G, B channels after a spectral
//        picture's bands, made as Radiance's pvalue makes RGB of a spectrum (spectral_layout.hpp).
//   "radiance:colorspace" (string, default none)   convert RGB and XYZ pixels on read, through
//        OpenColorIO (OIIO 3.x: the host's, see colour_conversion.hpp), to this colour space (any
//        name, alias or role the config resolves, e.g. "lin_rec709" or "ACEScg"); oiio:ColorSpace
//        then names it and chromaticities are set to its primaries, or removed when the config does
//        not say what they are.
//   "radiance:colorconfig" (string, default "")   the OCIO config for that: a file (OIIO 3.x:
//        or an ocio:// URI of that OIIO's OpenColorIO), or "" for $OCIO when set, else this
//        project's own config (plugin/ocio/radiance.ocio). A picture whose primaries the config
//        lacks converts through a space the config has, by a matrix computed from them.
//   "radiance:world_positions" (int, default 0)   depth maps: the world point of each pixel,
//        channels P.X P.Y P.Z, from its depth and the header's VIEW (rcode_depth -p), instead of Z.
//   "radiance:zbuffer_resolution" (string)   z-buffers: their size, as a resolution line
//        ("-Y 480 +X 640"); also makes any file, whatever its name, open as a z-buffer.
//   "radiance:zbuffer_picture" (string)   z-buffers: the picture whose resolution they have; by
//        default the picture of the same name beside the z-buffer (view.zbf: view.hdr, ...).
//   "oiio:ioproxy" (pointer)   read from this IOProxy instead of the file.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "layer_images.hpp"
#include "metadata_map.hpp"
#include "oiio_threads.hpp"
#ifdef RADIANCE_HAVE_OCIO
#include "colour_conversion.hpp"
#endif
#include "plugin_factories.hpp"
#include "radiance/byte_io.hpp"
#include "radiance/file_kind.hpp"
#include "radiance/picture_reader.hpp"
#include "radiance/pixel_values.hpp"
#include "spectral_layout.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::ColourModel;
using radiance::Status;

// A positional read through an IOProxy; IOProxy::pread is documented thread-safe.
std::shared_ptr<const radiance::ByteSource> proxy_source(OIIO::Filesystem::IOProxy* proxy,
                                                         const std::string& name) {
    auto read_at = [proxy](int64_t offset, void* dst, size_t n, size_t* got) {
        *got = proxy->pread(dst, n, offset);
        return Status();
    };
    return radiance::callback_source(read_at, static_cast<int64_t>(proxy->size()), name);
}

// What the plugin reads: pictures, render layers and matrices by their content; z-buffers, which
// have none to go by, by their name and a size that fits the picture they were rendered with.
bool is_readable(const radiance::ByteSource& source, const std::string& path) {
    radiance::FileIdentity identity;
    if (!radiance::identify(source, &identity).ok()) return false;
    if (identity.kind == radiance::FileKind::Picture || is_layer_kind(identity.kind)) return true;
    radiance::Resolution resolution;
    return !identity.is_radiance() && is_zbuffer_name(path) &&
           zbuffer_resolution(path, LayerHints(), &resolution).ok() &&
           source.size() == int64_t(resolution.xres) * resolution.yres * 4;
}

// Spectral bands are named by describe_spectral_layout.
std::vector<std::string> channel_names(const radiance::PictureReader& reader) {
    switch (reader.format().model) {
        case ColourModel::Rgb: return {"R", "G", "B"};
        case ColourModel::Xyz: return {"X", "Y", "Z"};
        case ColourModel::Spectral: break;
    }
    return {};
}

// OIIO 2.5+ has process-wide size limits its own readers obey; the core's defaults are OIIO 3.2's,
// and these, when set, replace them, so one setting governs every reader of the process. (2.4
// has the attributes too, but none of its readers applies them.)
void apply_oiio_limits(radiance::ReaderOptions* options) {
#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    int megabytes = 0;
    if (OIIO::getattribute("limits:imagesize_MB", megabytes))
        options->max_image_bytes =
            megabytes > 0 ? int64_t(megabytes) << 20 : std::numeric_limits<int64_t>::max();
    int resolution = 0;  // 3.2 and later
    if (OIIO::getattribute("limits:resolution", resolution) && resolution > 0)
        options->max_dimension = resolution;
#else
    (void)options;
#endif
}

// How a user of OIIO raises the limit a TooLarge refusal names.
constexpr const char* kRaiseLimits =
#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    "; OpenImageIO's limits:resolution and limits:imagesize_MB attributes set the size limits "
    "(OIIO::attribute, oiiotool --oiioattrib, or OPENIMAGEIO_OPTIONS)";
#else
    "; with OpenImageIO 2.4 the plugin keeps OpenImageIO 3.2's default limits (2^20 pixels a side, "
    "the smaller of 32 GiB and the physical memory); programs using the library directly set "
    "them in radiance::ReaderOptions";
#endif

class RadianceInput final : public OIIO::ImageInput {
public:
    ~RadianceInput() override { close(); }
    const char* format_name() const override { return kFormatName; }
    int supports(OIIO::string_view feature) const override {
        return feature == "ioproxy" || feature == "arbitrary_metadata";
    }
    bool valid_file(const std::string& filename) const override;
#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    bool valid_file(OIIO::Filesystem::IOProxy* ioproxy) const override;
#endif
    bool open(const std::string& name, ImageSpec& newspec) override {
        return open(name, newspec, ImageSpec());
    }
    bool open(const std::string& name, ImageSpec& newspec, const ImageSpec& config) override;
    bool close() override;
    int current_subimage() const override {
        lock_guard lock(*this);
        return subimage_;
    }
    bool seek_subimage(int subimage, int miplevel) override;
    bool read_native_scanline(int subimage, int miplevel, int y, int z, void* data) override;
    bool read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                               void* data) override;
    // OIIO's read_scanlines and read_image call this overload even for all channels, and its
    // base implementation then decodes into a buffer of its own and copies: decode straight into
    // the caller's buffer instead, and copy only when a subset of channels is asked for.
    bool read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z, int chbegin,
                               int chend, void* data) override;
    // OIIO 2.4 sends any read that names a format, even float (the native one), through a 64 MB
    // buffer of its own and a copy: read straight into the caller's buffer when it has the
    // native layout, and leave other formats and strides to OIIO.
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int z, int chbegin,
                        int chend, TypeDesc format, void* data, OIIO::stride_t xstride,
                        OIIO::stride_t ystride) override;

private:
    struct Frame {
        std::unique_ptr<radiance::PictureReader> reader;
        std::unique_ptr<LayerImage> layer;  // instead of reader, for a render layer or matrix
        ImageSpec spec;
        std::vector<float> scale;  // per channel; empty unless physical units were asked for
        std::optional<SpectralRead> spectral;  // how a spectral picture's pixels are given
#ifdef RADIANCE_HAVE_OCIO
        std::shared_ptr<const ColourConversion> converter;  // the colorspace hint's
#endif
    };

    bool fail(const Status& status) {
        const bool limit = status.error().kind == radiance::ErrorKind::TooLarge;
        errorfmt("{}{}", status.describe(), limit ? kRaiseLimits : "");
        return false;
    }
    bool add_frame(int64_t offset);
    bool add_layer(const radiance::FileIdentity& identity, const ImageSpec& config);
    void forget_frames();
    bool read_rows(int subimage, int miplevel, int ybegin, int yend, void* data);
    // The radiance:colorspace hint: set up the frame's conversion and its metadata.
    bool convert_colours(const PictureMetadata& picture, Frame* frame);

    std::string name_;
    std::shared_ptr<const radiance::ByteSource> source_;
    radiance::ReaderOptions options_;
    bool physical_units_ = false;
    bool spectral_preview_ = false;
    std::vector<float> decoded_;  // a spectral picture's bands, when preview channels follow them
    std::string target_colour_space_, colour_config_;
    std::vector<Frame> frames_;
    int subimage_ = -1;
    bool no_more_frames_ = false;
};

bool RadianceInput::valid_file(const std::string& filename) const {
    std::unique_ptr<radiance::ByteSource> source;
    return radiance::open_file_source(filename, &source).ok() && is_readable(*source, filename);
}

#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
bool RadianceInput::valid_file(OIIO::Filesystem::IOProxy* ioproxy) const {
    return ioproxy && is_readable(*proxy_source(ioproxy, ioproxy->filename()), ioproxy->filename());
}
#endif

bool RadianceInput::open(const std::string& name, ImageSpec& newspec, const ImageSpec& config) {
    forget_frames();  // but not a proxy given through set_ioproxy, as ImageInput::create does
    name_ = name;
    // OIIO 2.4's retrieval also clears a proxy given through set_ioproxy when the config has none.
    if (config.find_attribute("oiio:ioproxy", TypeDesc::PTR)) ioproxy_retrieve_from_config(config);
    if (OIIO::Filesystem::IOProxy* proxy = ioproxy()) {
        source_ = proxy_source(proxy, name);
    } else {
        // A plain file goes through the core's own source, which maps it once pixels are read.
        std::unique_ptr<radiance::ByteSource> file;
        if (Status s = radiance::open_file_source(name, &file); !s.ok()) return fail(s);
        source_ = std::move(file);
    }
    options_ = radiance::ReaderOptions();
    if (config.get_int_attribute("radiance:no_offset", 0))
        options_.decode_mode = radiance::DecodeMode::NoOffset;
    physical_units_ = config.get_int_attribute("radiance:physical_units", 0) != 0;
    spectral_preview_ = config.get_int_attribute("radiance:spectral_preview", 0) != 0;
    target_colour_space_ = config.get_string_attribute("radiance:colorspace");
    colour_config_ = config.get_string_attribute("radiance:colorconfig");
    options_.threads = thread_count(threads());
    options_.executor = oiio_executor();
    apply_oiio_limits(&options_);

    radiance::FileIdentity identity;
    if (Status s = radiance::identify(*source_, &identity); !s.ok()) return fail(s);
    const bool zbuffer =
        !identity.is_radiance() &&
        (is_zbuffer_name(name) || config.find_attribute("radiance:zbuffer_resolution"));
    const bool layer = is_layer_kind(identity.kind) || zbuffer;
    if (!(layer ? add_layer(identity, config) : add_frame(0))) {
        forget_frames();
        return false;
    }
    subimage_ = 0;
    newspec = m_spec = frames_[0].spec;
    return true;
}

bool RadianceInput::add_frame(int64_t offset) {
    Frame frame;
    if (Status s = radiance::PictureReader::open(source_, options_, &frame.reader, offset); !s.ok())
        return fail(s);
    const radiance::PictureReader& reader = *frame.reader;

    PictureMetadata picture;
    picture.header = reader.header();
    picture.format = reader.format();
    picture.orientation = reader.resolution().exif_orientation();
    picture.resolution_style = reader.resolution().style_of_line(reader.resolution_line());
    if (physical_units_) {
        frame.scale = radiance::physical_units_factors(reader.format(), picture.header);
        picture.header.remove_variable("EXPOSURE");
        picture.header.remove_variable("COLORCORR");
    }

    frame.spec = ImageSpec(reader.scanline_length(), reader.scanline_count(), reader.channels(),
                           TypeDesc::FLOAT);
    frame.spec.channelnames = channel_names(reader);
    frame.spec.alpha_channel = -1;
    metadata_to_spec(picture, &frame.spec);
    if (picture.format.model == ColourModel::Spectral) {
        // The spectral layout's names, attributes and unit, whose values have the EXPOSURE
        // product divided out whether or not physical units were asked for.
        frame.spectral = plan_spectral_read(reader.channels(), reader.header(), spectral_preview_);
        frame.scale.clear();
        describe_spectral_layout(*frame.spectral, picture.header, &frame.spec);
    }
    if (!target_colour_space_.empty() && !convert_colours(picture, &frame)) return false;
#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    // OIIO's own limits (limits:channels, limits:imagesize_MB) on top of the core's.
    const int any = std::numeric_limits<int>::max();
    const int most_channels = radiance::kMaxSpectralChannels + 3;  // with the preview's R, G, B
    if (!check_open(frame.spec, {0, any, 0, any, 0, 1, 0, most_channels})) return false;
#endif
    frames_.push_back(std::move(frame));
    return true;
}

bool RadianceInput::add_layer(const radiance::FileIdentity& identity, const ImageSpec& config) {
    LayerHints hints;
    hints.world_positions = config.get_int_attribute("radiance:world_positions", 0) != 0;
    hints.zbuffer_resolution = config.get_string_attribute("radiance:zbuffer_resolution");
    hints.zbuffer_picture = config.get_string_attribute("radiance:zbuffer_picture");
    hints.limits.header = options_.header_limits;
    hints.limits.max_dimension = options_.max_dimension;
    hints.limits.max_image_bytes = options_.max_image_bytes;
    hints.limits.max_scanline_bytes = options_.max_scanline_bytes;
    hints.threads = options_.threads;
    hints.executor = options_.executor;
    Frame frame;
    const Status s = is_layer_kind(identity.kind)
                         ? open_layer_image(source_, identity.kind, hints, &frame.layer)
                         : open_zbuffer_image(source_, name_, hints, &frame.layer);
    if (!s.ok()) return fail(s);
    frame.spec = frame.layer->spec();
#if OIIO_VERSION >= OIIO_MAKE_VERSION(2, 5, 0)
    const int any = std::numeric_limits<int>::max();
    if (!check_open(frame.spec, {0, any, 0, any, 0, 1, 0, any})) return false;
#endif
    frames_.push_back(std::move(frame));
    no_more_frames_ = true;  // a layer or matrix is the whole file
    return true;
}

bool RadianceInput::seek_subimage(int subimage, int miplevel) {
    lock_guard lock(*this);
    if (subimage < 0 || miplevel != 0 || frames_.empty()) return false;
    // Frames are found one after another: frame k starts where frame k-1's data ends.
    while (static_cast<int>(frames_.size()) <= subimage) {
        if (no_more_frames_) return false;
        int64_t end = 0;
        if (Status s = frames_.back().reader->end_offset(&end); !s.ok()) return fail(s);
        uint8_t magic[2] = {0, 0};
        size_t got = 0;
        if (!source_->read_at(end, magic, 2, &got).ok() || got < 2 || magic[0] != '#' ||
            magic[1] != '?') {
            no_more_frames_ = true;  // end of file, or trailing bytes that are not a picture
            return false;
        }
        if (!add_frame(end)) return false;
    }
    subimage_ = subimage;
    m_spec = frames_[static_cast<size_t>(subimage)].spec;
    return true;
}

bool RadianceInput::read_rows(int subimage, int miplevel, int ybegin, int yend, void* data) {
    lock_guard lock(*this);
    if (!seek_subimage(subimage, miplevel)) return false;
    Frame& frame = frames_[static_cast<size_t>(subimage)];
    if (ybegin < 0 || yend > frame.spec.height || ybegin > yend) {
        errorfmt("{}: scanlines {}..{} are outside the image (height {})", name_, ybegin, yend,
                 frame.spec.height);
        return false;
    }
    if (frame.layer) {
        if (Status s = frame.layer->read_rows(ybegin, yend, data); !s.ok()) return fail(s);
        return true;
    }
    float* out = static_cast<float*>(data);
    const size_t pixels = size_t(yend - ybegin) * size_t(frame.spec.width);
    if (frame.spectral) {
        // Without preview channels the bands are converted where they were decoded.
        const bool in_place = frame.spectral->channels() == frame.spectral->bands;
        if (!in_place) decoded_.resize(pixels * size_t(frame.spectral->bands));
        float* bands = in_place ? out : decoded_.data();
        if (Status s = frame.reader->read_scanlines(ybegin, yend, bands); !s.ok()) return fail(s);
        spectral_pixels(*frame.spectral, bands, pixels, out);
        return true;
    }
    if (Status s = frame.reader->read_scanlines(ybegin, yend, out); !s.ok()) return fail(s);
    if (!frame.scale.empty()) radiance::scale_channels(frame.scale, out, pixels);
#ifdef RADIANCE_HAVE_OCIO
    if (frame.converter)
        frame.converter->apply(out, int64_t(yend - ybegin) * frame.spec.width,
                               frame.spec.nchannels);
#endif
    return true;
}

bool RadianceInput::convert_colours(const PictureMetadata& picture, Frame* frame) {
#ifdef RADIANCE_HAVE_OCIO
    const auto from = radiance::pixel_chromaticities(picture.format, picture.header);
    if (!from) {
        errorfmt("{}: radiance:colorspace converts RGB and XYZ pictures, not spectral ones", name_);
        return false;
    }
    std::unique_ptr<const ColourConversion> converter;
    if (Status s = make_colour_conversion(colour_config_, *from, target_colour_space_, &converter);
        !s.ok())
        return fail(s.in_source(name_));
    frame->spec.attribute("oiio:ColorSpace", converter->target_name());
    if (const auto& primaries = converter->target_primaries()) {
        float c[8];
        for (size_t i = 0; i < 8; ++i) c[i] = static_cast<float>((*primaries)[i]);
        frame->spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), c);
    } else {
        frame->spec.erase_attribute("chromaticities");
    }
    frame->converter = std::move(converter);
    return true;
#else
    (void)picture;
    (void)frame;
    errorfmt("{}: radiance:colorspace needs a plugin built with OpenColorIO", name_);
    return false;
#endif
}

bool RadianceInput::read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) {
    return read_rows(subimage, miplevel, y, y + 1, data);
}

bool RadianceInput::read_native_scanlines(int subimage, int miplevel, int ybegin, int yend,
                                          int /*z*/, void* data) {
    return read_rows(subimage, miplevel, ybegin, yend, data);
}

bool RadianceInput::read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                                          int chbegin, int chend, void* data) {
    lock_guard lock(*this);
    if (!seek_subimage(subimage, miplevel)) return false;
    const int channels = m_spec.nchannels;
    if (chbegin == 0 && chend >= channels) return read_rows(subimage, miplevel, ybegin, yend, data);
    if (chbegin < 0 || chend > channels || chbegin >= chend) {
        errorfmt("{}: channels {}..{} requested of {}", name_, chbegin, chend, channels);
        return false;
    }
    // A few rows at a time through a scratch buffer, keeping the channels asked for. Every
    // channel of an image has the same type (float; uint32 for identifiers).
    const size_t width = static_cast<size_t>(m_spec.width);
    const size_t sample = m_spec.format.size();
    const size_t pixel = sample * static_cast<size_t>(channels);
    const size_t kept = sample * static_cast<size_t>(chend - chbegin);
    const int batch = std::max(1, static_cast<int>((4u << 20) / (width * pixel)));
    std::vector<unsigned char> rows(width * pixel * static_cast<size_t>(batch));
    unsigned char* out = static_cast<unsigned char*>(data);
    for (int y = ybegin; y < yend; y += batch) {
        const int n = std::min(batch, yend - y);
        if (!read_native_scanlines(subimage, miplevel, y, y + n, z, rows.data())) return false;
        for (size_t p = 0; p < width * static_cast<size_t>(n); ++p, out += kept)
            std::memcpy(out, &rows[p * pixel + sample * static_cast<size_t>(chbegin)], kept);
    }
    return true;
}

bool RadianceInput::read_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                                   int chbegin, int chend, TypeDesc format, void* data,
                                   OIIO::stride_t xstride, OIIO::stride_t ystride) {
    {
        lock_guard lock(*this);
        if (!seek_subimage(subimage, miplevel)) return false;
        const OIIO::stride_t pixel = OIIO::stride_t(m_spec.pixel_bytes());
        const OIIO::stride_t row = pixel * m_spec.width;
        const bool native_layout = (format == m_spec.format || format == TypeDesc::UNKNOWN) &&
                                   chbegin == 0 && chend == m_spec.nchannels &&
                                   (xstride == OIIO::AutoStride || xstride == pixel) &&
                                   (ystride == OIIO::AutoStride || ystride == row);
        if (native_layout)  // OIIO's own read stops at the last scanline; so does this one
            return read_rows(subimage, miplevel, ybegin, std::min(yend, m_spec.height), data);
    }
    return ImageInput::read_scanlines(subimage, miplevel, ybegin, yend, z, chbegin, chend, format,
                                      data, xstride, ystride);
}

void RadianceInput::forget_frames() {
    lock_guard lock(*this);
    frames_.clear();  // the readers hold the source, which may read through the proxy
    source_.reset();
    subimage_ = -1;
    no_more_frames_ = false;
}

bool RadianceInput::close() {
    forget_frames();
    ioproxy_clear();
    return true;
}

}  // namespace

OIIO::ImageInput* create_radiance_input() { return new RadianceInput; }

}  // namespace radiance_plugin
