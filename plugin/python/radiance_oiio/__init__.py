# SPDX-License-Identifier: Apache-2.0
"""Make OpenImageIO's Python module read and write Radiance pictures with the radiance plugin.

    import radiance_oiio          # first, before any image is opened
    import OpenImageIO as oiio
    oiio.ImageBuf("render.hdr")   # read by the "radiance" plugin: RGBE, XYZE or spectral

Importing it loads libradiance_oiio.so (the one built for this OpenImageIO, found beside this
package's folder) and declares the "radiance" format before OpenImageIO declares its own, so the
plugin reads and writes .hdr, .pic, .rgbe, .xyze and .hsr from then on, while every other file
(a Softimage .pic, an OpenEXR named .hdr, ...) keeps the reader OpenImageIO gives it.

Imported after OpenImageIO has opened or created an image, it is too late for the extensions
OpenImageIO's builtin readers own: they keep .hdr, .rgbe and .pic input (XYZE and spectral .hdr
files then fail in ImageBuf and ImageCache on OpenImageIO 3.x), the import warns
(RuntimeWarning), and `claimed` is False. .xyze and .hsr files and .pic output still come here.
"""
import ctypes
import os
import warnings

import OpenImageIO as _oiio

from ._build import OIIO_VERSION

# The plugin library, built for one OpenImageIO minor version, must use the libraries the
# OpenImageIO module has already loaded; a library of another version would bring a second,
# separate OpenImageIO into the process.
_built_for = OIIO_VERSION.split(".")[:2]
_running = _oiio.VERSION_STRING.split(".")[:2]
if _built_for != _running:
    raise ImportError("radiance_oiio here is built for OpenImageIO %s, but this Python's "
                      "OpenImageIO module is %s: use the radiance-oiio build for %s"
                      % (OIIO_VERSION, _oiio.VERSION_STRING, ".".join(_running)))

library = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "libradiance_oiio.so")
_lib = ctypes.CDLL(library)
_lib.radiance_oiio_register_format.restype = ctypes.c_int

claimed = bool(_lib.radiance_oiio_register_format())
if not claimed:
    warnings.warn("radiance_oiio was imported after OpenImageIO had opened an image: OpenImageIO's "
                  "own readers keep .hdr, .rgbe and .pic; import radiance_oiio first",
                  RuntimeWarning, stacklevel=2)
