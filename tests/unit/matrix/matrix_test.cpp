// SPDX-License-Identifier: Apache-2.0
// Matrices: the header variables as rmx_load() takes and refuses them, rows of every FORMAT, and
// the header rmx_write_header() composes, with expectations written out from the format spec.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "radiance/matrix.hpp"
#include "radiance/pixel_codec.hpp"

namespace radiance {
namespace {

std::shared_ptr<const ByteSource> source_of(const std::string& bytes,
                                            const std::string& name = "m.mtx") {
    return owned_memory_source(std::vector<uint8_t>(bytes.begin(), bytes.end()), name);
}

Status open_text(const std::string& bytes, std::unique_ptr<MatrixReader>* r) {
    return MatrixReader::open(source_of(bytes), {}, r);
}

std::string written(const InfoHeader& h, MatrixFormat f, const MatrixShape& shape,
                    const std::vector<double>& values, MatrixWriterOptions options = {}) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.mtx");
    std::unique_ptr<MatrixWriter> w;
    Status s = MatrixWriter::open(sink.get(), h, f, shape, options, &w);
    if (s.ok()) s = w->write_rows(shape.rows, values.data());
    if (s.ok()) s = w->finish();
    EXPECT_TRUE(s.ok()) << s.describe();
    return std::string(bytes.begin(), bytes.end());
}

TEST(MatrixFormat, Names) {
    for (MatrixFormat f : {MatrixFormat::Ascii, MatrixFormat::Float, MatrixFormat::Double,
                           MatrixFormat::Rgbe, MatrixFormat::Xyze, MatrixFormat::Spectra}) {
        MatrixFormat back;
        ASSERT_TRUE(matrix_format_from_name(matrix_format_name(f), &back));
        EXPECT_EQ(back, f);
    }
    EXPECT_STREQ(matrix_format_name(MatrixFormat::Spectra), "Radiance_spectra");
    MatrixFormat f;
    EXPECT_FALSE(matrix_format_from_name("32-bit_encoded_normal", &f));
}

TEST(MatrixReader, TextWithTheHeadersVariables) {
    std::unique_ptr<MatrixReader> r;
    ASSERT_TRUE(open_text("#?RADIANCE\nmade by hand\nNROWS=2\nNCOLS=3\nNCOMP=1\nFORMAT=ascii\n\n"
                          "1 2 3\n4e1\t-5   0x10\n",
                          &r)
                    .ok());
    EXPECT_EQ(r->format(), MatrixFormat::Ascii);
    EXPECT_TRUE(r->has_format());
    EXPECT_EQ(r->rows(), 2);
    EXPECT_EQ(r->columns(), 3);
    EXPECT_EQ(r->components(), 1);
    EXPECT_EQ(r->info(), (std::vector<std::string>{"made by hand"}));
    std::vector<double> v(6);
    ASSERT_TRUE(r->read_rows(0, 2, v.data()).ok());
    EXPECT_EQ(v, (std::vector<double>{1, 2, 3, 40, -5, 16}));
    // Any row, in any order.
    double row[3];
    ASSERT_TRUE(r->read_rows(1, 2, row).ok());
    EXPECT_EQ(row[2], 16);
    ASSERT_TRUE(r->read_rows(0, 1, row).ok());
    EXPECT_EQ(row[0], 1);
}

TEST(MatrixReader, WithoutFormatTextAndThreeComponents) {
    std::unique_ptr<MatrixReader> r;
    ASSERT_TRUE(open_text("#?RADIANCE\nNROWS=1\nNCOLS=1\n\n0.5 0.25 0.125\n", &r).ok());
    EXPECT_FALSE(r->has_format());
    EXPECT_EQ(r->format(), MatrixFormat::Ascii);
    EXPECT_EQ(r->components(), 3);
}

TEST(MatrixReader, ExposureAndColorcorrAreUndoneInFloat) {
    std::unique_ptr<MatrixReader> r;
    ASSERT_TRUE(open_text("#?RADIANCE\nNROWS=1\nNCOLS=1\nEXPOSURE=0.3\nEXPOSURE=2\n"
                          "COLORCORR= 1 0.5 2\n\n1 1 1\n",
                          &r)
                    .ok());
    // Radiance multiplies float(0.3) by float(2), then per channel, in float.
    const float e = static_cast<float>(0.3) * static_cast<float>(2);
    const float cexp[3] = {e * 1.0f, e * 0.5f, e * 2.0f};
    ASSERT_EQ(r->scale().size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r->scale()[size_t(k)], static_cast<float>(1. / cexp[k]));
    // Each value a float, times the factor in float.
    float v[3];
    ASSERT_TRUE(r->read_rows(0, 1, v).ok());
    EXPECT_EQ(v[1], 1.0f * static_cast<float>(1. / cexp[1]));
    EXPECT_TRUE(r->info().empty());
}

std::string binary_matrix(const std::string& type, bool big_endian, const std::vector<double>& v,
                          int rows, int cols, int comps) {
    std::string out = "#?RADIANCE\nNROWS=" + std::to_string(rows) +
                      "\nNCOLS=" + std::to_string(cols) + "\nNCOMP=" + std::to_string(comps) +
                      "\nBigEndian=" + (big_endian ? "1" : "0") + "\nFORMAT=" + type + "\n\n";
    for (double d : v) {
        char b[8];
        size_t n = 8;
        if (type == "float") {
            const float f = static_cast<float>(d);
            std::memcpy(b, &f, 4);
            n = 4;
        } else {
            std::memcpy(b, &d, 8);
        }
        if (big_endian) std::reverse(b, b + n);  // this machine is little-endian
        out.append(b, n);
    }
    return out;
}

TEST(MatrixReader, BinaryInEitherByteOrder) {
    const std::vector<double> v{1.5, -2, 1e-30, 3.25, 7, 8};
    for (const char* type : {"float", "double"})
        for (bool big : {false, true}) {
            std::unique_ptr<MatrixReader> r;
            ASSERT_TRUE(
                MatrixReader::open(source_of(binary_matrix(type, big, v, 2, 1, 3)), {}, &r).ok());
            // Radiance 6.0 holds matrices as floats: doubles are rounded.
            std::vector<float> got(6);
            ASSERT_TRUE(r->read_rows(0, 2, got.data()).ok());
            for (size_t i = 0; i < v.size(); ++i)
                EXPECT_EQ(got[i], static_cast<float>(v[i])) << type << big << i;
            std::vector<double> wide(6);
            ASSERT_TRUE(r->read_rows(0, 2, wide.data()).ok());
            EXPECT_EQ(wide[2], double(float(1e-30)));
        }
}

TEST(MatrixReader, PictureRowsWithAResolutionLine) {
    // 20 columns: long enough for run-length-encoded rows.
    MatrixShape shape{3, 20, 3};
    std::vector<double> v(size_t(shape.values()));
    for (size_t i = 0; i < v.size(); ++i) v[i] = 0.01 * double(i % 17) + (i % 3 ? 0.5 : 0);
    InfoHeader h;
    h.add_line("made here");
    const std::string bytes = written(h, MatrixFormat::Rgbe, shape, v);
    std::unique_ptr<MatrixReader> r;
    ASSERT_TRUE(MatrixReader::open(source_of(bytes), {}, &r).ok());
    EXPECT_TRUE(r->has_resolution_line());
    EXPECT_EQ(r->shape().rows, 3);
    EXPECT_EQ(r->shape().columns, 20);
    std::vector<double> all(v.size()), last(60);
    ASSERT_TRUE(r->read_rows(2, 3, last.data()).ok());  // the row index is built on the way
    ASSERT_TRUE(r->read_rows(0, 3, all.data()).ok());
    EXPECT_TRUE(std::equal(last.begin(), last.end(), all.begin() + 120));
    for (size_t i = 0; i < v.size(); ++i) {
        uint8_t px[4];
        const float p[3] = {float(v[i / 3 * 3]), float(v[i / 3 * 3 + 1]), float(v[i / 3 * 3 + 2])};
        encode_pixel_reference(p, 3, px);
        float f[3];
        decode_pixel_reference(px, 3, f, DecodeMode::Radiance);
        EXPECT_EQ(all[i], f[i % 3]) << i;
    }
}

TEST(MatrixReader, RefusesWhatRmtxopRefuses) {
    struct Case {
        std::string bytes;
        ErrorKind kind;
    };
    const std::string head = "#?RADIANCE\n";
    for (const Case& c : {
             Case{head + "NROWS=2\nNCOLS=2\nNCOMP=0\n\n", ErrorKind::BadHeader},
             Case{head + "NROWS=-1\nNCOLS=2\n\n", ErrorKind::BadHeader},
             Case{head + "NROWS=x\nNCOLS=2\n\n", ErrorKind::BadHeader},
             Case{head + "NCOLS=2\n\n1 2 3 4 5 6\n", ErrorKind::BadHeader},  // no NROWS
             Case{head + "FORMAT=16-bit_encoded_depth\n\n", ErrorKind::BadFormat},
             Case{head + "NCOMP=1\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\0\0\0\0",
                  ErrorKind::BadFormat},
             Case{head + "NCOMP=30\nFORMAT=Radiance_spectra\n\n-Y 1 +X 1\n", ErrorKind::BadFormat},
             Case{head + "FORMAT=32-bit_rle_rgbe\n\n+X 1 -Y 1\n\0\0\0\0", ErrorKind::BadResolution},
             Case{head + "NROWS=1\nNCOLS=1\nEXPOSURE=0\n\n1 1 1\n", ErrorKind::BadHeader},
             Case{head + "NROWS=1\nNCOLS=1\nCOLORCORR= 1 2\n\n1 1 1\n", ErrorKind::BadHeader},
             Case{head + "NROWS=1\nNCOLS=1\nNCOMP=9\nWAVELENGTH_SPLITS= 1 2\n\n",
                  ErrorKind::BadHeader},
         }) {
        std::unique_ptr<MatrixReader> r;
        Status s = MatrixReader::open(source_of(c.bytes, "bad.mtx"), {}, &r);
        ASSERT_FALSE(s.ok()) << c.bytes;
        EXPECT_EQ(s.error().kind, c.kind) << c.bytes << " " << s.describe();
        EXPECT_EQ(s.error().source, "bad.mtx");
    }
}

TEST(MatrixReader, DeclaredSizesTheFileCannotHold) {
    // 1000 x 1000 x 3 floats declared, 24 bytes given: refused at open, naming where data starts.
    const std::string small = binary_matrix("float", false, {1, 2, 3, 4, 5, 6}, 2, 1, 3);
    std::string big = small;
    big.replace(big.find("NROWS=2"), 7, "NROWS=1000");
    big.replace(big.find("NCOLS=1"), 7, "NCOLS=1000");
    std::unique_ptr<MatrixReader> r;
    Status s = MatrixReader::open(source_of(big), {}, &r);
    EXPECT_EQ(s.error().kind, ErrorKind::Truncated) << s.describe();
    EXPECT_EQ(s.error().offset, int64_t(big.size()) - 24);
    // Text needs two bytes a value but the last.
    EXPECT_EQ(open_text("#?RADIANCE\nNROWS=2\nNCOLS=1\nNCOMP=2\n\n1 2 3", &r).error().kind,
              ErrorKind::Truncated);
    ASSERT_TRUE(open_text("#?RADIANCE\nNROWS=2\nNCOLS=1\nNCOMP=2\n\n1 2 3 4", &r).ok());
    // Scanline rows need four bytes each at least.
    EXPECT_EQ(
        open_text("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 3 +X 1\n\1\1\1\1", &r).error().kind,
        ErrorKind::Truncated);
    // The pictures' limits apply to elements and rows.
    MatrixReaderOptions tight;
    tight.limits.max_dimension = 1;
    EXPECT_EQ(MatrixReader::open(source_of(small), tight, &r).error().kind, ErrorKind::TooLarge);
}

TEST(MatrixReader, DamagedRowsNameTheRowAndByte) {
    std::unique_ptr<MatrixReader> r;
    const std::string text = "#?RADIANCE\nNROWS=2\nNCOLS=2\nNCOMP=1\n\n1 2\n3 x\n";
    ASSERT_TRUE(open_text(text, &r).ok());
    std::vector<double> v(4);
    Status s = r->read_rows(0, 2, v.data());
    EXPECT_EQ(s.error().kind, ErrorKind::BadScanline);
    EXPECT_EQ(s.error().scanline, 1);
    EXPECT_EQ(s.error().offset, int64_t(text.find('x')));
    EXPECT_EQ(s.error().source, "m.mtx");
    EXPECT_EQ(r->read_rows(1, 3, v.data()).error().kind, ErrorKind::InvalidArgument);
}

TEST(MatrixWriter, HeadersAsRmxWriteHeaderComposesThem) {
    InfoHeader h;
    h.add_line("rmtxop -ff in.mtx");
    h.add_line("NROWS=9");  // the writer's own variables replace the header's
    h.add_exposure(2);
    const MatrixShape shape{2, 3, 3};
    const std::vector<double> v(18, 0.5);
    // The text up to "FORMAT=float" is 77 bytes; the two newlines make 79, so one space of
    // padding brings the data to 80.
    std::string f = written(h, MatrixFormat::Float, shape, v);
    const std::string float_head =
        "#?RADIANCE\nrmtxop -ff in.mtx\nNROWS=2\nNCOLS=3\nNCOMP=3\nBigEndian=0\nFORMAT=float \n\n";
    ASSERT_EQ(f.substr(0, float_head.size()), float_head);
    EXPECT_EQ(float_head.size() % 4, 0u);
    EXPECT_EQ(f.size(), float_head.size() + 18 * 4);
    std::string a = written(h, MatrixFormat::Ascii, MatrixShape{1, 2, 1}, {0.1, 3});
    EXPECT_EQ(a,
              "#?RADIANCE\nrmtxop -ff in.mtx\nNROWS=1\nNCOLS=2\nNCOMP=1\nFORMAT=ascii\n\n"
              " 1.0000000e-01\t 3.0000000e+00\t\n");
    std::string c = written(h, MatrixFormat::Rgbe, shape, v);
    const std::string rgbe_head =
        "#?RADIANCE\nrmtxop -ff in.mtx\nFORMAT=32-bit_rle_rgbe\n\n-Y        2 +X        3\n";
    ASSERT_EQ(c.substr(0, rgbe_head.size()), rgbe_head);
    // 0.5 is 128 * 2^-8: mantissa 128, exponent 128.
    EXPECT_EQ(c.substr(rgbe_head.size(), 4), std::string("\x80\x80\x80\x80", 4));
    MatrixWriterOptions wl;
    wl.wavelength_splits = {720, 600, 500, 400};
    std::string s = written(InfoHeader(), MatrixFormat::Rgbe, MatrixShape{1, 1, 9},
                            std::vector<double>(9, 1), wl);
    const std::string spectra_head =
        "#?RADIANCE\nNCOMP=9\nWAVELENGTH_SPLITS= 720 600 500 400\nFORMAT=Radiance_spectra\n\n"
        "-Y        1 +X        1\n";
    ASSERT_EQ(s.substr(0, spectra_head.size()), spectra_head);
    EXPECT_EQ(s.size(), spectra_head.size() + 10);  // nine mantissas and an exponent, flat
}

TEST(MatrixWriter, ComponentRules) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "out.mtx");
    std::unique_ptr<MatrixWriter> w;
    EXPECT_TRUE(MatrixWriter::open(sink.get(), InfoHeader(), MatrixFormat::Xyze,
                                   MatrixShape{1, 1, 5}, {}, &w)
                    .ok());
    EXPECT_EQ(w->format(), MatrixFormat::Spectra);
    EXPECT_FALSE(MatrixWriter::open(sink.get(), InfoHeader(), MatrixFormat::Spectra,
                                    MatrixShape{1, 1, 3}, {}, &w)
                     .ok());
    EXPECT_FALSE(MatrixWriter::open(sink.get(), InfoHeader(), MatrixFormat::Rgbe,
                                    MatrixShape{1, 1, 2}, {}, &w)
                     .ok());
    // One component in RGBE is grey; read back it has three.
    const std::string grey =
        written(InfoHeader(), MatrixFormat::Rgbe, MatrixShape{1, 2, 1}, {1, 2});
    std::unique_ptr<MatrixReader> r;
    ASSERT_TRUE(MatrixReader::open(source_of(grey), {}, &r).ok());
    EXPECT_EQ(r->components(), 3);
    float v[6];
    ASSERT_TRUE(r->read_rows(0, 1, v).ok());
    EXPECT_EQ(v[0], v[2]);
    EXPECT_EQ(v[3], v[5]);
}

TEST(MatrixWriter, RoundTripsEveryFormat) {
    const MatrixShape shape{4, 5, 9};
    std::vector<double> v(size_t(shape.values()));
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = std::ldexp(1.0 + double(i % 7) / 8, int(i % 11) - 5);
    for (MatrixFormat f :
         {MatrixFormat::Ascii, MatrixFormat::Float, MatrixFormat::Double, MatrixFormat::Spectra}) {
        std::unique_ptr<MatrixReader> r;
        ASSERT_TRUE(MatrixReader::open(source_of(written(InfoHeader(), f, shape, v)), {}, &r).ok());
        EXPECT_EQ(r->format(), f);
        std::vector<double> back(v.size());
        ASSERT_TRUE(r->read_rows(0, 4, back.data()).ok());
        // Text and binary keep these values exactly (they have few digits); spectra keep 8 bits
        // of each value against the largest of its spectrum.
        for (size_t i = 0; i < v.size(); ++i) {
            const size_t first = i / 9 * 9;
            const double largest =
                *std::max_element(v.begin() + long(first), v.begin() + long(first) + 9);
            if (f == MatrixFormat::Spectra) EXPECT_NEAR(back[i], v[i], largest / 128) << i;
            else EXPECT_EQ(back[i], v[i]) << matrix_format_name(f) << " " << i;
        }
    }
}

}  // namespace
}  // namespace radiance
