// SPDX-License-Identifier: Apache-2.0
// libradiance_oiio_preload.so: LD_PRELOAD it into OIIO's stock tools (oiiotool, iinfo, iconvert,
// idiff) so the "radiance" format is declared before OIIO catalogues its builtin hdr and
// softimage readers, and .hdr, .pic and .rgbe files come to this plugin.
//
// The constructor lives here and not in radiance.imageio.so: OIIO dlopens that file while holding
// its catalogue lock, and declaring a format from inside that dlopen would wait on the same lock.
#include "radiance_oiio/register_format.hpp"

namespace {

__attribute__((constructor)) void declare_radiance_format_first() {
    radiance_oiio::register_format();
}

}  // namespace
