// SPDX-License-Identifier: Apache-2.0
// Make OpenImageIO read and write Radiance pictures with this project's plugin.
//
// OIIO declares its builtin readers before any plugin, and the first format to claim an extension
// keeps it, so without this call OIIO's own "hdr" reader takes .hdr and .rgbe files and its
// "softimage" reader takes .pic. Calling register_format() before the program's first use of
// OIIO's image I/O declares the "radiance" format first; it then owns hdr, pic, rgbe, xyze and hsr
// for reading and writing:
//
//     #include <radiance_oiio/register_format.hpp>
//     int main() { radiance_oiio::register_format(); ... }
//
// Link with the radiance_oiio library (libradiance_oiio.so, which loads radiance.imageio.so).
// Called later, after OIIO has catalogued its formats, it changes nothing for the extensions the
// builtins own (OIIO keeps first declarations), and the extensions nobody else claims still work.
// Never call it from a static constructor of radiance.imageio.so itself: OIIO dlopens plugins
// while holding the lock declare_imageio_format needs.
#pragma once

namespace radiance_oiio {

void register_format();

}  // namespace radiance_oiio
