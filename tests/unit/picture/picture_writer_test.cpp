// SPDX-License-Identifier: Apache-2.0
// PictureWriter: the bytes of small pictures written out by hand from the spec, rle20.hdr
// reproduced from its input values, spectral layout, and failures that are reported.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "radiance/picture_writer.hpp"
#include "scanline_bytes.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

using namespace radiance::test;

ByteVector text_bytes(const std::string& s) { return ByteVector(s.begin(), s.end()); }

Status write_picture(ByteSink* sink, const InfoHeader& header, const PixelFormat& format,
                     const Resolution& res, const std::vector<float>& pixels,
                     const WriterOptions& options = {}) {
    std::unique_ptr<PictureWriter> w;
    RADIANCE_TRY(PictureWriter::open(sink, header, format, res, options, &w));
    const size_t per_scan = static_cast<size_t>(res.scanline_length()) * format.channels;
    for (int s = 0; s < res.scanline_count(); ++s)
        RADIANCE_TRY(w->write_scanlines(1, pixels.data() + per_scan * s));
    return w->finish();
}

TEST(PictureWriter, TinyPictureBytes) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    InfoHeader h;
    h.add_line("made by a test");
    ASSERT_TRUE(write_picture(sink.get(), h, PixelFormat{}, Resolution{kStandardOrientation, 2, 1},
                              {1.0f, 0.5f, 0.25f, 0, 0, 0})
                    .ok());
    const ByteVector want = concat(
        {text_bytes(
             "#?RADIANCE\nmade by a test\nFORMAT=32-bit_rle_rgbe\n\n-Y        1 +X        2\n"),
         {0x80, 0x40, 0x20, 0x81, 0, 0, 0, 0}});
    EXPECT_EQ(out, want);
}

TEST(PictureWriter, XyzeAndOrientationAndStyle) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    WriterOptions opt;
    opt.resolution_style = ResolutionStyle::Compact;
    // "+X 1 +Y 2": one file scanline of 2 pixels.
    ASSERT_TRUE(write_picture(sink.get(), InfoHeader(), PixelFormat{ColourModel::Xyz, 3},
                              Resolution{0, 1, 2}, {2, 2, 2, 1, 0, 0}, opt)
                    .ok());
    const ByteVector want = concat({text_bytes("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n+X 1 +Y 2\n"),
                                    {0x80, 0x80, 0x80, 0x82, 0x80, 0, 0, 0x81}});
    EXPECT_EQ(out, want);
}

TEST(PictureWriter, ReproducesRle20FromItsInputValues) {
    const std::string dir = test::shared_path("corpus/radiance-tools/");
    std::ifstream vals(dir + "vals20.txt"), pic(dir + "rle20.hdr", std::ios::binary);
    RADIANCE_REQUIRE_REFERENCE(vals && pic, dir + "vals20.txt and rle20.hdr");
    std::vector<float> pixels;
    float v;
    while (vals >> v) pixels.push_back(v);
    ASSERT_EQ(pixels.size(), 120u);
    const ByteVector want((std::istreambuf_iterator<char>(pic)), std::istreambuf_iterator<char>());
    InfoHeader h;
    h.add_line("pvalue -r -h -H -y 2 +x 20 -d");
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    ASSERT_TRUE(
        write_picture(sink.get(), h, PixelFormat{}, Resolution{kStandardOrientation, 20, 2}, pixels)
            .ok());
    EXPECT_EQ(out, want);
}

TEST(PictureWriter, ScanlineBytesAndMinRle) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    std::unique_ptr<PictureWriter> w;
    WriterOptions opt;
    opt.min_rle_length = 8;
    ASSERT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                    Resolution{kStandardOrientation, 8, 2}, opt, &w)
                    .ok());
    const ByteVector px = repeat_pixel({0x80, 0x40, 0x20, 0x81}, 16);
    ASSERT_TRUE(w->write_scanline_bytes(2, px.data()).ok());
    EXPECT_EQ(w->scanlines_written(), 2);
    ASSERT_TRUE(w->finish().ok());
    const ByteVector rec = {2, 2, 0, 8, 0x88, 0x80, 0x88, 0x40, 0x88, 0x20, 0x88, 0x81};
    EXPECT_EQ(out,
              concat({text_bytes("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y        2 +X        8\n"),
                      rec, rec}));
}

TEST(PictureWriter, SpectralIsFlatWithNcomp) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    InfoHeader h;
    h.add_wavelength_splits({780, 588, 480, 380});
    std::vector<float> px(20 * 4, 0.0f);
    for (int i = 0; i < 20; ++i) px[i * 4] = 1.0f;  // long runs that RLE would compress
    ASSERT_TRUE(write_picture(sink.get(), h, PixelFormat{ColourModel::Spectral, 4},
                              Resolution{kStandardOrientation, 20, 1}, px)
                    .ok());
    const std::string text(out.begin(), out.end());
    // NCOMP is added by the writer; before or after the caller's lines, FORMAT last.
    const std::string head =
        "#?RADIANCE\nWAVELENGTH_SPLITS= 780 588 480 380\nNCOMP=4\nFORMAT=Radiance_spectra\n\n";
    const std::string head_alt =
        "#?RADIANCE\nNCOMP=4\nWAVELENGTH_SPLITS= 780 588 480 380\nFORMAT=Radiance_spectra\n\n";
    EXPECT_TRUE(text.rfind(head, 0) == 0 || text.rfind(head_alt, 0) == 0) << text.substr(0, 120);
    const std::string res = "-Y        1 +X       20\n";
    const size_t data = text.find(res);
    ASSERT_NE(data, std::string::npos);
    const ByteVector pixels(out.begin() + static_cast<long>(data + res.size()), out.end());
    EXPECT_EQ(pixels, repeat_pixel({128, 0, 0, 0, 129}, 20));
}

TEST(PictureWriter, CountsAreChecked) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    std::unique_ptr<PictureWriter> w;
    ASSERT_TRUE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                    Resolution{kStandardOrientation, 3, 2}, WriterOptions(), &w)
                    .ok());
    std::vector<float> px(3 * 3 * 3, 0.5f);
    EXPECT_FALSE(w->write_scanlines(3, px.data()).ok()) << "three scanlines into a picture of two";
    std::unique_ptr<PictureWriter> w2;
    std::vector<uint8_t> out2;
    auto sink2 = memory_sink(&out2, "mem2");
    ASSERT_TRUE(PictureWriter::open(sink2.get(), InfoHeader(), PixelFormat{},
                                    Resolution{kStandardOrientation, 3, 2}, WriterOptions(), &w2)
                    .ok());
    ASSERT_TRUE(w2->write_scanlines(1, px.data()).ok());
    EXPECT_FALSE(w2->finish().ok()) << "finish with a scanline missing";
}

TEST(PictureWriter, FailingSinkIsReported) {
    // The sink takes `capacity` bytes and then fails; the failure must surface from write or
    // finish, whether scanlines go one at a time or many at once on several threads.
    for (int threads : {1, 4}) {
        for (size_t capacity : {size_t(0), size_t(10), size_t(60), size_t(200), size_t(5000)}) {
            size_t taken = 0;
            auto sink = callback_sink(
                [&](const void*, size_t n) -> size_t {
                    const size_t room = capacity - taken;
                    const size_t k = n < room ? n : room;
                    taken += k;
                    return k;
                },
                "failing.hdr");
            WriterOptions opt;
            opt.threads = threads;
            std::unique_ptr<PictureWriter> w;
            Status s = PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                           Resolution{kStandardOrientation, 100, 30}, opt, &w);
            bool failed = !s.ok();
            std::vector<float> rows(300 * 30);
            for (size_t i = 0; i < rows.size(); ++i)
                rows[i] = static_cast<float>(i % 7) * 0.1f + 0.01f * static_cast<float>(i % 300);
            const int per_call = threads == 1 ? 1 : 10;
            for (int y = 0; y < 30 && !failed; y += per_call)
                failed =
                    !w->write_scanlines(per_call, rows.data() + static_cast<size_t>(y) * 300).ok();
            if (!failed) {
                Status f = w->finish();
                failed = !f.ok();
                if (failed) {
                    EXPECT_NE(f.describe().find("failing.hdr"), std::string::npos) << f.describe();
                }
            }
            EXPECT_TRUE(failed) << "capacity " << capacity << ", " << threads << " threads";
            if (w) {
                EXPECT_FALSE(w->finish().ok()) << "failure is sticky, capacity " << capacity;
            }
        }
    }
}

TEST(PictureWriter, InvalidFormatsAreRefused) {
    std::vector<uint8_t> out;
    auto sink = memory_sink(&out, "mem");
    std::unique_ptr<PictureWriter> w;
    EXPECT_FALSE(PictureWriter::open(sink.get(), InfoHeader(),
                                     PixelFormat{ColourModel::Spectral, 3},
                                     Resolution{kStandardOrientation, 3, 2}, WriterOptions(), &w)
                     .ok());
    EXPECT_FALSE(PictureWriter::open(sink.get(), InfoHeader(),
                                     PixelFormat{ColourModel::Spectral, 25},
                                     Resolution{kStandardOrientation, 3, 2}, WriterOptions(), &w)
                     .ok());
    EXPECT_FALSE(PictureWriter::open(sink.get(), InfoHeader(), PixelFormat{},
                                     Resolution{kStandardOrientation, 0, 2}, WriterOptions(), &w)
                     .ok());
}

}  // namespace
}  // namespace radiance
