// SPDX-License-Identifier: Apache-2.0
// Raw z-buffers: the size comes from the companion picture, the bytes are the floats.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "layer_test_util.hpp"
#include "radiance/zbuffer.hpp"

namespace radiance {
namespace {

using test::source_of;
using test::text_of;

std::string floats(const std::vector<float>& v) {
    return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

struct TempDir {
    std::string path;
    TempDir() {
        char name[] = "/tmp/zbuffer-test-XXXXXX";
        path = mkdtemp(name);
    }
    ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
    std::string write(const std::string& file, const std::string& bytes) const {
        std::ofstream(path + "/" + file, std::ios::binary) << bytes;
        return path + "/" + file;
    }
};

TEST(ZBufferReader, ExactSizeAndTheFloatsAsTheyAre) {
    const std::vector<float> depth{1.5f, 2, 1e10f, 0, 3, 4};
    std::unique_ptr<ZBufferReader> r;
    ASSERT_TRUE(ZBufferReader::open(source_of(floats(depth)),
                                    Resolution{kStandardOrientation, 3, 2}, {}, &r)
                    .ok());
    std::vector<float> got(6);
    ASSERT_TRUE(r->read_depths(0, 2, got.data()).ok());
    EXPECT_EQ(got, depth);
    ASSERT_TRUE(r->read_depths(1, 2, got.data()).ok());
    EXPECT_EQ(got[0], 0.0f);
    for (const Resolution& wrong :
         {Resolution{kStandardOrientation, 3, 3}, Resolution{kStandardOrientation, 5, 1}}) {
        Status s = ZBufferReader::open(source_of(floats(depth), "z.zbf"), wrong, {}, &r);
        EXPECT_EQ(s.error().kind, ErrorKind::BadResolution) << s.describe();
        EXPECT_EQ(s.error().source, "z.zbf");
    }
}

TEST(ZBufferReader, SizedByThePictureOfTheSameName) {
    TempDir dir;
    // Only the picture's header and resolution line are read.
    dir.write("view.hdr",
              "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+X 2 -Y 3\n" + std::string(24, '\0'));
    const std::string zbf = dir.write("view.zbf", floats({1, 2, 3, 4, 5, 6}));
    std::string picture;
    ASSERT_TRUE(find_zbuffer_picture(zbf, &picture).ok());
    EXPECT_EQ(picture, dir.path + "/view.hdr");
    std::unique_ptr<ZBufferReader> r;
    ASSERT_TRUE(ZBufferReader::open_file(zbf, {}, &r).ok());
    // The picture's orientation comes with its size: two scanlines of three, X-major.
    EXPECT_EQ(r->resolution(), (Resolution{kYDecreasing, 2, 3}));
    EXPECT_EQ(r->scanline_count(), 2);
    const std::string alone = dir.write("alone.zbf", floats({1}));
    Status s = ZBufferReader::open_file(alone, {}, &r);
    EXPECT_EQ(s.error().kind, ErrorKind::Unsupported);
    EXPECT_NE(s.describe().find("alone.hdr"), std::string::npos) << s.describe();
}

TEST(ZBufferWriter, WritesTheFloatsOnly) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "z.zbf");
    std::unique_ptr<ZBufferWriter> w;
    ASSERT_TRUE(ZBufferWriter::open(sink.get(), Resolution{kStandardOrientation, 2, 2}, &w).ok());
    const std::vector<float> depth{1, 2, 3, 4};
    ASSERT_TRUE(w->write_depths(1, depth.data()).ok());
    EXPECT_FALSE(w->finish().ok());
    ASSERT_TRUE(w->write_depths(1, depth.data() + 2).ok());
    ASSERT_TRUE(w->finish().ok());
    EXPECT_EQ(text_of(bytes), floats(depth));
}

}  // namespace
}  // namespace radiance
