// SPDX-License-Identifier: Apache-2.0
#include <array>
#include <mutex>

#include "coded_raster.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/geometry.hpp"

namespace radiance {

struct DepthMapReader::Impl {
    detail::CodedRaster raster;
    std::string reference_text = "1";
    bool has_reference = false;
    double reference = 1;
    Status view_status;
    ViewRays rays;
    // The float of each of the 65536 codes, made on the first read: decoding is then a lookup.
    mutable std::once_flag table_once;
    mutable std::array<float, 65536> table;

    const std::array<float, 65536>& depth_table() const {
        std::call_once(table_once, [this] {
            for (int c = -32768; c < 32768; ++c)
                table[static_cast<size_t>(c + 32768)] =
                    static_cast<float>(code_to_depth(c, reference));
        });
        return table;
    }
};

namespace {

const detail::CodedRasterKind kDepthKind{"depth map", 2, 4, 1, true};

// The value of the last REFDEPTH= line, trailing blanks removed, as Radiance keeps it.
bool reference_depth_line(const InfoHeader& header, std::string* text, int64_t* line_index) {
    bool found = false;
    const auto& lines = header.lines();
    for (size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].compare(0, 9, "REFDEPTH=") != 0) continue;
        std::string v = lines[i].substr(9);
        while (!v.empty() && (v.back() == ' ' || (v.back() >= '\t' && v.back() <= '\r')))
            v.pop_back();
        *text = v;
        *line_index = static_cast<int64_t>(i);
        found = true;
    }
    return found;
}

Status view_for_world_positions(const InfoHeader& header, ViewRays* rays) {
    if (!header.has_view())
        return Status::failure(ErrorKind::Unsupported,
                               "no VIEW in the header: world positions "
                               "need the view the map was rendered with");
    for (const std::string& line : header.lines())
        if (line.compare(0, 8, "SAMP360=") == 0)
            return Status::failure(ErrorKind::Unsupported,
                                   "SAMP360= marks a 360-degree sample layout, not the view's "
                                   "pixels: no world positions");
    Status s = ViewRays::prepare(header.view(), rays);
    if (!s.ok())
        return Status::failure(ErrorKind::BadHeader, "VIEW unusable: " + s.error().message);
    return {};
}

}  // namespace

DepthMapReader::DepthMapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DepthMapReader::~DepthMapReader() = default;

Status DepthMapReader::open(std::shared_ptr<const ByteSource> source,
                            const LayerReaderOptions& options,
                            std::unique_ptr<DepthMapReader>* out) {
    auto impl = std::make_unique<Impl>();
    InfoHeader header;
    int64_t end = 0;
    RADIANCE_TRY(detail::read_layer_header(*source, options.limits, &header, &end));
    const std::string& name = source->name();
    // A missing FORMAT is accepted, as by rcode_depth -r; another one is not.
    if (header.has_format() && header.format() != kDepthMapFormat)
        return Status::failure(
                   ErrorKind::BadFormat,
                   "FORMAT=" + header.format() + " is not a depth map (" + kDepthMapFormat + ")")
            .in_source(name)
            .at_offset(std::max<int64_t>(0, header.format_offset()));
    int64_t line = -1;
    if (reference_depth_line(header, &impl->reference_text, &line)) {
        impl->has_reference = true;
        RADIANCE_TRY(parse_reference_depth(impl->reference_text, &impl->reference)
                         .in_source(name)
                         .at_offset(std::max<int64_t>(0, header.variable_offset("REFDEPTH"))));
    }
    impl->view_status = view_for_world_positions(header, &impl->rays);
    RADIANCE_TRY(detail::open_coded_raster(std::move(source), std::move(header), end, options,
                                           kDepthKind, &impl->raster));
    out->reset(new DepthMapReader(std::move(impl)));
    return {};
}

Status DepthMapReader::open_file(const std::string& path, const LayerReaderOptions& options,
                                 std::unique_ptr<DepthMapReader>* out) {
    std::shared_ptr<const ByteSource> source;
    RADIANCE_TRY(detail::open_file_as_source(path, &source));
    return open(std::move(source), options, out);
}

const InfoHeader& DepthMapReader::header() const { return impl_->raster.header; }
const Resolution& DepthMapReader::resolution() const { return impl_->raster.resolution; }
bool DepthMapReader::has_resolution_line() const { return impl_->raster.has_resolution_line; }
const std::string& DepthMapReader::reference_depth_text() const { return impl_->reference_text; }
bool DepthMapReader::has_reference_depth() const { return impl_->has_reference; }
double DepthMapReader::reference_depth() const { return impl_->reference; }
const ByteSource& DepthMapReader::source() const { return *impl_->raster.source; }
Status DepthMapReader::world_position_status() const {
    return Status(impl_->view_status).in_source(impl_->raster.name());
}

Status DepthMapReader::read_codes(int begin, int end, int16_t* out) const {
    return impl_->raster.decode(begin, end, [out](const uint8_t* codes, int64_t first, int64_t n) {
        for (int64_t i = 0; i < n; ++i)
            out[first + i] = static_cast<int16_t>(detail::read_be_signed(codes + 2 * i, 2));
    });
}

Status DepthMapReader::read_depths(int begin, int end, float* out) const {
    const float* table = impl_->depth_table().data() + 32768;
    return impl_->raster.decode(
        begin, end, [out, table](const uint8_t* codes, int64_t first, int64_t n) {
            for (int64_t i = 0; i < n; ++i)
                out[first + i] = table[detail::read_be_signed(codes + 2 * i, 2)];
        });
}

Status DepthMapReader::read_world_positions(int begin, int end, float* out) const {
    RADIANCE_TRY(world_position_status());
    const Impl& m = *impl_;
    const Resolution& res = m.raster.resolution;
    const int64_t length = res.scanline_length();
    return m.raster.decode(begin, end, [&](const uint8_t* codes, int64_t first, int64_t n) {
        for (int64_t i = 0; i < n; ++i) {
            const int64_t pixel = first + i;
            const int scanline = begin + static_cast<int>(pixel / length);
            const int position = static_cast<int>(pixel % length);
            const double d = code_to_depth(detail::read_be_signed(codes + 2 * i, 2), m.reference);
            Vec3 origin = m.rays.view().position, direction{};
            double x, y;
            res.stored_to_location(scanline, position, &x, &y);
            Vec3 point = m.rays.view().position;
            // As rcode_depth -p: infinite depth and rays outside the view give the view point.
            if (d < kInfiniteDepth * .99 && m.rays.ray(x, y, &origin, &direction))
                for (int k = 0; k < 3; ++k) point[k] = origin[k] + d * direction[k];
            for (int k = 0; k < 3; ++k) out[3 * pixel + k] = static_cast<float>(point[k]);
        }
    });
}

}  // namespace radiance
