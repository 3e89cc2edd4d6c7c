// SPDX-License-Identifier: Apache-2.0
#include "radiance_oiio/register_format.hpp"

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

OIIO_NAMESPACE_BEGIN
// Defined in plugin_exports.cpp, in radiance.imageio.so.
extern "C" {
extern int radiance_imageio_version;
const char* radiance_imageio_library_version();
ImageInput* radiance_input_imageio_create();
ImageOutput* radiance_output_imageio_create();
extern const char* radiance_input_extensions[];
extern const char* radiance_output_extensions[];
}
OIIO_NAMESPACE_END

namespace radiance_oiio {
namespace {

// The reader OIIO picks for an extension: a name without a dot is looked up as an extension
// (then as a format name), and nothing is opened.
std::string reader_of(const char* extension) {
    auto in = OIIO::ImageInput::create(extension);
    return in ? in->format_name() : std::string();
}

}  // namespace

bool register_format() {
    OIIO::declare_imageio_format(
        "radiance", OIIO::radiance_input_imageio_create, OIIO::radiance_input_extensions,
        OIIO::radiance_output_imageio_create, OIIO::radiance_output_extensions,
        OIIO::radiance_imageio_library_version());
    // OIIO declares its own formats lazily, when a lookup misses, and offers a file the plugin
    // refuses (a Softimage .pic, an OpenEXR named .hdr) only to the formats declared so far. A
    // lookup of a name no format has makes OIIO declare all of its own now, after this one, so
    // the plugin keeps Radiance's extensions and every other file still finds its reader.
    OIIO::ImageInput::create("radiance-oiio-catalogue-every-format");
    (void)OIIO::geterror();  // the miss's "could not find a format reader" is expected
    return reader_of("hdr") == "radiance" && reader_of("pic") == "radiance" &&
           reader_of("rgbe") == "radiance";
}

}  // namespace radiance_oiio

// For callers without C++ name mangling: the Python module (ctypes) and dlsym.
extern "C" __attribute__((visibility("default"))) int radiance_oiio_register_format() {
    return radiance_oiio::register_format() ? 1 : 0;
}
