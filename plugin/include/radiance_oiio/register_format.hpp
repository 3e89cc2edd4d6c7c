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
// Every other file OIIO can read (a Softimage .pic, an OpenEXR, TIFF or PNG named .hdr) still
// opens with the reader it would have had without this call: register_format() makes OIIO
// declare all its own formats right after "radiance", so a file the plugin refuses goes on to
// them, whether it is the process's first file or a later one.
//
// Returns true when the plugin now reads .hdr, .pic and .rgbe. False means OIIO had declared its
// formats before the call (some image was opened or created first): first declarations stay, so
// OIIO's builtin readers keep those extensions, while .xyze, .hsr and .pic output still come here.
// Never call it from a static constructor of radiance.imageio.so itself: OIIO dlopens plugins
// while holding the lock declare_imageio_format needs.
#pragma once

namespace radiance_oiio {

bool register_format();

}  // namespace radiance_oiio
