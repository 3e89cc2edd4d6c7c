// SPDX-License-Identifier: Apache-2.0
// The plugin through OpenImageIO's C++ API: files, in-memory IOProxy reads and writes, config
// hints, ImageCache and TextureSystem, type conversion and the writer's refusals.
//
// Expected pixels are worked out by hand from Radiance's definition, (m + 0.5) * 2^(E - 136), and
// expected bytes from its encoding (mantissa = truncated fraction * 256 of the largest component).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "radiance_oiio/register_format.hpp"

namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// Declared before any test touches OIIO, as a program would in main().
const bool registered = (radiance_oiio::register_format(), true);

// 3 x 2, flat scanlines (too short for RLE), EXPOSURE=2.
std::string small_picture() {
    std::string s = "#?RADIANCE\nEXPOSURE=2\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 3\n";
    const unsigned char pixels[] = {128, 64,  32,  129, 0,   0,   0,  0,   255, 255, 255, 128,
                                    96,  160, 224, 134, 200, 100, 50, 120, 64,  128, 200, 136};
    s.append(reinterpret_cast<const char*>(pixels), sizeof pixels);
    return s;
}

// (m + 0.5) * 2^(E-136) for the pixels above. Every pixel is normalised (largest mantissa at
// least 128), as Radiance writes them, so these values also encode back to the same bytes.
const std::vector<float> kSmallPixels = {
    1.00390625f,    0.50390625f,    0.25390625f,   0,       0,       0,
    0.998046875f,   0.998046875f,   0.998046875f,  24.125f, 40.125f, 56.125f,
    200.5f / 65536, 100.5f / 65536, 50.5f / 65536, 64.5f,   128.5f,  200.5f};

class TempDir {
public:
    TempDir() {
        char pattern[] = "/tmp/radiance-oiio-test-XXXXXX";
        path_ = mkdtemp(pattern);
    }
    ~TempDir() { OIIO::Filesystem::remove_all(path_); }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<float> read_all(ImageInput& in) {
    const ImageSpec& spec = in.spec();
    std::vector<float> pixels(spec.image_pixels() * size_t(spec.nchannels));
    EXPECT_TRUE(in.read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, pixels.data()))
        << in.geterror();
    return pixels;
}

TEST(PluginRead, FileGivesRadianceValuesAndMetadata) {
    ASSERT_TRUE(registered);
    TempDir dir;
    write_bytes(dir.file("small.hdr"), small_picture());
    auto in = ImageInput::open(dir.file("small.hdr"));
    ASSERT_TRUE(in) << OIIO::geterror();
    EXPECT_STREQ(in->format_name(), "radiance");
    const ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 3);
    EXPECT_EQ(spec.height, 2);
    ASSERT_EQ(spec.nchannels, 3);
    EXPECT_EQ(spec.format, TypeDesc::FLOAT);
    EXPECT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));
    EXPECT_EQ(spec.get_int_attribute("Orientation"), 1);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("rad:EXPOSURE"), 2);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("whiteLuminance"), 179.0f / 2);
    EXPECT_EQ(read_all(*in), kSmallPixels);
}

TEST(PluginRead, InMemoryProxy) {
    const std::string bytes = small_picture();
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = ImageInput::open("in-memory.hdr", nullptr, &proxy);
    ASSERT_TRUE(in) << OIIO::geterror();
    EXPECT_STREQ(in->format_name(), "radiance");
    EXPECT_EQ(read_all(*in), kSmallPixels);
}

// With a config, OIIO 2.4's ImageInput::open(name, config, proxy) does not pass the proxy on; the
// config's "oiio:ioproxy" does.
void add_proxy(ImageSpec* config, OIIO::Filesystem::IOProxy* proxy) {
    config->attribute("oiio:ioproxy", TypeDesc::PTR, &proxy);
}

TEST(PluginRead, ConfigHints) {
    const std::string bytes = small_picture();
    {
        OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
        ImageSpec config;
        config.attribute("radiance:no_offset", 1);
        add_proxy(&config, &proxy);
        auto in = ImageInput::open("in-memory.hdr", &config);
        ASSERT_TRUE(in) << OIIO::geterror();
        const std::vector<float> pixels = read_all(*in);
        EXPECT_EQ(pixels[0], 1.0f);  // 128 * 2^-7
        EXPECT_EQ(pixels[1], 0.5f);
        EXPECT_EQ(pixels[2], 0.25f);
        EXPECT_EQ(pixels[9], 24.0f);  // 96 * 2^-2
    }
    {
        OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
        ImageSpec config;
        config.attribute("radiance:physical_units", 1);
        add_proxy(&config, &proxy);
        auto in = ImageInput::open("in-memory.hdr", &config);
        ASSERT_TRUE(in) << OIIO::geterror();
        const std::vector<float> pixels = read_all(*in);
        for (size_t i = 0; i < pixels.size(); ++i) EXPECT_EQ(pixels[i], kSmallPixels[i] / 2);
        EXPECT_FLOAT_EQ(in->spec().get_float_attribute("whiteLuminance"), 179);
        EXPECT_EQ(in->spec().find_attribute("rad:EXPOSURE"), nullptr);
        EXPECT_EQ(in->spec().get_string_attribute("rad:Header").find("EXPOSURE"),
                  std::string::npos);
    }
}

TEST(PluginRead, ScanlinesInAnyOrder) {
    const std::string bytes = small_picture();
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = ImageInput::open("in-memory.hdr", nullptr, &proxy);
    ASSERT_TRUE(in);
    std::vector<float> row(9);
    ASSERT_TRUE(in->read_scanline(1, 0, TypeDesc::FLOAT, row.data()));
    EXPECT_EQ(row, std::vector<float>(kSmallPixels.begin() + 9, kSmallPixels.end()));
    ASSERT_TRUE(in->read_scanline(0, 0, TypeDesc::FLOAT, row.data()));
    EXPECT_EQ(row, std::vector<float>(kSmallPixels.begin(), kSmallPixels.begin() + 9));
    std::vector<float> both(18);
    ASSERT_TRUE(in->read_native_scanlines(0, 0, 0, 2, 0, both.data()));
    EXPECT_EQ(both, kSmallPixels);
    EXPECT_FALSE(in->read_native_scanlines(0, 0, 1, 3, 0, both.data()));
}

// read_scanlines goes straight to the decoder for float (or native) data in the native layout,
// and through OIIO for anything else: each way gives the same values.
TEST(PluginRead, ReadScanlinesInEveryLayout) {
    const std::string bytes = small_picture();
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = ImageInput::open("in-memory.hdr", nullptr, &proxy);
    ASSERT_TRUE(in);
    for (TypeDesc format : {TypeDesc::FLOAT, TypeDesc::UNKNOWN}) {
        std::vector<float> all(18, -1);
        ASSERT_TRUE(in->read_scanlines(0, 0, 0, 2, 0, 0, 3, format, all.data())) << in->geterror();
        EXPECT_EQ(all, kSmallPixels);
        std::vector<float> tail(9, -1);  // yend past the image stops at its last scanline
        ASSERT_TRUE(in->read_scanlines(0, 0, 1, 5, 0, 0, 3, format, tail.data()));
        EXPECT_EQ(tail, std::vector<float>(kSmallPixels.begin() + 9, kSmallPixels.end()));
    }
    // Scanlines 16 floats apart: the rows land at the stride, the gaps are left alone.
    std::vector<float> strided(32, -1);
    ASSERT_TRUE(in->read_scanlines(0, 0, 0, 2, 0, 0, 3, TypeDesc::FLOAT, strided.data(),
                                   OIIO::AutoStride, 16 * sizeof(float)));
    for (size_t y = 0; y < 2; ++y)
        for (size_t i = 0; i < 16; ++i)
            EXPECT_EQ(strided[16 * y + i], i < 9 ? kSmallPixels[9 * y + i] : -1.0f)
                << y << " " << i;
    // One channel of each pixel (G), and doubles.
    std::vector<float> green(6, -1);
    ASSERT_TRUE(in->read_scanlines(0, 0, 0, 2, 0, 1, 2, TypeDesc::FLOAT, green.data()));
    for (size_t p = 0; p < 6; ++p) EXPECT_EQ(green[p], kSmallPixels[3 * p + 1]);
    std::vector<double> doubles(18);
    ASSERT_TRUE(in->read_scanlines(0, 0, 0, 2, 0, 0, 3, TypeDesc::DOUBLE, doubles.data()));
    for (size_t i = 0; i < 18; ++i) EXPECT_EQ(doubles[i], double(kSmallPixels[i]));
}

TEST(PluginRead, ConcurrentReadsOfOneInput) {
    const std::string bytes = small_picture();
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = ImageInput::open("in-memory.hdr", nullptr, &proxy);
    ASSERT_TRUE(in);
    std::vector<std::thread> readers;
    std::vector<int> good(8, 0);
    for (size_t t = 0; t < good.size(); ++t)
        readers.emplace_back([&, t] {
            std::vector<float> row(9);
            bool same = true;
            for (int round = 0; round < 50; ++round) {
                const int y = int((t + size_t(round)) % 2);
                same = same && in->read_scanline(y, 0, TypeDesc::FLOAT, row.data()) &&
                       std::equal(row.begin(), row.end(), kSmallPixels.begin() + y * 9);
            }
            good[t] = same;
        });
    for (auto& r : readers) r.join();
    EXPECT_EQ(good, std::vector<int>(8, 1));
}

TEST(PluginRead, DamageIsReportedWithTheFileName) {
    TempDir dir;
    const std::string picture = small_picture();
    const std::string cut = dir.file("cut.hdr");
    write_bytes(cut, picture.substr(0, picture.size() - 5));
    auto in = ImageInput::open(cut);
    ASSERT_TRUE(in) << OIIO::geterror();  // the header is whole
    std::vector<float> pixels(18);
    EXPECT_FALSE(in->read_image(0, 0, 0, 3, TypeDesc::FLOAT, pixels.data()));
    EXPECT_NE(in->geterror().find(cut), std::string::npos);

    // A second picture whose data is cut short is an error; bytes that are no picture are not.
    const std::string frames = dir.file("frames.hdr");
    write_bytes(frames, picture + picture.substr(0, picture.size() - 5));
    auto two = ImageInput::open(frames);
    ASSERT_TRUE(two);
    ASSERT_TRUE(two->seek_subimage(1, 0));
    EXPECT_FALSE(two->read_image(1, 0, 0, 3, TypeDesc::FLOAT, pixels.data()));
    EXPECT_FALSE(two->geterror().empty());

    const std::string trailing = dir.file("trailing.hdr");
    write_bytes(trailing, picture + "padding\n");
    auto one = ImageInput::open(trailing);
    ASSERT_TRUE(one);
    EXPECT_FALSE(one->seek_subimage(1, 0));
    EXPECT_TRUE(one->geterror().empty());
    EXPECT_EQ(read_all(*one), kSmallPixels);
}

TEST(PluginRead, ValidFileLooksAtTheStart) {
    TempDir dir;
    write_bytes(dir.file("small.hdr"), small_picture());
    write_bytes(dir.file("noid.hdr"), small_picture().substr(std::string("#?RADIANCE\n").size()));
    write_bytes(dir.file("text.hdr"), "this is not a picture\n");
    write_bytes(dir.file("octree.hdr"),
                std::string("#?RADIANCE\nFORMAT=Radiance_octree\n\n\x01\x1f"));
    write_bytes(dir.file("exr.hdr"), std::string("\x76\x2f\x31\x01\x02\0\0\0", 8));
    auto in = ImageInput::create("radiance", false);
    ASSERT_TRUE(in);
    EXPECT_TRUE(in->valid_file(dir.file("small.hdr")));
    EXPECT_TRUE(in->valid_file(dir.file("noid.hdr")));
    EXPECT_FALSE(in->valid_file(dir.file("text.hdr")));
    EXPECT_FALSE(in->valid_file(dir.file("octree.hdr")));  // Radiance's, but not a picture
    EXPECT_FALSE(in->valid_file(dir.file("exr.hdr")));
    EXPECT_FALSE(in->valid_file(dir.file("missing.hdr")));
}

TEST(PluginRead, CacheAndTextureSystem) {
    TempDir dir;
    const std::string path = dir.file("small.hdr");
    write_bytes(path, small_picture());
    auto cache = OIIO::ImageCache::create(false);  // a shared_ptr from OIIO 3.0
    std::vector<float> pixels(18);
    ASSERT_TRUE(cache->get_pixels(OIIO::ustring(path), 0, 0, 0, 3, 0, 2, 0, 1, TypeDesc::FLOAT,
                                  pixels.data()))
        << cache->geterror();
    EXPECT_EQ(pixels, kSmallPixels);
    OIIO::ustring format;
    ASSERT_TRUE(cache->get_image_info(OIIO::ustring(path), 0, 0, OIIO::ustring("fileformat"),
                                      OIIO::TypeString, &format));
    EXPECT_EQ(format, "radiance");
    OIIO::ImageCache::destroy(cache);

    // The shared TextureSystem, never destroyed: OIIO 2.4's TextureSystem::destroy frees with a
    // mismatched size (AddressSanitizer: new-delete-type-mismatch inside libOpenImageIO).
    auto texsys = OIIO::TextureSystem::create(true);
    OIIO::TextureOpt opt;
    opt.interpmode = OIIO::TextureOpt::InterpClosest;
    opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
    float result[3] = {0, 0, 0};
    // The centre of pixel (2, 1): s = 2.5 / 3, t = 1.5 / 2.
    ASSERT_TRUE(texsys->texture(OIIO::ustring(path), opt, 2.5f / 3, 0.75f, 0, 0, 0, 0, 3, result))
        << texsys->geterror();
    EXPECT_EQ(result[0], 64.5f);
    EXPECT_EQ(result[1], 128.5f);
    EXPECT_EQ(result[2], 200.5f);
}

// ---- writing ----

std::string write_to_memory(const ImageSpec& spec, TypeDesc type, const void* pixels,
                            std::string* error = nullptr) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    auto out = ImageOutput::create("radiance");
    EXPECT_TRUE(out);
    ImageSpec with_proxy = spec;
    OIIO::Filesystem::IOProxy* p = &proxy;
    with_proxy.attribute("oiio:ioproxy", TypeDesc::PTR, &p);
    if (!out->open("memory.hdr", with_proxy) || !out->write_image(type, pixels) || !out->close()) {
        if (error) *error = out->geterror();
        return std::string();
    }
    return std::string(bytes.begin(), bytes.end());
}

std::string pixel_bytes(const std::string& file) {
    const size_t header_end = file.find("\n\n");
    const size_t data = file.find('\n', header_end + 2) + 1;
    return file.substr(data);
}

std::string bytes(std::initializer_list<int> values) {
    std::string s;
    for (int v : values) s.push_back(static_cast<char>(v));
    return s;
}

TEST(PluginWrite, FloatPixelsToMemory) {
    ImageSpec spec(3, 1, 3, TypeDesc::FLOAT);
    const float pixels[] = {1.0f, 0.5f, 0.25f, 0, 0, 0, 3, 0, 0};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    ASSERT_FALSE(file.empty());
    EXPECT_EQ(file.compare(0, 11, "#?RADIANCE\n"), 0);
    EXPECT_NE(file.find("\nFORMAT=32-bit_rle_rgbe\n\n-Y"), std::string::npos) << file;
    // Without chromaticities no PRIMARIES line is written, as Radiance's converters do.
    EXPECT_EQ(file.find("PRIMARIES"), std::string::npos);
    EXPECT_EQ(pixel_bytes(file), bytes({128, 64, 32, 129, 0, 0, 0, 0, 192, 0, 0, 130}));
}

TEST(PluginWrite, IntegerAndHalfInputsAreConverted) {
    ImageSpec spec(1, 1, 3, TypeDesc::UINT8);
    const unsigned char u8[] = {255, 0, 0};  // 1.0 -> 128 at exponent 129
    EXPECT_EQ(pixel_bytes(write_to_memory(spec, TypeDesc::UINT8, u8)), bytes({128, 0, 0, 129}));
    const uint16_t half_values[] = {0x3800, 0x3400, 0};  // 0.5 and 0.25 in IEEE half
    EXPECT_EQ(pixel_bytes(write_to_memory(spec, TypeDesc::HALF, half_values)),
              bytes({128, 64, 0, 128}));
}

// An image that did not come from a Radiance picture: every header line from its attributes.
TEST(PluginWrite, HeaderFromAttributes) {
    ImageSpec spec(1, 1, 3, TypeDesc::FLOAT);
    spec.attribute("Software", "a renderer 1.0");
    spec.attribute("DateTime", "2026:06:01 14:00:00");
    spec.attribute("utcOffset", 25200.0f);  // UTC = local + 7 h
    spec.attribute("PixelAspectRatio", 0.75f);
    spec.attribute("whiteLuminance", 89.5f);  // 179 / EXPOSURE
    spec.attribute("latitude", 37.5f);
    spec.attribute("longitude", -122.25f);
    spec.attribute("rad:VIEW", "-vtv -vp 1 2 3 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30");
    spec.attribute("rad:FRAME", 7);
    spec.attribute("rad:History", "first command\nsecond command");
    const float pixels[] = {1, 1, 1};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    for (const char* line :
         {"\nfirst command\nsecond command\n", "\nSOFTWARE= a renderer 1.0\n",
          "\nCAPDATE= 2026:06:01 14:00:00\n", "\nGMT= 2026:06:01 21:00:00\n",
          "\nPIXASPECT=1.333333\n", "\nEXPOSURE=2.0000e+00\n", "\nLATLONG= 37.500000 -122.250000\n",
          "\nFRAME=7\n", "\nVIEW= -vtv -vp 1 2 3 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30"})
        EXPECT_NE(file.find(line), std::string::npos) << line << " not in\n" << file;
}

TEST(PluginWrite, ChromaticitiesBecomePrimaries) {
    ImageSpec spec(1, 1, 3, TypeDesc::FLOAT);
    const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), rec709);
    const float pixels[] = {1, 1, 1};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    EXPECT_NE(file.find("PRIMARIES= 0.6400 0.3300 0.3000 0.6000 0.1500 0.0600 0.3127 0.3290\n"),
              std::string::npos)
        << file;
}

TEST(PluginWrite, ChromaticitiesChooseXyz) {
    ImageSpec spec(1, 1, 3, TypeDesc::FLOAT);
    const float xyz[8] = {1, 0, 0, 1, 0, 0, 1.0f / 3, 1.0f / 3};
    spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), xyz);
    const float pixels[] = {1, 1, 1};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    EXPECT_NE(file.find("FORMAT=32-bit_rle_xyze\n"), std::string::npos) << file;
    EXPECT_EQ(file.find("PRIMARIES"), std::string::npos);
}

// The RGBE bytes of 1, 0.5, 0.25 (Radiance's encoding: mantissas 128 64 32, exponent 129), worked
// out by hand from the format's definition.
const std::string kHalfQuarter = bytes({128, 64, 32, 129});

// What the writer prints on stderr while writing `spec` to memory.
std::string warnings_writing(const ImageSpec& spec, const float* pixels, std::string* file) {
    testing::internal::CaptureStderr();
    *file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    return testing::internal::GetCapturedStderr();
}

TEST(PluginWrite, AlphaIsLeftOutWithAWarning) {
    ImageSpec spec(1, 1, 4, TypeDesc::FLOAT);  // R, G, B, A
    ASSERT_EQ(spec.alpha_channel, 3);
    const float pixels[] = {1.0f, 0.5f, 0.25f, 0.125f};
    std::string file;
    const std::string warning = warnings_writing(spec, pixels, &file);
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
    EXPECT_NE(warning.find("memory.hdr: saving only R, G, B; left out A"), std::string::npos)
        << warning;
}

TEST(PluginWrite, ColourChannelsAreFoundByName) {
    // Z, A before the colour channels, as a renderer's AOV order may have them: R, G, B are still
    // the ones stored, and the others are named in the warning.
    ImageSpec spec(1, 1, 5, TypeDesc::FLOAT);
    spec.channelnames = {"Z", "B", "A", "G", "R"};
    spec.alpha_channel = 2;
    const float pixels[] = {7, 0.25f, 0.125f, 0.5f, 1};
    std::string file;
    const std::string warning = warnings_writing(spec, pixels, &file);
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
    EXPECT_NE(warning.find("saving only R, G, B; left out Z, A"), std::string::npos) << warning;

    spec.channelnames = {"A", "X", "Y", "Z", "depth"};
    spec.alpha_channel = 0;
    const float xyz[] = {0.5f, 1, 0.5f, 0.25f, 9};
    const std::string warning_xyz = warnings_writing(spec, xyz, &file);
    EXPECT_NE(file.find("FORMAT=32-bit_rle_xyze\n"), std::string::npos) << file;
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
    EXPECT_NE(warning_xyz.find("saving only X, Y, Z; left out A, depth"), std::string::npos)
        << warning_xyz;
}

TEST(PluginWrite, OtherChannelsGiveTheFirstThree) {
    // Five channels with no colour names and no spectral attribute: the first three, as OIIO's
    // own writer path saves "only R,G,B" of an image with more channels than a format holds.
    ImageSpec spec(1, 1, 5, TypeDesc::FLOAT);
    spec.channelnames = {"c0", "c1", "c2", "c3", "c4"};
    spec.alpha_channel = -1;
    const float pixels[] = {1, 0.5f, 0.25f, 4, 5};
    std::string file;
    const std::string warning = warnings_writing(spec, pixels, &file);
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
    EXPECT_NE(warning.find("saving only c0, c1, c2; left out c3, c4"), std::string::npos)
        << warning;
}

TEST(PluginWrite, ThreeChannelsWriteWithoutAWord) {
    // Colours named, so that only the channels could draw a warning.
    ImageSpec spec(1, 1, 3, TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "lin_rec709");
    const float pixels[] = {1, 0.5f, 0.25f};
    std::string file;
    EXPECT_EQ(warnings_writing(spec, pixels, &file), "");
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
}

TEST(PluginWrite, UnknownColoursAreWrittenWithoutPrimariesAndAWarning) {
    // No chromaticities, no oiio:ColorSpace, not from OpenEXR: nothing says what R, G, B are.
    ImageSpec spec(1, 1, 3, TypeDesc::FLOAT);
    const float pixels[] = {1, 0.5f, 0.25f};
    std::string file;
    const std::string warning = warnings_writing(spec, pixels, &file);
    EXPECT_EQ(pixel_bytes(file), kHalfQuarter);
    EXPECT_EQ(file.find("PRIMARIES="), std::string::npos) << file;
    EXPECT_NE(warning.find("memory.hdr: the image's colours are unknown"), std::string::npos)
        << warning;
    EXPECT_NE(warning.find("oiio:ColorSpace"), std::string::npos) << warning;

    // A colour space name the catalogue does not know is named in the warning.
    spec.attribute("oiio:ColorSpace", "no such space");
    const std::string named = warnings_writing(spec, pixels, &file);
    EXPECT_NE(named.find("\"no such space\""), std::string::npos) << named;
}

TEST(PluginWrite, FewerThanThreeChannelsAreRefused) {
    for (int channels : {1, 2}) {
        ImageSpec spec(1, 1, channels, TypeDesc::FLOAT);
        spec.channelnames.assign(size_t(channels), "c");
        spec.alpha_channel = -1;
        const std::vector<float> pixels(size_t(channels), 1.0f);
        std::string error;
        EXPECT_TRUE(write_to_memory(spec, TypeDesc::FLOAT, pixels.data(), &error).empty());
        EXPECT_NE(error.find("memory.hdr has " + std::to_string(channels) + " channel"),
                  std::string::npos)
            << error;
        EXPECT_NE(error.find("needs three colour channels"), std::string::npos) << error;
        EXPECT_NE(error.find("--ch"), std::string::npos) << error;
        EXPECT_NE(error.find("--subimage"), std::string::npos) << error;
    }
}

TEST(PluginWrite, APartThatCannotBeWrittenIsNamedBeforeAnythingIsWritten) {
    // A multipart EXR of a beauty part and a depth part, as oiiotool hands it to a writer.
    ImageSpec beauty(1, 1, 3, TypeDesc::FLOAT), depth(1, 1, 1, TypeDesc::FLOAT);
    beauty.attribute("oiio:subimagename", "beauty");
    depth.channelnames = {"Z"};
    depth.attribute("oiio:subimagename", "depth");
    const ImageSpec specs[] = {beauty, depth};
    std::vector<unsigned char> bytes_written;
    OIIO::Filesystem::IOVecOutput proxy(bytes_written);
    auto out = ImageOutput::create("radiance");
    ASSERT_TRUE(out);
    out->set_ioproxy(&proxy);
    EXPECT_FALSE(out->open("parts.hdr", 2, specs));
    const std::string error = out->geterror();
    EXPECT_NE(error.find("parts.hdr, subimage 1 (part \"depth\") has 1 channel (Z)"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("--subimage"), std::string::npos) << error;
    EXPECT_TRUE(bytes_written.empty());
}

TEST(PluginWrite, SpectralWhenTheSpecSaysSo) {
    ImageSpec spec(1, 1, 5, TypeDesc::FLOAT);
    spec.channelnames.assign(5, "band");
    spec.alpha_channel = -1;
    const float splits[4] = {700, 600, 500, 400};
    spec.attribute("rad:WavelengthSplits", TypeDesc(TypeDesc::FLOAT, 4), splits);
    const float pixels[] = {1, 0.5f, 0.25f, 0, 1};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    EXPECT_NE(file.find("NCOMP=5\n"), std::string::npos) << file;
    EXPECT_NE(file.find("WAVELENGTH_SPLITS= 700 600 500 400\n"), std::string::npos) << file;
    EXPECT_NE(file.find("FORMAT=Radiance_spectra\n"), std::string::npos) << file;
    EXPECT_EQ(pixel_bytes(file), bytes({128, 64, 32, 0, 128, 129}));
}

TEST(PluginWrite, OrientationSetsTheResolutionLine) {
    // EXIF 6: stored row 0 is the true image's right-hand column, stored column 0 its top. So
    // the scanlines are columns taken right to left (-X major) and run top to bottom (-Y); the
    // true image is 2 wide and 3 high: "-X 2 -Y 3".
    ImageSpec spec(3, 2, 3, TypeDesc::FLOAT);
    spec.attribute("Orientation", 6);
    const std::vector<float> pixels(18, 1.0f);
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels.data());
    const size_t res = file.find("\n\n") + 2;
    char a[3], b[3];
    int n1 = 0, n2 = 0;
    ASSERT_EQ(std::sscanf(file.c_str() + res, "%2s %d %2s %d", a, &n1, b, &n2), 4);
    EXPECT_EQ(std::string(a) + " " + std::to_string(n1) + " " + b + " " + std::to_string(n2),
              "-X 2 -Y 3");

    OIIO::Filesystem::IOMemReader proxy(file.data(), file.size());
    auto in = ImageInput::open("in-memory.hdr", nullptr, &proxy);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_int_attribute("Orientation"), 6);
    EXPECT_EQ(in->spec().width, 3);
    EXPECT_EQ(in->spec().height, 2);
}

TEST(PluginWrite, TilesAreBufferedAndWrittenAtClose) {
    TempDir dir;
    ImageSpec spec(3, 2, 3, TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = 16;
    auto out = ImageOutput::create("radiance");
    ASSERT_TRUE(out->open(dir.file("tiled.hdr"), spec));
    std::vector<float> tile(16 * 16 * 3, 0.0f);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 3; ++c)
                tile[size_t((y * 16 + x) * 3 + c)] = kSmallPixels[size_t((y * 3 + x) * 3 + c)];
    ASSERT_TRUE(out->write_tile(0, 0, 0, TypeDesc::FLOAT, tile.data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
    auto in = ImageInput::open(dir.file("tiled.hdr"));
    ASSERT_TRUE(in);
    EXPECT_EQ(read_all(*in), kSmallPixels);  // they were Radiance values, so they re-encode exactly
}

TEST(PluginWrite, SubimagesAreConcatenatedFrames) {
    TempDir dir;
    const std::string path = dir.file("frames.hdr");
    ImageSpec spec(3, 2, 3, TypeDesc::FLOAT);
    auto out = ImageOutput::create("radiance");
    ASSERT_TRUE(out->supports("multiimage"));
    std::vector<float> second(kSmallPixels);
    for (float& v : second) v *= 2;
    spec.attribute("rad:FRAME", 1);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(TypeDesc::FLOAT, kSmallPixels.data()));
    spec.attribute("rad:FRAME", 2);
    ASSERT_TRUE(out->open(path, spec, ImageOutput::AppendSubimage)) << out->geterror();
    ASSERT_TRUE(out->write_image(TypeDesc::FLOAT, second.data()));
    ASSERT_TRUE(out->close()) << out->geterror();

    const std::string file = read_bytes(path);
    EXPECT_EQ(file.find("#?RADIANCE"), 0u) << file.substr(0, 200);
    EXPECT_NE(file.find("FRAME=2"), std::string::npos) << file.substr(0, 300);
    EXPECT_NE(file.find("#?RADIANCE", 1), std::string::npos);

    auto in = ImageInput::open(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_int_attribute("rad:FRAME"), 1);
    EXPECT_EQ(read_all(*in), kSmallPixels);
    ASSERT_TRUE(in->seek_subimage(1, 0)) << in->geterror();
    EXPECT_EQ(in->spec().get_int_attribute("rad:FRAME"), 2);
    std::vector<float> pixels(18);
    ASSERT_TRUE(in->read_image(1, 0, 0, 3, TypeDesc::FLOAT, pixels.data()));
    EXPECT_EQ(pixels, second);
    EXPECT_FALSE(in->seek_subimage(2, 0));
    ASSERT_TRUE(in->seek_subimage(0, 0));
    EXPECT_EQ(read_all(*in), kSmallPixels);
}

TEST(PluginWrite, ErrorsAreReported) {
    ImageSpec spec(3, 2, 3, TypeDesc::FLOAT);
    auto out = ImageOutput::create("radiance");
    EXPECT_FALSE(out->open("/nonexistent-directory/x.hdr", spec));
    EXPECT_NE(out->geterror().find("/nonexistent-directory/x.hdr"), std::string::npos);

    // /dev/full takes the open and refuses every byte: the failure must surface by close().
    if (access("/dev/full", W_OK) == 0) {
        auto full = ImageOutput::create("radiance");
        bool ok = full->open("/dev/full", spec);
        if (ok) ok = full->write_image(TypeDesc::FLOAT, kSmallPixels.data());
        if (ok) ok = full->close();
        EXPECT_FALSE(ok);
        EXPECT_FALSE(full->geterror().empty());
    }

    // Scanlines out of order.
    TempDir dir;
    auto order = ImageOutput::create("radiance");
    ASSERT_TRUE(order->open(dir.file("order.hdr"), spec));
    EXPECT_FALSE(order->write_scanline(1, 0, TypeDesc::FLOAT, kSmallPixels.data() + 9));
    EXPECT_NE(order->geterror().find("out of order"), std::string::npos);
    // An incomplete picture is not a picture.
    EXPECT_FALSE(order->close());
}

// Reading `path` whole through the plugin on 1, 2 and all of OIIO's threads gives the same values.
void expect_same_at_every_thread_count(const std::string& path) {
    std::vector<float> reference;
    for (int threads : {1, 2, 0}) {
        auto in = ImageInput::create(path);
        ASSERT_TRUE(in);
        in->threads(threads);
        ImageSpec s;
        ASSERT_TRUE(in->open(path, s)) << in->geterror();
        const std::vector<float> got = read_all(*in);
        if (reference.empty()) reference = got;
        else EXPECT_TRUE(got == reference) << path << ", threads " << threads;
    }
}

TEST(PluginRead, ThreadCountDoesNotChangeThePixels) {
    TempDir dir;
    const std::string path = dir.file("big.hdr");
    ImageSpec spec(97, 61, 3, TypeDesc::FLOAT);
    std::vector<float> pixels(97 * 61 * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = float((i * 7919) % 1000) / 37.0f;
    auto out = ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec) && out->write_image(TypeDesc::FLOAT, pixels.data()) &&
                out->close());
    expect_same_at_every_thread_count(path);
}

// Depth and normal maps large enough for the reads to use two threads (2^18 pixels each).
TEST(PluginRead, ThreadCountDoesNotChangeTheLayers) {
    TempDir dir;
    const int width = 1024, height = 600;
    std::string codes(size_t(width) * height * 4, '\0');
    uint32_t state = 5;
    for (char& c : codes) {
        state = state * 1664525u + 1013904223u;
        c = static_cast<char>(state >> 24);
    }
    const std::string size =
        "\n-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
    const std::string depth = dir.file("big.dpt"), normals = dir.file("big.nrm");
    write_bytes(depth, "#?RADIANCE\nREFDEPTH=2\nFORMAT=16-bit_encoded_depth\n" + size +
                           codes.substr(0, codes.size() / 2));
    write_bytes(normals, "#?RADIANCE\nFORMAT=32-bit_encoded_normal\n" + size + codes);
    for (const std::string& path : {depth, normals}) expect_same_at_every_thread_count(path);
}

}  // namespace

// ---- OpenEXR's spectral layout ----

// Channels of the layout, in no particular order and spelt three ways, with an EV of 1: the bands
// are stored longest first, times the range width (400 nm) and the EXPOSURE product 2^EV.
TEST(PluginWrite, SpectralLayoutChannelsInAnyOrder) {
    ImageSpec spec(1, 1, 5, TypeDesc::FLOAT);
    spec.channelnames = {"S0.430,000000nm", "R", "S0.730,0nm", "S0.530nm", "S0.6,3e2nm"};
    spec.alpha_channel = -1;
    spec.attribute("EV", 1.0f);
    const float pixels[] = {0.0125f, 7, 0.125f, 0.0625f, 0.125f};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    EXPECT_NE(file.find("NCOMP=4\n"), std::string::npos) << file;
    // Centres 730..430 step 100 give Radiance's default range, which needs no line.
    EXPECT_EQ(file.find("WAVELENGTH_SPLITS"), std::string::npos) << file;
    EXPECT_NE(file.find("EXPOSURE=2.0000e+00\n"), std::string::npos) << file;
    // 100, 100, 50, 10 with one exponent: mantissas 200, 200, 100, 20, exponent 128 + 7.
    EXPECT_EQ(pixel_bytes(file), bytes({200, 200, 100, 20, 135}));

    // Read back: named by the centres, in W/(m2 sr nm): (m + 0.5) * 2^(E - 136) / 2 / 400.
    OIIO::Filesystem::IOMemReader proxy(file.data(), file.size());
    auto in = ImageInput::open("in-memory.hsr", nullptr, &proxy);
    ASSERT_TRUE(in) << OIIO::geterror();
    const ImageSpec& read = in->spec();
    EXPECT_EQ(read.channelnames, (std::vector<std::string>{"S0.730,000000nm", "S0.630,000000nm",
                                                           "S0.530,000000nm", "S0.430,000000nm"}));
    EXPECT_EQ(read.get_string_attribute("spectralLayoutVersion"), "1.0");
    EXPECT_EQ(read.get_string_attribute("emissiveUnits"), "W.m^-2.sr^-1");
    EXPECT_EQ(read.get_float_attribute("EV"), 1.0f);
    const std::vector<float> values = read_all(*in);
    const double expected[] = {100.25, 100.25, 50.25, 10.25};
    ASSERT_EQ(values.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(values[i], float(expected[i] / 2 / 400)) << i;
}

TEST(PluginWrite, SpectralLayoutFromOtherUnits) {
    // 500, 550, 600 and 650 nm as micrometres, metres with an exponent, and terahertz.
    ImageSpec spec(1, 1, 4, TypeDesc::FLOAT);
    spec.channelnames = {"S0.0,5um", "S0.5,5e-7m", "S0.499,654097THz", "S0.0,65um"};
    spec.alpha_channel = -1;
    const float pixels[] = {0.01f, 0.01f, 0.01f, 0.01f};
    const std::string file = write_to_memory(spec, TypeDesc::FLOAT, pixels);
    // Centres 650..500 step 50: the range 675..475, thirds for the middle splits (it does not
    // reach 469 nm).
    EXPECT_NE(file.find("WAVELENGTH_SPLITS= 675 608.333 541.667 475\n"), std::string::npos) << file;
    // 0.01 * 200 nm = 2: mantissa 128, exponent 128 + 2.
    EXPECT_EQ(pixel_bytes(file), bytes({128, 128, 128, 128, 130}));
}

TEST(PluginWrite, SpectralLayoutRefusals) {
    struct Case {
        std::vector<std::string> names;
        const char* message;
    } cases[] = {
        {{"S0.400nm", "S0.450nm", "S0.520nm", "S0.600nm"}, "600, 520, 450, 400 nm are not equally"},
        {{"S0.400nm", "S0.450nm", "S0.500nm", "S0.550nm", "S1.400nm"}, "channel S1.400nm"},
        {{"S0.400nm", "S0.450nm", "S0.500nm", "T.550nm"}, "channel T.550nm"},
        {{"S0.400nm", "S0.450nm", "S0.500nm"}, "4 to 24 bands"},
        {{"S0.400nm", "S0.450nm", "S0.500nm", "S0.550nm", "Z"}, "other channels (Z)"},
        {{"S0.400nm", "S0.450nm", "S0.500nm", "S550nm"}, "mix the layout's names"},
    };
    for (const Case& c : cases) {
        ImageSpec spec(1, 1, int(c.names.size()), TypeDesc::FLOAT);
        spec.channelnames = c.names;
        spec.alpha_channel = -1;
        const std::vector<float> pixels(c.names.size(), 1.0f);
        std::string error;
        EXPECT_TRUE(write_to_memory(spec, TypeDesc::FLOAT, pixels.data(), &error).empty());
        EXPECT_NE(error.find(c.message), std::string::npos) << error;
        EXPECT_NE(error.find("memory.hdr"), std::string::npos) << error;
    }
}
