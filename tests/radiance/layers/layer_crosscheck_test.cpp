// SPDX-License-Identifier: Apache-2.0
// The render layers against Radiance's own encoders and decoders. Scenes are rendered here, at
// test time, with Radiance's programs (rtpict, rtrace, rpict, rxpict) in several views, sizes,
// reference depths and orientations; every decode must equal rcode_depth -r / -p, rcode_norm -r
// and rcode_ident -r bit for bit, and every encode the bytes of rcode_depth, rcode_norm and
// rcode_ident given the same input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/zbuffer.hpp"
#include "radiance_programs.hpp"
#include "test_support.hpp"

namespace radiance {
namespace {

using test::floats_of;
using test::RadiancePrograms;
using test::ScratchDir;

// A scene of our own: a textured (bump-mapped) ball for perturbed normals, a mirror for
// reflected depths, a box and a post for many surface names, a sky at infinity.
const char* const kScene = R"(void plastic grey
0 0 5 .6 .6 .6 0 0
void plastic blue
0 0 5 .1 .2 .7 .03 .02
void metal steel
0 0 5 .7 .7 .75 .8 .03
void mirror glass
0 0 3 .8 .8 .8
void texfunc waves
4 wx wy wz waves.cal
0 0
waves plastic bumpy
0 0 5 .4 .6 .3 0 0
void light lamp
0 0 3 50 50 50
void glow skyglow
0 0 4 .3 .4 .8 0
skyglow source sky
0 0 4 0 0 1 180
grey polygon ground
0 0 12 -12 -12 0 12 -12 0 12 12 0 -12 12 0
blue sphere ball
0 0 4 -1 0.5 1 1
bumpy sphere bumpy_ball
0 0 4 1.6 -0.4 .7 .7
steel cylinder post
0 0 7 -2.6 -1 0 -2.6 -1 2.2 .25
glass polygon wall
0 0 12 -4 3 0 4 3 0 4 3 3 -4 3 3
lamp sphere bulb
0 0 4 0 0 6 .5
!genbox grey crate .8 .8 .8 | xform -rz 20 -t 2.2 1.4 0
)";

const char* const kWaves =
    "wx = .2*sin(9*Px);\n"
    "wy = .2*cos(7*Py);\n"
    "wz = 0;\n";

#define REQUIRE_PROGRAMS()                                              \
    RADIANCE_REQUIRE_REFERENCE(RadiancePrograms::get().missing.empty(), \
                               RadiancePrograms::get().missing);        \
    ASSERT_FALSE(dir.path().empty()) << "no scratch folder"

#define RUN(command)                                  \
    do {                                              \
        std::string why_;                             \
        ASSERT_TRUE(dir.run(command, &why_)) << why_; \
    } while (0)

// The index of the first float of `ours` whose bits differ from `theirs`, with both values;
// empty when they agree to the bit.
std::string difference(const std::vector<float>& ours, const std::string& theirs) {
    if (ours.size() * 4 != theirs.size())
        return "sizes differ: " + std::to_string(ours.size()) + " floats against " +
               std::to_string(theirs.size() / 4);
    const std::vector<float> t = floats_of(theirs);
    size_t count = 0, first = 0;
    for (size_t i = 0; i < ours.size(); ++i)
        if (std::memcmp(&ours[i], &t[i], 4) != 0 && count++ == 0) first = i;
    if (!count) return "";
    std::ostringstream s;
    s.precision(9);
    s << count << " floats differ, the first at " << first << ": " << ours[first] << " against "
      << t[first];
    return s.str();
}

// Where two byte strings first differ; empty when equal.
std::string byte_difference(const std::string& ours, const std::string& theirs) {
    if (ours == theirs) return "";
    size_t i = 0;
    while (i < ours.size() && i < theirs.size() && ours[i] == theirs[i]) ++i;
    return "sizes " + std::to_string(ours.size()) + " and " + std::to_string(theirs.size()) +
           ", first difference at byte " + std::to_string(i);
}

// --- decoding: ours against Radiance's decoders on the same file ---

void expect_depth_decodes_as_radiance(ScratchDir& dir, const std::string& dpt) {
    std::unique_ptr<DepthMapReader> r;
    Status s = DepthMapReader::open_file(dir.file(dpt), {}, &r);
    ASSERT_TRUE(s.ok()) << s.describe();
    std::vector<float> depths(size_t(r->scanline_length()) * r->scanline_count());
    ASSERT_TRUE(r->read_depths(0, r->scanline_count(), depths.data()).ok());
    RUN("rcode_depth -r -ff -ho -Ho " + dpt + " > theirs.f32");
    EXPECT_EQ(difference(depths, dir.read("theirs.f32")), "") << dpt;
    if (!r->world_position_status().ok()) return;
    std::vector<float> points(depths.size() * 3);
    ASSERT_TRUE(r->read_world_positions(0, r->scanline_count(), points.data()).ok());
    RUN("rcode_depth -p -ff -ho -Ho " + dpt + " > theirs.f32");
    EXPECT_EQ(difference(points, dir.read("theirs.f32")), "") << dpt << " world positions";
}

void expect_normals_decode_as_radiance(ScratchDir& dir, const std::string& nrm) {
    std::unique_ptr<NormalMapReader> r;
    Status s = NormalMapReader::open_file(dir.file(nrm), {}, &r);
    ASSERT_TRUE(s.ok()) << s.describe();
    std::vector<float> normals(size_t(r->scanline_length()) * r->scanline_count() * 3);
    ASSERT_TRUE(r->read_normals(0, r->scanline_count(), normals.data()).ok());
    RUN("rcode_norm -r -ff -ho -Ho " + nrm + " > theirs.f32");
    EXPECT_EQ(difference(normals, dir.read("theirs.f32")), "") << nrm;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

void expect_identifiers_decode_as_radiance(ScratchDir& dir, const std::string& idx) {
    std::unique_ptr<IdentifierMapReader> r;
    Status s = IdentifierMapReader::open_file(dir.file(idx), {}, &r);
    ASSERT_TRUE(s.ok()) << s.describe();
    std::vector<uint32_t> indices(size_t(r->scanline_length()) * r->scanline_count());
    ASSERT_TRUE(r->read_indices(0, r->scanline_count(), indices.data()).ok());
    RUN("rcode_ident -r -n -h -H " + idx + " > theirs.txt");
    const std::vector<std::string> theirs = lines_of(dir.read("theirs.txt"));
    ASSERT_EQ(theirs.size(), indices.size()) << idx;
    size_t differ = 0;
    for (size_t i = 0; i < indices.size(); ++i) differ += theirs[i] != std::to_string(indices[i]);
    EXPECT_EQ(differ, 0u) << idx << " indices";
    // -l lists the table between two ruled lines before the names of the pixels.
    RUN("rcode_ident -r -l -h -H " + idx + " > table.txt");
    const std::vector<std::string> table = lines_of(dir.read("table.txt"));
    const size_t n = r->identifiers().size();
    ASSERT_GE(table.size(), n + 2);
    EXPECT_EQ(table[0], "============ " + std::to_string(n) + " IDs ============");
    for (size_t i = 0; i < n; ++i) EXPECT_EQ(table[i + 1], r->identifiers()[i]) << idx << " " << i;
    EXPECT_EQ(table[n + 1], "============= END =============");
}

struct Render {
    const char* what;
    const char* view;
    int x, y;
    const char* reference_depth;  // rtpict -d; nullptr: none (Radiance then takes 1)
};

// Views of every type Radiance has, with shift, lift and fore clipping, at odd sizes.
const Render kRenders[] = {
    {"perspective", "-vtv -vp 0 -7 2.5 -vd 0 7 -2 -vu 0 0 1 -vh 55 -vv 40", 97, 61, "2.5/m"},
    {"angular fisheye", "-vta -vp 0.3 -2 1.2 -vd 0 1 0.2 -vu 0 0 1 -vh 180 -vv 180", 40, 40,
     nullptr},
    {"parallel, shifted", "-vtl -vp 0 -5 6 -vd 0 0.6 -1 -vu 0 0 1 -vh 12 -vv 8 -vs 0.2 -vl -0.1",
     48, 32, "1/meter"},
    {"cylindrical", "-vtc -vp 0 -1 1.5 -vd 0 1 0 -vu 0 0 1 -vh 300 -vv 60", 64, 24, "10/ft"},
    {"hemispherical, fore clipping", "-vth -vp 0 -1 1 -vd 0 1 0 -vu 0 0 1 -vh 180 -vv 180 -vo 0.5",
     32, 32, "0.5/m"},
    {"planispheric", "-vts -vp 0 -3 1 -vd 0 1 0 -vu 0 0 1 -vh 200 -vv 150", 36, 27, "3/m"},
};

class LayerCrossCheck : public ::testing::Test {
protected:
    ScratchDir dir;
    void make_scene() {
        dir.write("scene.rad", kScene);
        dir.write("waves.cal", kWaves);
        RUN("oconv scene.rad > scene.oct");
    }
};

TEST_F(LayerCrossCheck, RtpictLayersDecodeAsRadiancesDecoders) {
    REQUIRE_PROGRAMS();
    make_scene();
    for (const Render& render : kRenders) {
        SCOPED_TRACE(render.what);
        const std::string d =
            render.reference_depth ? std::string(" -d ") + render.reference_depth : std::string();
        // rsplit does not wait for the encoders it starts, so rtpict can return before they
        // finish; they hold the pipe to cat, which ends only when they all have.
        RUN(std::string("set -o pipefail; rtpict -n 1 ") + render.view + " -x " +
            std::to_string(render.x) + " -y " + std::to_string(render.y) + " -pa 0 -pj 0 -ab 0" +
            d + " -ovlLnNsmM out scene.oct 2>&1 | cat > rtpict.log");
        for (const char* dpt : {"d_effective", "d_firstsurf"})
            expect_depth_decodes_as_radiance(dir, std::string("out/") + dpt + ".dpt");
        for (const char* nrm : {"perturbed", "unperturbed"})
            expect_normals_decode_as_radiance(dir, std::string("out/") + nrm + ".nrm");
        for (const char* idx : {"surface", "modifier", "material"})
            expect_identifiers_decode_as_radiance(dir, std::string("out/") + idx + ".idx");
        std::unique_ptr<DepthMapReader> r;
        ASSERT_TRUE(DepthMapReader::open_file(dir.file("out/d_effective.dpt"), {}, &r).ok());
        EXPECT_EQ(r->reference_depth_text(), render.reference_depth ? render.reference_depth : "1");
        EXPECT_EQ(r->resolution(), (Resolution{kStandardOrientation, render.x, render.y}));
        EXPECT_TRUE(r->world_position_status().ok()) << r->world_position_status().describe();
        RUN("rm -rf out");
    }
}

// --- encoding: ours against Radiance's encoders on the same input ---

// A Radiance stream of floats or text (rtrace's output): header, resolution, data.
struct Stream {
    InfoHeader header;
    Resolution resolution;
    std::string data;
};

bool parse_stream(const std::string& bytes, Stream* out) {
    auto src = memory_source(bytes.data(), bytes.size(), "stream");
    int64_t end = 0, data = 0;
    std::string line;
    if (!read_info_header(*src, 0, &out->header, &end).ok()) return false;
    if (!read_resolution(*src, end, &out->resolution, &line, &data).ok()) return false;
    out->data = bytes.substr(static_cast<size_t>(data));
    return true;
}

// What rcode_depth, rcode_norm and rcode_ident put after the pass-through header: the command
// line, as Radiance's printargs() writes it.
InfoHeader with_command(InfoHeader header, const std::string& command) {
    header.add_line(command);
    return header;
}

std::string ours_depth(const Stream& in, const std::string& reference, const InfoHeader& header) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "ours.dpt");
    std::unique_ptr<DepthMapWriter> w;
    if (!DepthMapWriter::open(sink.get(), header, reference, in.resolution, {}, &w).ok()) return "";
    if (!w->write_depths(in.resolution.scanline_count(), floats_of(in.data).data()).ok()) return "";
    if (!w->finish().ok()) return "";
    return std::string(bytes.begin(), bytes.end());
}

std::string ours_normals(const Stream& in, const InfoHeader& header) {
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "ours.nrm");
    std::unique_ptr<NormalMapWriter> w;
    if (!NormalMapWriter::open(sink.get(), header, in.resolution, {}, &w).ok()) return "";
    if (!w->write_normals(in.resolution.scanline_count(), floats_of(in.data).data()).ok())
        return "";
    if (!w->finish().ok()) return "";
    return std::string(bytes.begin(), bytes.end());
}

// rcode_ident's reading of its text input: identifiers end at '\n', blanks around them dropped
// (blank lines with them).
std::vector<std::string> identifiers_of(const std::string& text) {
    std::vector<std::string> ids;
    std::string id;
    bool started = false;
    for (char c : text) {
        if (!started && std::isspace(static_cast<unsigned char>(c))) continue;
        started = true;
        if (c == '\n') {
            while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back())))
                id.pop_back();
            ids.push_back(id);
            id.clear();
            started = false;
        } else {
            id += c;
        }
    }
    return ids;
}

std::string ours_identifiers(const Stream& in, int bytes_per_index) {
    IdentifierTable table;
    std::vector<uint32_t> indices;
    for (const std::string& id : identifiers_of(in.data)) indices.push_back(table.index_of(id));
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "ours.idx");
    std::unique_ptr<IdentifierMapWriter> w;
    if (!IdentifierMapWriter::open(sink.get(), in.header, bytes_per_index, in.resolution, {}, &w)
             .ok())
        return "";
    if (indices.size() != size_t(in.resolution.xres) * in.resolution.yres) return "";
    if (!w->write_indices(in.resolution.scanline_count(), indices.data()).ok()) return "";
    if (!w->finish(table.names()).ok()) return "";
    return std::string(bytes.begin(), bytes.end());
}

TEST_F(LayerCrossCheck, EncodersWriteRadiancesBytes) {
    REQUIRE_PROGRAMS();
    make_scene();
    const std::string rays =
        "vwrays -ff -pj 0 -vtv -vp 0 -7 2.5 -vd 0 7 -2 -vu 0 0 1 -vh 55 -vv 40 -x 83 -y 59 -pa 0 "
        "| rtrace -ab 0 -x 83 -y 59 ";
    Stream in;
    // Depths: rtrace's effective (-ol) and first-surface (-oL) distances, two references.
    for (const char* option : {"-ol", "-oL"})
        for (const char* reference : {"2.5/m", "0.3/m", "40/mm"}) {
            SCOPED_TRACE(std::string(option) + " " + reference);
            RUN(rays + "-fff " + option + " scene.oct > depth.flt");
            const std::string command = std::string("rcode_depth -d ") + reference + " -ff";
            RUN(command + " depth.flt theirs.dpt");
            ASSERT_TRUE(parse_stream(dir.read("depth.flt"), &in));
            EXPECT_EQ(byte_difference(ours_depth(in, reference, with_command(in.header, command)),
                                      dir.read("theirs.dpt")),
                      "");
            // And the map we wrote decodes, by Radiance, to our decode of it.
            dir.write("ours.dpt", ours_depth(in, reference, with_command(in.header, command)));
            expect_depth_decodes_as_radiance(dir, "ours.dpt");
        }
    // Normals, perturbed and not.
    for (const char* option : {"-on", "-oN"}) {
        SCOPED_TRACE(option);
        RUN(rays + "-fff " + option + " scene.oct > normals.flt");
        RUN("rcode_norm -ff normals.flt theirs.nrm");
        ASSERT_TRUE(parse_stream(dir.read("normals.flt"), &in));
        EXPECT_EQ(byte_difference(ours_normals(in, with_command(in.header, "rcode_norm -ff")),
                                  dir.read("theirs.nrm")),
                  "");
    }
    // Identifiers of each kind at each index width.
    for (const char* option : {"-os", "-om", "-oM"})
        for (int bytes = 1; bytes <= 3; ++bytes) {
            SCOPED_TRACE(std::string(option) + " " + std::to_string(8 * bytes) + "-bit");
            RUN(rays + "-ffa " + option + " scene.oct > ids.txt");
            RUN("rcode_ident -" + std::to_string(8 * bytes) + " ids.txt theirs.idx");
            ASSERT_TRUE(parse_stream(dir.read("ids.txt"), &in));
            EXPECT_EQ(byte_difference(ours_identifiers(in, bytes), dir.read("theirs.idx")), "");
        }
}

TEST_F(LayerCrossCheck, EdgeDepthsAndNormalsEncodeAsRadiance) {
    REQUIRE_PROGRAMS();
    // Depths at and around the codec's edges, and normals of every octant, axis and degenerate
    // kind, given to Radiance's encoders as text and to ours as the same numbers.
    std::vector<float> depths{0,    1e-30f, 1e-6f, 0.5f,  0.999999f, 1,  1.000001f, 2,
                              1e3f, 1e9f,   1e10f, 3e38f, INFINITY,  -1, -0.0f,     32767.5f};
    std::mt19937 random(11);
    std::uniform_real_distribution<float> spread(-3, 3);
    for (int i = 0; i < 4000; ++i) depths.push_back(std::pow(10.0f, spread(random)));
    std::vector<float> normals{1,           0,           0, -1, 0,  0,  0,      1,      0,     0,
                               -1,          0,           0, 0,  1,  0,  0,      -1,     0,     0,
                               0,           1,           1, 1,  -1, -1, -1,     1e-9f,  0,     1,
                               0.70710678f, 0.70710678f, 0, 5,  -5, 5,  1e-20f, 1e-20f, 1e-20f};
    while (normals.size() < depths.size() * 3) normals.push_back(spread(random));
    const int width = 8, height = static_cast<int>(depths.size()) / width;
    depths.resize(size_t(width) * height);
    normals.resize(depths.size() * 3);
    // 17 digits: the double Radiance reads is the float itself.
    auto text = [](const std::vector<float>& v, int per_line) {
        std::ostringstream s;
        s.precision(17);
        for (size_t i = 0; i < v.size(); ++i)
            s << static_cast<double>(v[i]) << ((i + 1) % per_line ? ' ' : '\n');
        return s.str();
    };
    dir.write("depths.txt", text(depths, 1));
    dir.write("normals.txt", text(normals, 3));
    const std::string size = " -x " + std::to_string(width) + " -y " + std::to_string(height);
    const Resolution res{kStandardOrientation, width, height};
    for (const char* reference : {"1", "2.5/m"}) {
        RUN(std::string("rcode_depth -hi -d ") + reference + size + " depths.txt theirs.dpt");
        Stream in;
        in.resolution = res;
        in.data.assign(reinterpret_cast<const char*>(depths.data()), depths.size() * 4);
        InfoHeader h;
        h.add_line(std::string("rcode_depth -hi -d ") + reference + size);
        EXPECT_EQ(byte_difference(ours_depth(in, reference, h), dir.read("theirs.dpt")), "")
            << reference;
    }
    RUN("rcode_norm -hi" + size + " normals.txt theirs.nrm");
    Stream in;
    in.resolution = res;
    in.data.assign(reinterpret_cast<const char*>(normals.data()), normals.size() * 4);
    InfoHeader h;
    h.add_line("rcode_norm -hi" + size);
    EXPECT_EQ(byte_difference(ours_normals(in, h), dir.read("theirs.nrm")), "");
}

TEST_F(LayerCrossCheck, EveryOrientationAndViewGivesRadiancesWorldPositions) {
    REQUIRE_PROGRAMS();
    // Depth maps in all eight orientations and every view type, encoded by rcode_depth from a
    // stream with that resolution line, then decoded and turned into world points by both.
    const char* views[] = {
        "-vtv -vp 1 2 3 -vd 0.3 1 -0.2 -vu 0 0 1 -vh 50 -vv 35 -vs 0.1 -vl -0.2",
        "-vtl -vp 0 0 5 -vd 0 0 -1 -vu 0 1 0 -vh 10 -vv 7 -vo 1",
        "-vta -vp 0 0 0 -vd 0 1 0 -vu 0 0 1 -vh 360 -vv 360",
        "-vth -vp 0 0 1 -vd 0 0 1 -vu 0 1 0 -vh 180 -vv 180",
        "-vts -vp 0 0 1 -vd 1 0 0 -vu 0 0 1 -vh 250 -vv 200 -vs 0.05",
        "-vtc -vp 0 0 1 -vd 0 1 0 -vu 0 0 1 -vh 360 -vv 90 -vl 0.1",
    };
    const int width = 13, height = 7;
    std::mt19937 random(3);
    std::uniform_real_distribution<float> spread(0.05f, 60);
    std::vector<float> depths(size_t(width) * height);
    for (float& d : depths) d = spread(random);
    depths[0] = 0;
    depths[1] = 1e10f;
    int checked = 0;
    for (const char* view : views)
        for (int flags = 0; flags < 8; ++flags) {
            const Resolution res{flags, width, height};
            SCOPED_TRACE(std::string(view) + " " + res.to_string());
            InfoHeader header;
            header.add_line(std::string("VIEW= ") + view);
            header.set_format("float");
            header.add_big_endian(false);
            std::string stream = header.serialize() + res.to_string() + "\n";
            stream.append(reinterpret_cast<const char*>(depths.data()), depths.size() * 4);
            dir.write("in.flt", stream);
            const std::string command = "rcode_depth -d 0.7/m -ff";
            RUN(command + " in.flt theirs.dpt");
            Stream in;
            ASSERT_TRUE(parse_stream(stream, &in));
            EXPECT_EQ(byte_difference(ours_depth(in, "0.7/m", with_command(in.header, command)),
                                      dir.read("theirs.dpt")),
                      "");
            expect_depth_decodes_as_radiance(dir, "theirs.dpt");
            std::unique_ptr<DepthMapReader> r;
            ASSERT_TRUE(DepthMapReader::open_file(dir.file("theirs.dpt"), {}, &r).ok());
            EXPECT_EQ(r->resolution(), res);
            EXPECT_TRUE(r->world_position_status().ok());
            ++checked;
        }
    EXPECT_EQ(checked, 48);
}

TEST_F(LayerCrossCheck, ZBuffersTakeTheirSizeFromThePicture) {
    REQUIRE_PROGRAMS();
    make_scene();
    const std::string view = "-vtv -vp 0 -7 2.5 -vd 0 7 -2 -vu 0 0 1 -vh 50 -vv 30";
    // rpict's z-buffer beside its picture, as rpict -z writes them.
    RUN("rpict " + view + " -x 45 -y 31 -pa 0 -pj 0 -ps 1 -ab 0 -z view.zbf scene.oct > view.hdr");
    std::unique_ptr<ZBufferReader> z;
    Status s = ZBufferReader::open_file(dir.file("view.zbf"), {}, &z);
    ASSERT_TRUE(s.ok()) << s.describe();
    EXPECT_EQ(z->resolution(), (Resolution{kStandardOrientation, 45, 31}));
    std::vector<float> depths(45 * 31);
    ASSERT_TRUE(z->read_depths(0, 31, depths.data()).ok());
    EXPECT_EQ(difference(depths, dir.read("view.zbf")), "");
    // rxpict writes the same depths both ways: raw, and encoded with its own encoder; ours,
    // given the raw ones, must write its codes.
    const std::string rx =
        "RAYPATH=$RXRAYPATH rxpict " + view + " -x 45 -y 31 -pa 0 -pj 0 -ps 1 -ab 0 ";
    RUN(rx + "-z raw.zbf -o raw.hdr scene.oct");
    RUN(rx + "-d 1/meter -z coded.dpt -o coded.hdr scene.oct");
    ASSERT_TRUE(ZBufferReader::open_file(dir.file("raw.zbf"), {}, &z).ok());
    ASSERT_TRUE(z->read_depths(0, 31, depths.data()).ok());
    std::unique_ptr<DepthMapReader> coded;
    ASSERT_TRUE(DepthMapReader::open_file(dir.file("coded.dpt"), {}, &coded).ok());
    std::vector<int16_t> theirs(depths.size());
    ASSERT_TRUE(coded->read_codes(0, 31, theirs.data()).ok());
    size_t differ = 0;
    for (size_t i = 0; i < depths.size(); ++i)
        differ += depth_to_code(depths[i], coded->reference_depth()) != theirs[i];
    EXPECT_EQ(differ, 0u);
    expect_depth_decodes_as_radiance(dir, "coded.dpt");
}

// The fixtures made by ../shared/tools/radiance-ref/make_fixtures.sh, with Radiance's decodes.
TEST(LayerCorpus, FixturesDecodeAsTheirReferences) {
    const std::string corpus = "corpus/radiance-aov/";
    RADIANCE_REQUIRE_REFERENCE(test::shared_exists(corpus + "MANIFEST.txt"),
                               "the shared corpus " + test::shared_path(corpus));
    auto bytes = [&](const std::string& relative) {
        const std::vector<uint8_t> b = test::shared_bytes(corpus + relative);
        return std::string(b.begin(), b.end());
    };
    int files = 0;
    for (const char* name :
         {"layers/d_effective", "layers/d_firstsurf", "layers/d_refl", "layers/d_unrefl",
          "pipeline/depth_l", "pipeline/depth_L_ascii_2.5m", "pipeline/depth_X_double_noref",
          "pipeline/depth_l_nrowsncols", "pictures/rxpict", "pictures/rxpict_spec"}) {
        std::string path = name;
        std::string ref = path;
        ref.insert(ref.find('/'), "_ref");
        ref += path.rfind("pictures/", 0) == 0 ? ".dpt.f32" : ".f32";
        std::unique_ptr<DepthMapReader> r;
        Status s = DepthMapReader::open_file(test::shared_path(corpus + path + ".dpt"), {}, &r);
        ASSERT_TRUE(s.ok()) << s.describe();
        std::vector<float> depths(size_t(r->scanline_length()) * r->scanline_count());
        ASSERT_TRUE(r->read_depths(0, r->scanline_count(), depths.data()).ok());
        EXPECT_EQ(difference(depths, bytes(ref)), "") << name;
        ++files;
    }
    std::unique_ptr<DepthMapReader> first;
    ASSERT_TRUE(
        DepthMapReader::open_file(test::shared_path(corpus + "layers/d_firstsurf.dpt"), {}, &first)
            .ok());
    std::vector<float> points(size_t(first->scanline_length()) * first->scanline_count() * 3);
    ASSERT_TRUE(first->read_world_positions(0, first->scanline_count(), points.data()).ok());
    EXPECT_EQ(difference(points, bytes("layers_ref/d_firstsurf.wpos.f32")), "");
    for (const char* name : {"layers/perturbed", "layers/unperturbed", "pipeline/normal_n"}) {
        std::string ref = name;
        ref.insert(ref.find('/'), "_ref");
        std::unique_ptr<NormalMapReader> r;
        ASSERT_TRUE(
            NormalMapReader::open_file(test::shared_path(corpus + name + ".nrm"), {}, &r).ok());
        std::vector<float> normals(size_t(r->scanline_length()) * r->scanline_count() * 3);
        ASSERT_TRUE(r->read_normals(0, r->scanline_count(), normals.data()).ok());
        EXPECT_EQ(difference(normals, bytes(ref + ".f32")), "") << name;
        ++files;
    }
    for (const char* name : {"layers/surface", "layers/modifier", "layers/material",
                             "pipeline/surface8", "pipeline/surface16", "pipeline/surface24",
                             "pipeline/modifier8", "pipeline/material24"}) {
        std::string ref = name;
        ref.insert(ref.find('/'), "_ref");
        std::unique_ptr<IdentifierMapReader> r;
        ASSERT_TRUE(
            IdentifierMapReader::open_file(test::shared_path(corpus + name + ".idx"), {}, &r).ok());
        std::vector<uint32_t> indices(size_t(r->scanline_length()) * r->scanline_count());
        ASSERT_TRUE(r->read_indices(0, r->scanline_count(), indices.data()).ok());
        const std::vector<std::string> theirs = lines_of(bytes(ref + ".ndx.txt"));
        ASSERT_EQ(theirs.size(), indices.size()) << name;
        for (size_t i = 0; i < indices.size(); ++i)
            ASSERT_EQ(theirs[i], std::to_string(indices[i])) << name << " pixel " << i;
        const std::vector<std::string> table = lines_of(bytes(ref + ".table.txt"));
        ASSERT_EQ(table.size(), r->identifiers().size() + 2) << name;
        for (size_t i = 0; i < r->identifiers().size(); ++i)
            EXPECT_EQ(table[i + 1], r->identifiers()[i]) << name;
        ++files;
    }
    EXPECT_EQ(files, 21);
}

}  // namespace
}  // namespace radiance
