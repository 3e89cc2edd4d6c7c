// SPDX-License-Identifier: Apache-2.0
// The threaded paths of the picture writer and reader must give exactly the bytes and floats of
// the single-threaded ones, and the float and byte interfaces must agree, for pictures full of the
// awkward values (specials and sampled patterns), RLE, flat and spectral alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "float_patterns.hpp"
#include "radiance/picture_reader.hpp"
#include "radiance/picture_writer.hpp"

namespace radiance::numeric {
namespace {

struct Shape {
    PixelFormat format;
    int width, height;
};

std::vector<float> awkward_pixels(const Shape& shape) {
    std::vector<uint32_t> bits;
    for (const NamedPattern& p : special_patterns()) bits.push_back(p.bits);
    for (uint32_t u : sampled_patterns(40009)) bits.push_back(u);
    const size_t n = static_cast<size_t>(shape.width) * shape.height * shape.format.channels;
    std::vector<float> px(n);
    // A walk through the patterns that stands still for a while every 37 values, so the
    // encoder meets runs as well as literals.
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
        if (i % 37 <= 20) k = (k * 7 + 3) % bits.size();
        px[i] = float_from_bits(bits[k]);
    }
    return px;
}

std::vector<uint8_t> write_picture(const Shape& shape, const std::vector<float>& px, int threads) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "memory");
    Resolution res;
    res.xres = shape.width;
    res.yres = shape.height;
    WriterOptions options;
    options.threads = threads;
    std::unique_ptr<PictureWriter> w;
    EXPECT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), shape.format, res, options, &w).ok());
    EXPECT_TRUE(w->write_scanlines(shape.height, px.data()).ok());
    EXPECT_TRUE(w->finish().ok());
    return bytes;
}

std::vector<float> read_picture(const std::vector<uint8_t>& bytes, int threads) {
    ReaderOptions options;
    options.threads = threads;
    options.min_pixels_per_thread = 0;  // threaded whatever the picture's size
    std::unique_ptr<PictureReader> r;
    EXPECT_TRUE(
        PictureReader::open(memory_source(bytes.data(), bytes.size(), "memory"), options, &r).ok());
    if (!r) return {};
    std::vector<float> out(static_cast<size_t>(r->scanline_length()) * r->scanline_count() *
                           r->channels());
    EXPECT_TRUE(r->read_scanlines(0, r->scanline_count(), out.data()).ok());
    return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

class ThreadedIdentity : public ::testing::TestWithParam<Shape> {};

TEST_P(ThreadedIdentity, WriterAndReaderAgreeAcrossThreadCounts) {
    const Shape shape = GetParam();
    const std::vector<float> px = awkward_pixels(shape);
    const std::vector<uint8_t> one = write_picture(shape, px, 1);
    ASSERT_FALSE(one.empty());
    for (int threads : {2, 3, 0})
        EXPECT_EQ(write_picture(shape, px, threads), one) << threads << " threads";

    // The byte interface with the batch encoder gives the same file.
    std::vector<uint8_t> pixel_bytes(px.size() / shape.format.channels *
                                     shape.format.bytes_per_pixel());
    encode_pixels(px.data(), px.size() / shape.format.channels, shape.format.channels,
                  pixel_bytes.data());
    std::vector<uint8_t> via_bytes;
    {
        auto sink = memory_sink(&via_bytes, "memory");
        Resolution res;
        res.xres = shape.width;
        res.yres = shape.height;
        std::unique_ptr<PictureWriter> w;
        ASSERT_TRUE(
            PictureWriter::open(sink.get(), InfoHeader(), shape.format, res, WriterOptions(), &w)
                .ok());
        ASSERT_TRUE(w->write_scanline_bytes(shape.height, pixel_bytes.data()).ok());
        ASSERT_TRUE(w->finish().ok());
    }
    EXPECT_EQ(via_bytes, one);

    const std::vector<float> read_one = read_picture(one, 1);
    for (int threads : {2, 3, 0})
        EXPECT_TRUE(same_bits(read_picture(one, threads), read_one)) << threads << " threads";
    std::vector<float> direct(px.size());
    decode_pixels(pixel_bytes.data(), px.size() / shape.format.channels, shape.format.channels,
                  direct.data());
    EXPECT_TRUE(same_bits(read_one, direct));
    for (float v : read_one) ASSERT_TRUE(std::isfinite(v) && v >= 0);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ThreadedIdentity,
    ::testing::Values(Shape{{ColourModel::Rgb, 3}, 64, 203},        // RLE scanlines
                      Shape{{ColourModel::Rgb, 3}, 10, 77},         // flat (below the RLE minimum)
                      Shape{{ColourModel::Xyz, 3}, 40000, 17},      // flat (above the RLE maximum)
                      Shape{{ColourModel::Spectral, 7}, 33, 65}));  // spectral, always flat

}  // namespace
}  // namespace radiance::numeric
