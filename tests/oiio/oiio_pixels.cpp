// SPDX-License-Identifier: Apache-2.0
// oiio_pixels: read an image through OpenImageIO and write its float pixels, for the Python checks.
//
//   oiio_pixels [--format NAME] [--cache] [--subimage N] IMAGE OUT.f
//
// Writes the stored raster as little-endian float32 (all channels, rows top to bottom) to OUT.f
// and prints one line of JSON: the reader's format name, width, height, channels, Orientation and
// channel names.
// --format opens with the named reader (e.g. "radiance") instead of OIIO's choice; --cache reads
// through an ImageCache instead of an ImageInput.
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
                 "usage: oiio_pixels [--format NAME] [--cache] [--subimage N] IMAGE OUT.f\n");
    return 2;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "oiio_pixels: %s\n", message.c_str());
    return 1;
}

// Names here are channel and format names: printable, so only quotes and backslashes need care.
std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

void report(const std::string& format, const OIIO::ImageSpec& spec) {
    std::string names;
    for (int c = 0; c < spec.nchannels; ++c)
        names += (c ? ", " : "") + quoted(spec.channel_name(c));
    std::printf(
        "{\"format\": %s, \"width\": %d, \"height\": %d, \"channels\": %d, "
        "\"orientation\": %d, \"names\": [%s]}\n",
        quoted(format).c_str(), spec.width, spec.height, spec.nchannels,
        spec.get_int_attribute("Orientation", 1), names.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::string format, image, out_path;
    bool cache = false;
    int subimage = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--format" && i + 1 < argc) format = argv[++i];
        else if (a == "--cache") cache = true;
        else if (a == "--subimage" && i + 1 < argc) subimage = std::atoi(argv[++i]);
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
                            spec.y + spec.height, 0, 1, OIIO::TypeDesc::FLOAT, pixels.data()))
            return fail(ic->geterror());
        OIIO::ImageCache::destroy(ic);
    } else {
        auto in = OIIO::ImageInput::create(format.empty() ? image : format);
        if (!in) return fail(OIIO::geterror());
        if (!in->open(image, spec)) return fail(in->geterror());
        if (subimage && !in->seek_subimage(subimage, 0))
            return fail("no subimage " + std::to_string(subimage) + ": " + in->geterror());
        spec = in->spec();
        reader = in->format_name();
        pixels.resize(spec.image_pixels() * size_t(spec.nchannels));
        if (!in->read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
            return fail(in->geterror());
    }
    std::ofstream out(out_path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(pixels.data()),
              static_cast<std::streamsize>(pixels.size() * sizeof(float)));
    if (!out) return fail("cannot write " + out_path);
    report(reader, spec);
    return 0;
}
