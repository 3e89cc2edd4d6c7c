// SPDX-License-Identifier: Apache-2.0
// Matrices against rmtxop (pyradiance's, Radiance 6.0a): matrices made here at test time, in every
// FORMAT, shape and byte order, and pictures Radiance renders, read as rmtxop -fd reads them and
// written as rmtxop -f? writes them, bit for bit and byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "radiance/matrix.hpp"
#include "radiance_programs.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

using test::RadiancePrograms;
using test::ScratchDir;

#define REQUIRE_PROGRAMS()                                              \
    RADIANCE_REQUIRE_REFERENCE(RadiancePrograms::get().missing.empty(), \
                               RadiancePrograms::get().missing);        \
    ASSERT_FALSE(dir.path().empty()) << "no scratch folder"

#define RUN(command)                                  \
    do {                                              \
        std::string why_;                             \
        ASSERT_TRUE(dir.run(command, &why_)) << why_; \
    } while (0)

struct Read {
    std::unique_ptr<MatrixReader> reader;
    std::vector<double> values;
};

// Our reading of a file, rows in reverse order to go through the row index too.
Read read_backwards(const std::string& path) {
    Read r;
    Status s = MatrixReader::open_file(path, {}, &r.reader);
    EXPECT_TRUE(s.ok()) << s.describe();
    if (!s.ok()) return r;
    const size_t row = size_t(r.reader->columns()) * size_t(r.reader->components());
    r.values.resize(row * size_t(r.reader->rows()));
    for (int i = r.reader->rows() - 1; i >= 0; --i) {
        s = r.reader->read_rows(i, i + 1, r.values.data() + size_t(i) * row);
        EXPECT_TRUE(s.ok()) << s.describe();
    }
    return r;
}

// rmtxop -fd's values of `file` (its header taken off by getinfo), against ours.
void expect_reads_as_rmtxop(ScratchDir& dir, const std::string& file) {
    SCOPED_TRACE(file);
    Read ours = read_backwards(dir.file(file));
    ASSERT_TRUE(ours.reader);
    RUN("rmtxop -fd " + file + " | getinfo - > theirs.f64");
    const std::string theirs = dir.read("theirs.f64");
    ASSERT_EQ(theirs.size(), ours.values.size() * 8);
    size_t differ = 0, first = 0;
    for (size_t i = 0; i < ours.values.size(); ++i)
        if (std::memcmp(&ours.values[i], theirs.data() + 8 * i, 8) != 0 && differ++ == 0) first = i;
    double t = 0;
    if (differ) std::memcpy(&t, theirs.data() + 8 * first, 8);
    EXPECT_EQ(differ, 0u) << "first at " << first << ": " << ours.values[first] << " against " << t;
    // And the float reading is rmtxop -ff's.
    std::vector<float> f(ours.values.size());
    ASSERT_TRUE(ours.reader->read_rows(0, ours.reader->rows(), f.data()).ok());
    RUN("rmtxop -ff " + file + " | getinfo - > theirs.f32");
    const std::string theirs_f = dir.read("theirs.f32");
    ASSERT_EQ(theirs_f.size(), f.size() * 4);
    EXPECT_EQ(std::memcmp(theirs_f.data(), f.data(), theirs_f.size()), 0);
}

// What our writer makes of `in` in `format`, with the header rmtxop gives: its command line, then
// the input's lines it passes on.
std::string ours_written(const MatrixReader& in, const std::vector<double>& values,
                         MatrixFormat format, const std::string& command) {
    InfoHeader h;
    h.add_line(command);
    for (const std::string& line : in.info()) h.add_line(line);
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "ours.mtx");
    std::unique_ptr<MatrixWriter> w;
    MatrixWriterOptions options;
    options.wavelength_splits = in.wavelength_splits();
    Status s = MatrixWriter::open(sink.get(), h, format, in.shape(), options, &w);
    if (s.ok()) s = w->write_rows(in.rows(), values.data());
    if (s.ok()) s = w->finish();
    EXPECT_TRUE(s.ok()) << s.describe();
    return std::string(bytes.begin(), bytes.end());
}

std::string byte_difference(const std::string& ours, const std::string& theirs) {
    if (ours == theirs) return "";
    size_t i = 0;
    while (i < ours.size() && i < theirs.size() && ours[i] == theirs[i]) ++i;
    return "sizes " + std::to_string(ours.size()) + " and " + std::to_string(theirs.size()) +
           ", first difference at byte " + std::to_string(i);
}

// A text matrix of random values spread over many magnitudes, with zeros and negatives, printed
// with 17 digits so that the doubles rmtxop reads are exactly ours.
std::string text_matrix(const MatrixShape& s, unsigned seed, const std::string& extra_lines) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    std::ostringstream out;
    out.precision(17);
    out << "#?RADIANCE\nmade at test time\n"
        << extra_lines << "NROWS=" << s.rows << "\nNCOLS=" << s.columns
        << "\nNCOMP=" << s.components << "\nFORMAT=ascii\n\n";
    for (int r = 0; r < s.rows; ++r) {
        for (int c = 0; c < s.columns; ++c) {
            for (int k = 0; k < s.components; ++k) {
                const double u = unit(random);
                const double v = u < 0.05 ? 0 : u < 0.1 ? -u : std::pow(10.0, 8 * unit(random) - 5);
                out << (k ? " " : "") << v;
            }
            out << (c + 1 < s.columns ? "\t" : "");
        }
        out << "\n";
    }
    return out.str();
}

class MatrixCrossCheck : public ::testing::Test {
protected:
    ScratchDir dir;
};

TEST_F(MatrixCrossCheck, EveryFormatWrittenAsRmtxopWritesIt) {
    REQUIRE_PROGRAMS();
    struct Case {
        MatrixShape shape;
        const char* extra;
    };
    // Three components (RGBE rows of 1, 19 and 40: flat and run-length encoded), one (grey), nine
    // (spectra, with and without WAVELENGTH_SPLITS).
    const Case cases[] = {
        {{7, 5, 3}, ""},
        {{3, 40, 3}, ""},
        {{4, 19, 3}, "a second line of history\n"},
        {{6, 1, 3}, ""},
        {{5, 20, 1}, ""},
        {{4, 6, 9}, ""},
        {{3, 18, 9}, "WAVELENGTH_SPLITS= 720 600 500 400\n"},
    };
    unsigned seed = 1;
    int written = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(std::to_string(c.shape.rows) + "x" + std::to_string(c.shape.columns) + "x" +
                     std::to_string(c.shape.components));
        dir.write("src.txt", text_matrix(c.shape, seed++, c.extra));
        Read src = read_backwards(dir.file("src.txt"));
        ASSERT_TRUE(src.reader);
        for (const auto& [option, format] :
             {std::pair{"a", MatrixFormat::Ascii}, std::pair{"f", MatrixFormat::Float},
              std::pair{"d", MatrixFormat::Double}, std::pair{"c", MatrixFormat::Rgbe}}) {
            const std::string command = std::string("rmtxop -f") + option + " src.txt";
            RUN(command + " > theirs.mtx");
            const std::string ours = ours_written(*src.reader, src.values, format, command);
            EXPECT_EQ(byte_difference(ours, dir.read("theirs.mtx")), "") << command;
            dir.write("ours.mtx", ours);
            expect_reads_as_rmtxop(dir, "ours.mtx");
            ++written;
        }
    }
    EXPECT_EQ(written, 28);
}

TEST_F(MatrixCrossCheck, ExposureColorcorrAndByteOrderReadAsRmtxop) {
    REQUIRE_PROGRAMS();
    const MatrixShape shape{5, 7, 3};
    dir.write("src.txt",
              text_matrix(shape, 9, "EXPOSURE=0.37\nEXPOSURE=2\nCOLORCORR= 1.1 0.9 1.3\n"));
    expect_reads_as_rmtxop(dir, "src.txt");
    dir.write("spec.txt", text_matrix(MatrixShape{2, 3, 9}, 10, "EXPOSURE=3.3\n"));
    expect_reads_as_rmtxop(dir, "spec.txt");
    // Binary data in the other byte order, said so by BigEndian=1.
    Read src = read_backwards(dir.file("src.txt"));
    ASSERT_TRUE(src.reader);
    for (const char* type : {"float", "double"}) {
        std::string bytes =
            "#?RADIANCE\nNROWS=5\nNCOLS=7\nNCOMP=3\nBigEndian=1\nFORMAT=" + std::string(type) +
            "\n\n";
        for (double v : src.values) {
            char b[8];
            size_t n = 8;
            if (std::string(type) == "float") {
                const float f = static_cast<float>(v);
                std::memcpy(b, &f, 4);
                n = 4;
            } else {
                std::memcpy(b, &v, 8);
            }
            std::reverse(b, b + n);
            bytes.append(b, n);
        }
        dir.write(std::string("swapped.") + type, bytes);
        expect_reads_as_rmtxop(dir, std::string("swapped.") + type);
    }
}

TEST_F(MatrixCrossCheck, PicturesReadAsMatrices) {
    REQUIRE_PROGRAMS();
    dir.write("scene.rad",
              "void plastic red 0 0 5 .7 .1 .1 0 0\n"
              "void light lamp 0 0 3 20 20 20\n"
              "red sphere ball 0 0 4 0 0 0 1\n"
              "lamp sphere bulb 0 0 4 2 -3 3 .5\n"
              "void glow skyglow 0 0 4 .2 .3 .9 0\n"
              "skyglow source sky 0 0 4 0 0 1 180\n");
    RUN("oconv scene.rad > scene.oct");
    const std::string view = "-vp 0 -4 0 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30 -x 41 -y 30 -pa 0 -pj 0";
    RUN("rpict " + view + " -ab 0 scene.oct > rgbe.hdr");
    RUN("ra_xyze rgbe.hdr xyze.hdr");
    RUN("RAYPATH=$RXRAYPATH rxpict " + view + " -ab 0 -cs 9 -co+ -o spectral.hsr scene.oct");
    for (const char* picture : {"rgbe.hdr", "xyze.hdr", "spectral.hsr"})
        expect_reads_as_rmtxop(dir, picture);
    Read spectral = read_backwards(dir.file("spectral.hsr"));
    ASSERT_TRUE(spectral.reader);
    EXPECT_EQ(spectral.reader->format(), MatrixFormat::Spectra);
    EXPECT_EQ(spectral.reader->components(), 9);
    EXPECT_TRUE(spectral.reader->has_resolution_line());
}

}  // namespace
}  // namespace radiance
