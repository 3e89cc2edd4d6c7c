// SPDX-License-Identifier: Apache-2.0
#include "radiance_oiio/register_format.hpp"

#include <OpenImageIO/imageio.h>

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

void register_format() {
    OIIO::declare_imageio_format(
        "radiance", OIIO::radiance_input_imageio_create, OIIO::radiance_input_extensions,
        OIIO::radiance_output_imageio_create, OIIO::radiance_output_extensions,
        OIIO::radiance_imageio_library_version());
}

}  // namespace radiance_oiio
