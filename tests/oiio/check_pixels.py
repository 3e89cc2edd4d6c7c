# SPDX-License-Identifier: Apache-2.0
"""Pixels read through the plugin equal Radiance's own decoding, bit for bit.

Every picture of the shared corpus (real files and those written by Radiance's tools), renders
made here (RGB, XYZ, after pfilt) and their flipped and rotated versions: the stored raster that
oiio_pixels reads through OIIO must equal `pvalue -h -H -df` (for spectral pictures, which pvalue
turns into RGB, rmtxop -ff in the plugin's documented unit: divided by the wavelength range). A few are also read through an ImageCache.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402


def pictures(setup):
    found = setup.corpus_pictures()
    if not found:
        print("note: no shared corpus; checking renders only")
    render = setup.render()
    found.append(render)
    found.append(setup.render("xyz.hdr", ["-pXYZ"]))
    found.append(setup.radiance_to(["pfilt", "-e", "2", "-1", render], setup.path("pfilt.hdr")))
    for name, cmd in (("flip_h", ["pflip", "-h"]), ("flip_v", ["pflip", "-v"]),
                      ("rot_cw", ["protate"]), ("rot_ccw", ["protate", "-r"])):
        found.append(setup.radiance_to(cmd + [render], setup.path(name + ".hdr")))
    return found


def main():
    s.require_numpy()
    setup = s.Setup(__doc__)
    checks = s.Checks()
    for picture in pictures(setup):
        info, pixels = setup.plugin_pixels(picture)
        reference = setup.radiance_floats(picture, info["channels"])
        diff = s.same_as_radiance(pixels, reference)
        checks.expect(info["format"] == "radiance", "%s read by %s" % (picture, info["format"]))
        checks.expect(diff is None, "%s: plugin vs Radiance: %s" % (picture, diff))
    for picture in (setup.render(), setup.path("rot_cw.hdr")):
        # An ImageCache picks its reader by extension, so the preload library must claim .hdr.
        info, pixels = setup.plugin_pixels(picture, fmt=None, cache=True, preload=True)
        reference = setup.radiance_floats(picture, info["channels"])
        checks.expect(info["format"] == "radiance", "%s cached by %s" % (picture, info["format"]))
        diff = s.same_as_radiance(pixels, reference)
        checks.expect(diff is None, "%s through ImageCache: %s" % (picture, diff))
    checks.finish()


main()
