// SPDX-License-Identifier: Apache-2.0
#include "layer_images.hpp"

#include <strings.h>

#include <functional>
#include <vector>

#include "metadata_map.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/matrix.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/spectral_bands.hpp"
#include "radiance/zbuffer.hpp"
#include "spectral_layout.hpp"

namespace radiance_plugin {
namespace {

using OIIO::ImageSpec;
using OIIO::TypeDesc;
using radiance::ErrorKind;
using radiance::FileKind;
using radiance::Status;

using RowReader = std::function<Status(int begin, int end, void* out)>;

// A layer read through one of the library's readers, which `read` holds.
class ReaderImage final : public LayerImage {
public:
    ReaderImage(ImageSpec spec, RowReader read) : read_(std::move(read)) {
        spec_ = std::move(spec);
    }
    Status read_rows(int begin, int end, void* out) const override {
        return read_(begin, end, out);
    }

private:
    RowReader read_;
};

// The stored raster of a layer: scanlines as rows, as for pictures.
ImageSpec layer_spec(const radiance::Resolution& resolution, TypeDesc type,
                     std::vector<std::string> channels, const char* layer) {
    ImageSpec spec(resolution.scanline_length(), resolution.scanline_count(),
                   static_cast<int>(channels.size()), type);
    spec.channelnames = std::move(channels);
    spec.alpha_channel = -1;
    spec.z_channel = spec.channelnames.size() == 1 && spec.channelnames[0] == "Z" ? 0 : -1;
    spec.attribute(attr::kLayer, layer);
    return spec;
}

void add_header(const radiance::InfoHeader& header, const radiance::Resolution& resolution,
                const std::string& format, ImageSpec* spec) {
    header_metadata_to_spec(header, resolution.exif_orientation(), spec);
    spec->attribute(attr::kFormat, format);
}

radiance::LayerReaderOptions layer_options(const LayerHints& hints) {
    radiance::LayerReaderOptions options;
    options.limits = hints.limits;
    options.threads = hints.threads;
    options.executor = hints.executor;
    return options;
}

Status open_depth(std::shared_ptr<const radiance::ByteSource> source, const LayerHints& hints,
                  std::unique_ptr<LayerImage>* out) {
    std::unique_ptr<radiance::DepthMapReader> reader;
    RADIANCE_TRY(radiance::DepthMapReader::open(std::move(source), layer_options(hints), &reader));
    if (hints.world_positions) RADIANCE_TRY(reader->world_position_status());
    ImageSpec spec =
        hints.world_positions
            ? layer_spec(reader->resolution(), TypeDesc::FLOAT, {"P.X", "P.Y", "P.Z"}, "depth")
            : layer_spec(reader->resolution(), TypeDesc::FLOAT, {"Z"}, "depth");
    add_header(reader->header(), reader->resolution(), radiance::kDepthMapFormat, &spec);
    const std::string& refdepth = reader->reference_depth_text();
    spec.attribute(attr::kRefdepth, refdepth);
    spec.attribute(attr::kReferenceDepth, static_cast<float>(reader->reference_depth()));
    const size_t slash = refdepth.find('/');
    if (slash != std::string::npos && slash + 1 < refdepth.size())
        spec.attribute(attr::kDepthUnit, refdepth.substr(slash + 1));
    std::shared_ptr<const radiance::DepthMapReader> shared = std::move(reader);
    RowReader read;
    if (hints.world_positions)
        read = [shared](int b, int e, void* o) {
            return shared->read_world_positions(b, e, static_cast<float*>(o));
        };
    else
        read = [shared](int b, int e, void* o) {
            return shared->read_depths(b, e, static_cast<float*>(o));
        };
    *out = std::make_unique<ReaderImage>(std::move(spec), std::move(read));
    return Status();
}

Status open_normals(std::shared_ptr<const radiance::ByteSource> source, const LayerHints& hints,
                    std::unique_ptr<LayerImage>* out) {
    std::unique_ptr<radiance::NormalMapReader> reader;
    RADIANCE_TRY(radiance::NormalMapReader::open(std::move(source), layer_options(hints), &reader));
    ImageSpec spec =
        layer_spec(reader->resolution(), TypeDesc::FLOAT, {"N.X", "N.Y", "N.Z"}, "normal");
    add_header(reader->header(), reader->resolution(), radiance::kNormalMapFormat, &spec);
    std::shared_ptr<const radiance::NormalMapReader> shared = std::move(reader);
    *out = std::make_unique<ReaderImage>(std::move(spec), [shared](int b, int e, void* o) {
        return shared->read_normals(b, e, static_cast<float*>(o));
    });
    return Status();
}

Status open_identifiers(std::shared_ptr<const radiance::ByteSource> source, const LayerHints& hints,
                        std::unique_ptr<LayerImage>* out) {
    std::unique_ptr<radiance::IdentifierMapReader> reader;
    RADIANCE_TRY(
        radiance::IdentifierMapReader::open(std::move(source), layer_options(hints), &reader));
    ImageSpec spec = layer_spec(reader->resolution(), TypeDesc::UINT32, {"ID"}, "identifier");
    add_header(reader->header(), reader->resolution(),
               radiance::identifier_map_format(reader->index_bytes()), &spec);
    const std::vector<std::string>& names = reader->identifiers();
    if (!names.empty()) {
        std::vector<OIIO::ustring> table(names.begin(), names.end());
        spec.attribute(attr::kIdentifiers, TypeDesc(TypeDesc::STRING, int(table.size())),
                       table.data());
    }
    std::shared_ptr<const radiance::IdentifierMapReader> shared = std::move(reader);
    *out = std::make_unique<ReaderImage>(std::move(spec), [shared](int b, int e, void* o) {
        return shared->read_indices(b, e, static_cast<uint32_t*>(o));
    });
    return Status();
}

std::vector<std::string> matrix_channels(const radiance::MatrixReader& reader) {
    switch (reader.components()) {
        case 1: return {"Y"};
        case 3: return {"R", "G", "B"};
        default: break;
    }
    // Named as the spectral layout names a picture's bands, without its attributes: a matrix's
    // values are coefficients, not the layout's spectral radiance.
    std::vector<std::string> names;
    for (double centre : radiance::band_centres(reader.components(), reader.wavelength_splits()))
        names.push_back(layout_channel_name(centre));
    return names;
}

Status open_matrix(std::shared_ptr<const radiance::ByteSource> source, const LayerHints& hints,
                   std::unique_ptr<LayerImage>* out) {
    radiance::MatrixReaderOptions options;
    options.limits = hints.limits;
    std::unique_ptr<radiance::MatrixReader> reader;
    RADIANCE_TRY(radiance::MatrixReader::open(std::move(source), options, &reader));
    radiance::Resolution rows_by_columns;  // rows top to bottom, columns left to right
    rows_by_columns.xres = reader->columns();
    rows_by_columns.yres = reader->rows();
    ImageSpec spec =
        layer_spec(rows_by_columns, TypeDesc::FLOAT, matrix_channels(*reader), "matrix");
    add_header(reader->header(), rows_by_columns, radiance::matrix_format_name(reader->format()),
               &spec);
    if (reader->components() != 1 && reader->components() != 3) {
        const auto& splits = reader->wavelength_splits();
        float values[4];
        for (size_t i = 0; i < 4; ++i) values[i] = static_cast<float>(splits[i]);
        spec.attribute(attr::kWavelengthSplits, TypeDesc(TypeDesc::FLOAT, 4), values);
    }
    std::shared_ptr<const radiance::MatrixReader> shared = std::move(reader);
    *out = std::make_unique<ReaderImage>(std::move(spec), [shared](int b, int e, void* o) {
        return shared->read_rows(b, e, static_cast<float*>(o));
    });
    return Status();
}

}  // namespace

bool is_layer_kind(FileKind kind) {
    return kind == FileKind::DepthMap || kind == FileKind::NormalMap ||
           kind == FileKind::IdentifierMap || kind == FileKind::Matrix;
}

Status open_layer_image(std::shared_ptr<const radiance::ByteSource> source, FileKind kind,
                        const LayerHints& hints, std::unique_ptr<LayerImage>* out) {
    switch (kind) {
        case FileKind::DepthMap: return open_depth(std::move(source), hints, out);
        case FileKind::NormalMap: return open_normals(std::move(source), hints, out);
        case FileKind::IdentifierMap: return open_identifiers(std::move(source), hints, out);
        case FileKind::Matrix: return open_matrix(std::move(source), hints, out);
        default: break;
    }
    return Status::failure(ErrorKind::BadFormat, std::string("not a render layer or matrix but ") +
                                                     radiance::describe_kind(kind))
        .in_source(source->name());
}

bool is_zbuffer_name(const std::string& path) {
    return path.size() > 4 && strcasecmp(path.c_str() + path.size() - 4, ".zbf") == 0;
}

Status zbuffer_resolution(const std::string& path, const LayerHints& hints,
                          radiance::Resolution* out) {
    if (!hints.zbuffer_resolution.empty())
        return radiance::parse_resolution(hints.zbuffer_resolution, out).in_source(path);
    std::string picture = hints.zbuffer_picture;
    if (picture.empty()) RADIANCE_TRY(radiance::find_zbuffer_picture(path, &picture));
    return radiance::picture_resolution(picture, out);
}

Status open_zbuffer_image(std::shared_ptr<const radiance::ByteSource> source,
                          const std::string& path, const LayerHints& hints,
                          std::unique_ptr<LayerImage>* out) {
    radiance::Resolution resolution;
    RADIANCE_TRY(zbuffer_resolution(path, hints, &resolution));
    std::unique_ptr<radiance::ZBufferReader> reader;
    RADIANCE_TRY(radiance::ZBufferReader::open(std::move(source), resolution, layer_options(hints),
                                               &reader));
    ImageSpec spec = layer_spec(resolution, TypeDesc::FLOAT, {"Z"}, "zbuffer");
    spec.attribute("Orientation", resolution.exif_orientation());
    std::shared_ptr<const radiance::ZBufferReader> shared = std::move(reader);
    *out = std::make_unique<ReaderImage>(std::move(spec), [shared](int b, int e, void* o) {
        return shared->read_depths(b, e, static_cast<float*>(o));
    });
    return Status();
}

}  // namespace radiance_plugin
