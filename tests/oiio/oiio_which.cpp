// SPDX-License-Identifier: Apache-2.0
// oiio_which: which OpenImageIO reader a C++ program gets for each file, in one process.
//
//   oiio_which [--register] [--cache] FILE...
//
// Prints one line per file, in order: the format name of the reader that opened it, or "error: "
// and OIIO's message. --register calls radiance_oiio::register_format() first thing, as a
// program would; --cache asks an ImageCache (ImageInput::create without opening, then open)
// instead of ImageInput::open.
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>
#include <vector>

#include "radiance_oiio/register_format.hpp"

namespace {

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n') c = ' ';
    return s;
}

std::string through_input(const std::string& file) {
    auto in = OIIO::ImageInput::open(file);
    if (!in) return "error: " + one_line(OIIO::geterror());
    return in->format_name();
}

template <class Cache>
std::string through_cache(Cache& cache, const std::string& file) {
    OIIO::ustring format;
    if (!cache->get_image_info(OIIO::ustring(file), 0, 0, OIIO::ustring("fileformat"),
                               OIIO::TypeString, &format))
        return "error: " + one_line(cache->geterror());
    return format.string();
}

}  // namespace

int main(int argc, char** argv) {
    bool cache = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--register") radiance_oiio::register_format();
        else if (a == "--cache") cache = true;
        else files.push_back(a);
    }
    if (files.empty()) {
        std::fprintf(stderr, "usage: oiio_which [--register] [--cache] FILE...\n");
        return 2;
    }
    auto ic = OIIO::ImageCache::create(false);  // a shared_ptr from OIIO 3.0
    for (const std::string& file : files)
        std::printf("%s\n", (cache ? through_cache(ic, file) : through_input(file)).c_str());
    OIIO::ImageCache::destroy(ic);
    return 0;
}
