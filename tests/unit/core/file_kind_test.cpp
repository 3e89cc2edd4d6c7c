// SPDX-License-Identifier: Apache-2.0
// What a file holds: Radiance's kinds by FORMAT and by what follows a header, other formats by the
// signatures their own specifications give, and the shared corpus's files of every kind (Radiance
// 6.0a's pictures, octrees, layers and matrices; OpenEXR's test images; the Analyze header and
// Softimage PIC other projects keep under Radiance's extensions).
#include <gtest/gtest.h>

#include <dirent.h>

#include <string>
#include <vector>

#include "radiance/file_kind.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

FileIdentity identified(const std::string& bytes, int64_t offset = 0) {
    auto source = memory_source(bytes.data(), bytes.size(), "test");
    FileIdentity identity;
    const Status s = identify(*source, &identity, offset);
    EXPECT_TRUE(s.ok()) << s.describe();
    return identity;
}

FileKind kind_of(const std::string& bytes) { return identified(bytes).kind; }

const std::string kPictureHead = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 3\n";
// 283 + 4: the magic of an octree with 4-byte object indices, big-endian.
const std::string kOctreeMagic = std::string("\x01\x1f", 2);

TEST(FileKind, PicturesByFormat) {
    for (const char* format : {"32-bit_rle_rgbe", "32-bit_rle_xyze", "Radiance_spectra"}) {
        const std::string bytes =
            std::string("#?RADIANCE\nNCOMP=6\nFORMAT=") + format + "\n\n+X 4 +Y 1\n";
        const FileIdentity id = identified(bytes);
        EXPECT_EQ(id.kind, FileKind::Picture) << format;
        EXPECT_EQ(id.format, format);
        EXPECT_TRUE(id.is_radiance());
        EXPECT_EQ(id.description(), "a Radiance picture");
    }
}

TEST(FileKind, FormatValuesArePaddedAsRadianceWritesThem) {
    // Radiance since 2022 pads FORMAT with spaces to align the data after the header.
    const FileIdentity id = identified("#?RADIANCE\nFORMAT=Radiance_octree   \n\n" + kOctreeMagic);
    EXPECT_EQ(id.kind, FileKind::Octree);
    EXPECT_EQ(id.format, "Radiance_octree");
}

TEST(FileKind, AHeaderWithoutFormatIsToldByWhatFollows) {
    EXPECT_EQ(kind_of("#?RADIANCE\noconv x.rad\n\n" + kOctreeMagic), FileKind::Octree);
    EXPECT_EQ(kind_of("#?RADIANCE\nrpict -vf v\n\n-Y 10 +X 20\n"), FileKind::Picture);
    // Radiance assumes a picture, so a damaged one still is one.
    EXPECT_EQ(kind_of("#?RADIANCE\nrpict -vf v\n\ngarbage"), FileKind::Picture);
    // Object sizes are 1..8: 283 + 9 is no octree.
    EXPECT_EQ(kind_of("#?RADIANCE\n\n" + std::string("\x01\x24", 2)), FileKind::Picture);
}

TEST(FileKind, LayersAndMatricesByFormat) {
    const struct {
        const char* format;
        FileKind kind;
        const char* description;
    } cases[] = {
        {"16-bit_encoded_depth", FileKind::DepthMap, "a Radiance depth map"},
        {"32-bit_encoded_normal", FileKind::NormalMap, "a Radiance normal map"},
        {"8-bit_indexed_name", FileKind::IdentifierMap, "a Radiance identifier map"},
        {"16-bit_indexed_name", FileKind::IdentifierMap, "a Radiance identifier map"},
        {"24-bit_indexed_name", FileKind::IdentifierMap, "a Radiance identifier map"},
        {"ascii", FileKind::Matrix, "a Radiance matrix"},
        {"float", FileKind::Matrix, "a Radiance matrix"},
        {"double", FileKind::Matrix, "a Radiance matrix"},
    };
    for (const auto& c : cases) {
        const FileIdentity id =
            identified(std::string("#?RADIANCE\nFORMAT=") + c.format + "  \n\n-Y 1 +X 1\n");
        EXPECT_EQ(id.kind, c.kind) << c.format;
        EXPECT_EQ(id.format, c.format);
        EXPECT_TRUE(id.is_radiance());
        EXPECT_EQ(id.description(), c.description);
        EXPECT_EQ(kind_of_format(c.format), c.kind);
    }
}

TEST(FileKind, AHeaderGivingASizeAndNoFormatIsATextMatrix) {
    // As rmtxop reads it: no FORMAT means ascii.
    EXPECT_EQ(kind_of("#?RADIANCE\nNROWS=2\nNCOLS=1\nNCOMP=1\n\n1 2\n"), FileKind::Matrix);
    // Only one of the two is no size.
    EXPECT_EQ(kind_of("#?RADIANCE\nNROWS=2\n\n1 2\n"), FileKind::Picture);
}

TEST(FileKind, OtherRadianceFormatsKeepTheirName) {
    const FileIdentity id = identified("#?RADIANCE\nFORMAT=64-bit_future\n\n-Y 1 +X 1\n");
    EXPECT_EQ(id.kind, FileKind::RadianceOther);
    EXPECT_EQ(id.format, "64-bit_future");
    EXPECT_TRUE(id.is_radiance());
    EXPECT_EQ(id.description(), "a Radiance file with FORMAT=64-bit_future");
}

TEST(FileKind, AHeaderWithNoEndIsToldByItsLines) {
    EXPECT_EQ(kind_of("#?RADIANCE\nFORMAT=Radiance_octree\n"), FileKind::Octree);
    EXPECT_EQ(kind_of("#?RADIANCE\nrpict -x 2\nFORMAT=32-bit_rle_xyze"), FileKind::Picture);
    EXPECT_EQ(kind_of("#?RADIANCE\nFORMAT=ascii\nNROWS=2"), FileKind::Matrix);
    EXPECT_EQ(kind_of("#?"), FileKind::Picture);
}

TEST(FileKind, WithoutTheMarkTheHeaderAndDataMustBeThere) {
    EXPECT_EQ(kind_of("EXPOSURE=2\n\n-Y 2 +X 3\n"), FileKind::Picture);
    EXPECT_EQ(kind_of("Xim format conversion by:\nFORMAT=32-bit_rle_rgbe\r\n\r\n+X 3 -Y 2\r\n"),
              FileKind::Picture);
    EXPECT_EQ(kind_of("oconv\nFORMAT=Radiance_octree\n\n" + kOctreeMagic), FileKind::Octree);
    // A known FORMAT without its data, or data of another kind, is not enough without "#?".
    EXPECT_EQ(kind_of("FORMAT=Radiance_octree\n\n-Y 2 +X 3\n"), FileKind::Text);
    EXPECT_EQ(kind_of("FORMAT=16-bit_encoded_depth\n\nno resolution\n"), FileKind::Text);
    EXPECT_EQ(kind_of("FORMAT=16-bit_encoded_depth\n\n-Y 2 +X 3\n"), FileKind::DepthMap);
    EXPECT_EQ(kind_of("EXPOSURE=2\n\nno resolution here\n"), FileKind::Text);
    // The header must end within the bytes identification reads.
    const std::string long_header(kIdentifyBytes, 'x');
    EXPECT_EQ(kind_of(long_header + "\n\n-Y 2 +X 3\n"), FileKind::Text);
}

TEST(FileKind, OtherFormatsBySignature) {
    struct Case {
        std::string bytes;
        FileKind kind;
        const char* description;
    };
    const Case cases[] = {
        {std::string("\x76\x2f\x31\x01\x02\0\0\0channels", 16), FileKind::OpenExr,
         "an OpenEXR image"},
        {std::string("II*\0\x08\0\0\0", 8), FileKind::Tiff, "a TIFF image"},
        {std::string("MM\0*\0\0\0\x08", 8), FileKind::Tiff, "a TIFF image"},
        {std::string("II+\0\x08\0\0\0", 8), FileKind::Tiff, "a TIFF image"},
        {std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16), FileKind::Png, "a PNG image"},
        {std::string("\xff\xd8\xff\xe0\0\x10JFIF", 10), FileKind::Jpeg, "a JPEG image"},
        {"GIF89a\x01\0\x01\0", FileKind::Gif, "a GIF image"},
        {std::string("\x53\x80\xf6\x34\x3f\x80\0\0", 8), FileKind::SoftimagePic,
         "a Softimage PIC image"},
        {std::string("\0\0\x01\x5c"
                     "dsr\0",
                     8),
         FileKind::AnalyzeHeader, "an Analyze 7.5 or NIfTI medical image header"},
        {std::string("\x5c\x01\0\0\0\0\0\0", 8), FileKind::AnalyzeHeader,
         "an Analyze 7.5 or NIfTI medical image header"},
        {"ENVI\ndescription = {x}\nsamples = 4\n", FileKind::EnviHeader,
         "an ENVI remote-sensing header"},
        {"version https://git-lfs.github.com/spec/v1\noid sha256:4d7a\nsize 12345\n",
         FileKind::GitLfsPointer, "a Git LFS pointer, not the file it stands for"},
        {"just some words\nand more\n", FileKind::Text, "a text file"},
        {std::string("\0\x01\x02\x03", 4), FileKind::Unknown,
         "a binary file of no kind listed here"},
        {"", FileKind::Empty, "an empty file"},
    };
    for (const Case& c : cases) {
        const FileIdentity id = identified(c.bytes);
        EXPECT_EQ(id.kind, c.kind) << c.description;
        EXPECT_EQ(id.description(), c.description);
        EXPECT_FALSE(id.is_radiance()) << c.description;
        EXPECT_TRUE(id.format.empty());
    }
}

TEST(FileKind, IdentifiesAtAnOffset) {
    const std::string two = kPictureHead + "data" + "#?RADIANCE\nFORMAT=Radiance_octree\n\n";
    EXPECT_EQ(identified(two, static_cast<int64_t>(kPictureHead.size() + 4)).kind,
              FileKind::Octree);
    EXPECT_EQ(identified(two, static_cast<int64_t>(two.size())).kind, FileKind::Empty);
}

TEST(FileKind, KindOfFormat) {
    EXPECT_EQ(kind_of_format(kRgbeFormat), FileKind::Picture);
    EXPECT_EQ(kind_of_format(kSpectralFormatDevelopment), FileKind::Picture);
    EXPECT_EQ(kind_of_format(kOctreeFormat), FileKind::Octree);
    EXPECT_FALSE(kind_of_format("32-bit_future").has_value());
    EXPECT_FALSE(kind_of_format("").has_value());
}

TEST(FileKind, ExplainFailureNamesWhatTheBytesAre) {
    const std::string exr("\x76\x2f\x31\x01\x02\0\0\0", 8);
    auto source = memory_source(exr.data(), exr.size(), "photo.hdr");
    const Status original = Status::failure(ErrorKind::BadResolution, "resolution line too long")
                                .at_offset(7)
                                .in_source("photo.hdr");
    const Status s = explain_failure(FileKind::Picture, *source, 0, original);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::BadFormat);
    EXPECT_EQ(s.error().offset, 0);
    EXPECT_EQ(s.describe(),
              "photo.hdr: byte 0: not a Radiance picture (it looks like an OpenEXR image)");
}

TEST(FileKind, ExplainFailureKeepsTheReadersErrorOtherwise) {
    const Status original =
        Status::failure(ErrorKind::Truncated, "scanline cut short").at_offset(60).in_source("t");
    for (const std::string& bytes :
         {kPictureHead + "\x02\x02", std::string("some text\n"), std::string(), kOctreeMagic}) {
        auto source = memory_source(bytes.data(), bytes.size(), "t");
        const Status s = explain_failure(FileKind::Picture, *source, 0, original);
        EXPECT_EQ(s.describe(), original.describe());
    }
    EXPECT_TRUE(explain_failure(FileKind::Picture, *memory_source("", 0, "t"), 0, Status()).ok());
}

TEST(FileKind, EveryKindHasADescriptionWithItsArticle) {
    for (FileKind kind :
         {FileKind::Unknown, FileKind::Empty, FileKind::Text, FileKind::Picture, FileKind::Octree,
          FileKind::DepthMap, FileKind::NormalMap, FileKind::IdentifierMap, FileKind::Matrix,
          FileKind::RadianceOther, FileKind::OpenExr, FileKind::Tiff, FileKind::Png, FileKind::Jpeg,
          FileKind::Gif, FileKind::SoftimagePic, FileKind::AnalyzeHeader, FileKind::EnviHeader,
          FileKind::GitLfsPointer}) {
        const std::string d = describe_kind(kind);
        EXPECT_TRUE(d.compare(0, 2, "a ") == 0 || d.compare(0, 3, "an ") == 0) << d;
    }
}

// ---- the shared corpus ----

std::vector<std::string> files_in(const std::string& relative, const std::string& suffix) {
    std::vector<std::string> found;
    if (DIR* dir = opendir(test::shared_path(relative).c_str())) {
        while (const dirent* entry = readdir(dir)) {
            const std::string name = entry->d_name;
            if (name.size() > suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                found.push_back(relative + "/" + name);
        }
        closedir(dir);
    }
    return found;
}

FileIdentity identified_file(const std::string& relative) {
    std::unique_ptr<ByteSource> source;
    FileIdentity identity;
    const Status opened = open_file_source(test::shared_path(relative), &source);
    EXPECT_TRUE(opened.ok()) << opened.describe();
    if (opened.ok()) {
        EXPECT_TRUE(identify(*source, &identity).ok()) << relative;
    }
    return identity;
}

void expect_all(const std::vector<std::string>& files, FileKind kind, size_t at_least) {
    EXPECT_GE(files.size(), at_least);
    for (const std::string& f : files) EXPECT_EQ(identified_file(f).kind, kind) << f;
}

TEST(FileKindCorpus, RadiancePicturesOfEveryWriter) {
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists("corpus/real-world"),
                               test::shared_path("corpus/real-world"));
    std::vector<std::string> pictures;
    for (const char* folder : {"corpus/real", "corpus/real-world", "corpus/radiance-tools",
                               "corpus/radiance-tools/edge", "corpus/radiance-aov/pictures"})
        for (const char* suffix : {".hdr", ".pic", ".hsr"})
            for (const std::string& f : files_in(folder, suffix))
                if (f.find("vips_analyze") == std::string::npos &&
                    f.find("softimage") == std::string::npos &&
                    f.find("oiio_crash-res") == std::string::npos)
                    pictures.push_back(f);
    expect_all(pictures, FileKind::Picture, 60);
    // Not a picture at all, though named like one: its first byte is a newline, which Radiance's
    // own reader refuses.
    EXPECT_EQ(identified_file("corpus/real-world/oiio_crash-res.hdr").kind, FileKind::Text);
}

TEST(FileKindCorpus, OctreesWhateverTheirDamage) {
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists("corpus/radiance-tools"),
                               test::shared_path("corpus/radiance-tools"));
    std::vector<std::string> octrees = files_in("corpus/radiance-tools", ".oct");
    for (const char* name : {"trunc", "badmagic", "badmagic2", "damaged"})
        octrees.push_back(std::string("corpus/radiance-tools/edge/") + name + ".oct");
    expect_all(octrees, FileKind::Octree, 12);
    // notoct.oct is a picture header under an octree's name.
    EXPECT_EQ(identified_file("corpus/radiance-tools/edge/notoct.oct").kind, FileKind::Picture);
}

TEST(FileKindCorpus, LayersAndMatricesByTheirFormat) {
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists("corpus/radiance-aov"),
                               test::shared_path("corpus/radiance-aov"));
    const struct {
        const char* file;
        FileKind kind;
        const char* format;
    } expected[] = {
        {"corpus/radiance-aov/layers/d_effective.dpt", FileKind::DepthMap, "16-bit_encoded_depth"},
        {"corpus/radiance-aov/layers/perturbed.nrm", FileKind::NormalMap, "32-bit_encoded_normal"},
        {"corpus/radiance-aov/layers/material.idx", FileKind::IdentifierMap, "16-bit_indexed_name"},
        {"corpus/radiance-aov/matrices/m.float.mtx", FileKind::Matrix, "float"},
        {"corpus/radiance-aov/matrices/m.ascii.mtx", FileKind::Matrix, "ascii"},
        {"corpus/radiance-aov/matrices/m.double.mtx", FileKind::Matrix, "double"},
    };
    for (const auto& e : expected) {
        const FileIdentity id = identified_file(e.file);
        EXPECT_EQ(id.kind, e.kind) << e.file;
        EXPECT_EQ(id.format, e.format) << e.file;
    }
    // A matrix in RGBE is a picture with a resolution line.
    EXPECT_EQ(identified_file("corpus/radiance-aov/matrices/m.rgbe.mtx").kind, FileKind::Picture);
    // Z-buffers are raw floats with no header at all.
    EXPECT_FALSE(identified_file("corpus/radiance-aov/pictures/rpict.zbf").is_radiance());
}

TEST(FileKindCorpus, OtherProjectsFilesUnderRadiancesNames) {
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists("corpus/real-world"),
                               test::shared_path("corpus/real-world"));
    EXPECT_EQ(identified_file("corpus/real-world/vips_analyze_t00740_tr1_segm.hdr").kind,
              FileKind::AnalyzeHeader);
    EXPECT_EQ(identified_file("corpus/real-world/oiio_softimage_bomb-40000.pic").kind,
              FileKind::SoftimagePic);
}

TEST(FileKindCorpus, OpenExrImages) {
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists("corpus/openexr"),
                               test::shared_path("corpus/openexr"));
    expect_all(files_in("corpus/openexr", ".exr"), FileKind::OpenExr, 10);
}

}  // namespace
}  // namespace radiance
