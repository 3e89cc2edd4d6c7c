// SPDX-License-Identifier: Apache-2.0
// The symbols OpenImageIO looks up (dlsym) in radiance.imageio.so. Their names must start with
// the format name, "radiance", which is also the file name OIIO derives it from.
#include <OpenImageIO/imageio.h>

#include "plugin_factories.hpp"
#include "radiance/version.hpp"

OIIO_PLUGIN_NAMESPACE_BEGIN

OIIO_PLUGIN_EXPORTS_BEGIN

// OIIO closes a plugin silently unless this equals the OIIO_PLUGIN_VERSION it was built with.
OIIO_EXPORT int radiance_imageio_version = OIIO_PLUGIN_VERSION;

// Also names the OIIO it is built for, which `strings radiance.imageio.so` shows even when no OIIO
// loads the file.
#define RADIANCE_OIIO_STRINGIZE(x) #x
#define RADIANCE_OIIO_NUMBER(x) RADIANCE_OIIO_STRINGIZE(x)
OIIO_EXPORT const char* radiance_imageio_library_version() {
    return "radiance-oiio " RADIANCE_VERSION_STRING " (built for OpenImageIO " OIIO_VERSION_STRING
           ", plugin ABI " RADIANCE_OIIO_NUMBER(OIIO_PLUGIN_VERSION) ")";
}

OIIO_EXPORT ImageInput* radiance_input_imageio_create() {
    return radiance_plugin::create_radiance_input();
}

// Besides pictures: render layers (depth, normals, identifiers, z-buffers) and matrices. Any
// other name still opens when its content is one of these (valid_file).
OIIO_EXPORT const char* radiance_input_extensions[] = {
    "hdr", "pic", "rgbe", "xyze", "hsr", "dpt", "nrm", "idx", "zbf", "mtx", "smx", nullptr};

OIIO_EXPORT ImageOutput* radiance_output_imageio_create() {
    return radiance_plugin::create_radiance_output();
}

// Besides pictures: depth and normal maps.
OIIO_EXPORT const char* radiance_output_extensions[] = {"hdr", "pic", "rgbe", "xyze",
                                                        "hsr", "dpt", "nrm",  nullptr};

OIIO_PLUGIN_EXPORTS_END

OIIO_PLUGIN_NAMESPACE_END
