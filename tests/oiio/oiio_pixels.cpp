// SPDX-License-Identifier: Apache-2.0
// oiio_pixels: read an image through OpenImageIO and write its float pixels, for the Python checks.
//
//   oiio_pixels [--format NAME] [--cache] [--subimage N] [--hint NAME=VALUE]... IMAGE OUT.f
//
// Writes the stored raster as little-endian float32 (all channels, rows top to bottom) to OUT.f,
// or as uint32 for an image whose native type is uint32 (identifiers, which OIIO would scale to
// 0..1 as floats), and prints one line of JSON: the reader's format name, width, height, channels,
// Orientation and channel names, the pixels' native type and the "rad:" attributes.
// --format opens with the named reader (e.g. "radiance") instead of OIIO's choice; --cache reads
// through an ImageCache instead of an ImageInput; --hint adds an open-time configuration hint
// (an int when VALUE is all digits, else a string) to the ImageInput's open.
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: oiio_pixels [--format NAME] [--cache] [--subimage N] "
                 "[--hint NAME=VALUE]... IMAGE OUT.f\n");
    return 2;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "oiio_pixels: %s\n", message.c_str());
    return 1;
}

// A JSON string; bytes outside printable ASCII are escaped as the code points of Latin-1, which
// keeps the output valid whatever a header holds.
std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            q += '\\';
            q += static_cast<char>(c);
        } else if (c < 0x20 || c >= 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            q += escaped;
        } else {
            q += static_cast<char>(c);
        }
    }
    return q + "\"";
}

// The spec's "rad:" attributes as a JSON object: strings, ints and floats, as lists when they
// hold more than one value.
std::string rad_attributes(const OIIO::ImageSpec& spec) {
    std::string out;
    for (const OIIO::ParamValue& p : spec.extra_attribs) {
        const std::string name = p.name().string();
        if (name.compare(0, 4, "rad:") != 0) continue;
        const OIIO::TypeDesc type = p.type();
        const int n = p.nvalues() * static_cast<int>(type.numelements()) * type.aggregate;
        std::string values;
        for (int i = 0; i < n; ++i) {
            std::string v;
            if (type.basetype == OIIO::TypeDesc::STRING)
                v = quoted(static_cast<const OIIO::ustring*>(p.data())[i].string());
            else if (type.basetype == OIIO::TypeDesc::FLOAT) {
                char number[32];
                std::snprintf(number, sizeof number, "%.9g",
                              double(static_cast<const float*>(p.data())[i]));
                v = number;
            } else if (type.basetype == OIIO::TypeDesc::INT)
                v = std::to_string(static_cast<const int*>(p.data())[i]);
            else v = "null";
            values += (i ? ", " : "") + v;
        }
        out += (out.empty() ? "" : ", ") + quoted(name) + ": " +
               (n == 1 ? values : "[" + values + "]");
    }
    return "{" + out + "}";
}

void add_hint(const std::string& hint, OIIO::ImageSpec* config) {
    const size_t eq = hint.find('=');
    const std::string name = hint.substr(0, eq);
    const std::string value = eq == std::string::npos ? "1" : hint.substr(eq + 1);
    const bool digits =
        !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
    if (digits) config->attribute(name, std::atoi(value.c_str()));
    else config->attribute(name, value);
}

// What the pixels are written as: 4 bytes each, float unless they are uint32.
OIIO::TypeDesc sample_type(const OIIO::ImageSpec& spec) {
    return spec.format == OIIO::TypeDesc::UINT32 ? OIIO::TypeDesc::UINT32 : OIIO::TypeDesc::FLOAT;
}

void report(const std::string& format, const OIIO::ImageSpec& spec) {
    std::string names;
    for (int c = 0; c < spec.nchannels; ++c)
        names += (c ? ", " : "") + quoted(spec.channel_name(c));
    std::printf(
        "{\"format\": %s, \"width\": %d, \"height\": %d, \"channels\": %d, "
        "\"orientation\": %d, \"names\": [%s], \"type\": %s, \"attributes\": %s}\n",
        quoted(format).c_str(), spec.width, spec.height, spec.nchannels,
        spec.get_int_attribute("Orientation", 1), names.c_str(),
        quoted(spec.format.c_str()).c_str(), rad_attributes(spec).c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::string format, image, out_path;
    bool cache = false;
    int subimage = 0;
    OIIO::ImageSpec config;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--format" && i + 1 < argc) format = argv[++i];
        else if (a == "--cache") cache = true;
        else if (a == "--subimage" && i + 1 < argc) subimage = std::atoi(argv[++i]);
        else if (a == "--hint" && i + 1 < argc) add_hint(argv[++i], &config);
        else if (image.empty()) image = a;
        else if (out_path.empty()) out_path = a;
        else return usage();
    }
    if (image.empty() || out_path.empty()) return usage();

    OIIO::ImageSpec spec;
    std::vector<float> pixels;
    std::string reader;
    if (cache) {
        auto ic = OIIO::ImageCache::create(false);  // a shared_ptr from OIIO 3.0
        const OIIO::ustring name(image);
        if (!ic->get_imagespec(name, spec, subimage)) return fail(ic->geterror());
        OIIO::ustring fileformat;
        ic->get_image_info(name, subimage, 0, OIIO::ustring("fileformat"), OIIO::TypeString,
                           &fileformat);
        reader = fileformat.string();
        pixels.resize(spec.image_pixels() * size_t(spec.nchannels));
        if (!ic->get_pixels(name, subimage, 0, spec.x, spec.x + spec.width, spec.y,
                            spec.y + spec.height, 0, 1, sample_type(spec), pixels.data()))
            return fail(ic->geterror());
        OIIO::ImageCache::destroy(ic);
    } else {
        auto in = OIIO::ImageInput::create(format.empty() ? image : format, false, &config);
        if (!in) return fail(OIIO::geterror());
        if (!in->open(image, spec, config)) return fail(in->geterror());
        if (subimage && !in->seek_subimage(subimage, 0))
            return fail("no subimage " + std::to_string(subimage) + ": " + in->geterror());
        spec = in->spec();
        reader = in->format_name();
        pixels.resize(spec.image_pixels() * size_t(spec.nchannels));
        if (!in->read_image(subimage, 0, 0, spec.nchannels, sample_type(spec), pixels.data()))
            return fail(in->geterror());
    }
    std::ofstream out(out_path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(pixels.data()),
              static_cast<std::streamsize>(pixels.size() * sizeof(float)));
    if (!out) return fail("cannot write " + out_path);
    report(reader, spec);
    return 0;
}
