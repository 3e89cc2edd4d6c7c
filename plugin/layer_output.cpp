// SPDX-License-Identifier: Apache-2.0
#include "layer_output.hpp"

#include <strings.h>

#include <array>

#include "metadata_map.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/normal_map.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using radiance::ErrorKind;
using radiance::Status;

bool has_extension(const std::string& name, const char* extension) {
    const size_t dot = name.rfind('.');
    return dot != std::string::npos && strcasecmp(name.c_str() + dot + 1, extension) == 0;
}

// The spec's channels a layer takes, in the layer's order: those of `names`, else all of them
// when the spec has exactly as many.
Status layer_channels(const ImageSpec& spec, const std::vector<std::string>& names,
                      const char* layer, std::vector<int>* out) {
    out->clear();
    for (const std::string& name : names) {
        const int c = spec.channelindex(name);
        if (c < 0) break;
        out->push_back(c);
    }
    if (out->size() == names.size()) return Status();
    out->clear();
    if (spec.nchannels == static_cast<int>(names.size())) {
        for (int c = 0; c < spec.nchannels; ++c) out->push_back(c);
        return Status();
    }
    std::string wanted;
    for (const std::string& name : names) wanted += (wanted.empty() ? "" : " ") + name;
    return Status::failure(ErrorKind::Unsupported,
                           std::string("cannot write ") + std::to_string(spec.nchannels) +
                               " channels as " + layer + ": it takes channels named " + wanted +
                               ", or an image of " + std::to_string(names.size()) +
                               (names.size() == 1 ? " channel" : " channels"));
}

// The reference depth to encode with: rad:REFDEPTH, else the header's REFDEPTH line, else 1 (what
// Radiance's decoders assume without one).
std::string reference_depth(const ImageSpec& spec, const radiance::InfoHeader& header) {
    const std::string attribute = spec.get_string_attribute(attr::kRefdepth);
    if (!attribute.empty()) return attribute;
    const std::string prefix = "REFDEPTH=";
    std::string found = "1";
    for (const std::string& line : header.lines())
        if (line.compare(0, prefix.size(), prefix) == 0) found = line.substr(prefix.size());
    const size_t begin = found.find_first_not_of(" \t");
    if (begin == std::string::npos) return "1";
    return found.substr(begin, found.find_last_not_of(" \t\r") - begin + 1);
}

// The layer's values of each pixel gathered from the spec's rows.
class Gather {
public:
    Gather(const ImageSpec& spec, std::vector<int> channels)
        : width_(size_t(spec.width)), in_(size_t(spec.nchannels)), channels_(std::move(channels)) {}
    const float* operator()(int count, const float* rows) {
        const size_t pixels = size_t(count) * width_;
        values_.resize(pixels * channels_.size());
        float* out = values_.data();
        for (size_t p = 0; p < pixels; ++p)
            for (int c : channels_) *out++ = rows[p * in_ + size_t(c)];
        return values_.data();
    }

private:
    size_t width_, in_;
    std::vector<int> channels_;
    std::vector<float> values_;
};

class DepthWriter final : public LayerWriter {
public:
    DepthWriter(std::unique_ptr<radiance::DepthMapWriter> writer, Gather gather)
        : writer_(std::move(writer)), gather_(std::move(gather)) {}
    Status write_rows(int count, const float* rows) override {
        return writer_->write_depths(count, gather_(count, rows));
    }
    Status finish() override { return writer_->finish(); }
    int rows_written() const override { return writer_->scanlines_written(); }

private:
    std::unique_ptr<radiance::DepthMapWriter> writer_;
    Gather gather_;
};

class NormalWriter final : public LayerWriter {
public:
    NormalWriter(std::unique_ptr<radiance::NormalMapWriter> writer, Gather gather)
        : writer_(std::move(writer)), gather_(std::move(gather)) {}
    Status write_rows(int count, const float* rows) override {
        return writer_->write_normals(count, gather_(count, rows));
    }
    Status finish() override { return writer_->finish(); }
    int rows_written() const override { return writer_->scanlines_written(); }

private:
    std::unique_ptr<radiance::NormalMapWriter> writer_;
    Gather gather_;
};

}  // namespace

LayerKind layer_kind_for(const std::string& name, const ImageSpec& spec) {
    if (has_extension(name, "dpt")) return LayerKind::Depth;
    if (has_extension(name, "nrm")) return LayerKind::Normal;
    // A picture's name keeps a picture, whatever the image was read from.
    for (const char* picture : {"hdr", "pic", "rgbe", "xyze", "hsr"})
        if (has_extension(name, picture)) return LayerKind::None;
    const std::string layer = spec.get_string_attribute(attr::kLayer);
    if (layer == "depth") return LayerKind::Depth;
    if (layer == "normal") return LayerKind::Normal;
    return LayerKind::None;
}

Status open_layer_writer(radiance::ByteSink* sink, const ImageSpec& spec, LayerKind kind,
                         std::unique_ptr<LayerWriter>* out) {
    radiance::InfoHeader header;
    int orientation = 1;
    RADIANCE_TRY(spec_to_layer_header(spec, &header, &orientation).in_source(sink->name()));
    radiance::Resolution resolution;
    resolution.flags = radiance::Resolution::flags_for_exif_orientation(orientation);
    // The stored raster is width x height; the resolution line gives the true image's size.
    resolution.xres = resolution.y_major() ? spec.width : spec.height;
    resolution.yres = resolution.y_major() ? spec.height : spec.width;
    std::vector<int> channels;
    if (kind == LayerKind::Depth) {
        RADIANCE_TRY(layer_channels(spec, {"Z"}, "a depth map", &channels).in_source(sink->name()));
        std::unique_ptr<radiance::DepthMapWriter> writer;
        RADIANCE_TRY(radiance::DepthMapWriter::open(sink, header, reference_depth(spec, header),
                                                    resolution, {}, &writer));
        *out = std::make_unique<DepthWriter>(std::move(writer), Gather(spec, channels));
        return Status();
    }
    RADIANCE_TRY(layer_channels(spec, {"N.X", "N.Y", "N.Z"}, "a normal map", &channels)
                     .in_source(sink->name()));
    std::unique_ptr<radiance::NormalMapWriter> writer;
    RADIANCE_TRY(radiance::NormalMapWriter::open(sink, header, resolution, {}, &writer));
    *out = std::make_unique<NormalWriter>(std::move(writer), Gather(spec, channels));
    return Status();
}

}  // namespace radiance_plugin
