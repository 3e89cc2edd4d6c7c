# SPDX-License-Identifier: Apache-2.0
"""`.hdr -> .exr -> .hdr` through oiiotool keeps the header and the pixels.

For every corpus picture and a few renders (RGB, XYZ, pixel aspect, pfilt's EXPOSURE, a rotated
one): `oiiotool in -o mid.exr` (the preload library makes the plugin read .hdr/.pic), then
`oiiotool mid.exr -o:fileformatname=radiance back.hdr` (only OIIO_LIBRARY_PATH, the documented
way to pick this writer). getinfo must show the same header lines apart from FORMAT's position
and the identification line (so the same VIEW, PRIMARIES, EXPOSURE, PIXASPECT, CAPDATE, SOFTWARE
and history), getinfo -d the same resolution line, and Radiance must decode the pixels that
Radiance itself writes for the decoded values (`pvalue -r` of `pvalue -df`). Those are the
original pixels except where a file holds bytes Radiance's encoder never makes (a pixel whose
largest mantissa is below 128, as in edge/rand.hdr) or a pixel of at most 1e-32, written black.
Spectral pictures, which pvalue cannot write, must come back bit for bit.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402


def pictures(setup):
    found = setup.corpus_pictures()
    render = setup.render()
    found += [render, setup.render("xyz.hdr", ["-pXYZ"]), setup.render("aspect.hdr", ["-pa", 0]),
              setup.radiance_to(["pfilt", "-e", "2", "-1", render], setup.path("pfilt.hdr")),
              setup.radiance_to(["protate", render], setup.path("rotated.hdr"))]
    return found


def header_text_lines(setup, picture):
    return [l for l in setup.getinfo(picture)
            if not l.startswith("FORMAT=") and not l.startswith("#?")]


def radiance_reencoded(setup, picture, floats):
    """Radiance's decoding of what Radiance's encoder makes of these values."""
    scanlines, length = scanline_shape(setup.resolution_line(picture))
    raw = setup.path("decoded.f")
    floats.astype("<f4").tofile(raw)
    again = setup.radiance_to(["pvalue", "-r", "-h", "-H", "-df", "-y", scanlines, "+x", length,
                               raw], setup.path("reencoded.hdr"))
    return setup.radiance_floats(again, 3)


def scanline_shape(resolution_line):
    """(scanline count, scanline length) of a resolution line such as "-Y 24 +X 32"."""
    words = resolution_line.split()
    return int(words[1]), int(words[3])


def product(values):
    p = 1.0
    for v in values:
        p *= float(v)
    return p


def main():
    s.require_numpy()
    setup = s.Setup(__doc__)
    checks = s.Checks()
    mid = setup.path("mid.exr")
    back = setup.path("back.hdr")
    for picture in pictures(setup):
        for f in (mid, back):
            if os.path.exists(f):
                os.remove(f)
        setup.oiio(["oiiotool", picture, "-o", mid], preload=True)
        setup.oiio(["oiiotool", mid, "-o:fileformatname=radiance", back])
        name = os.path.basename(picture)
        before, after = setup.header_variables(picture), setup.header_variables(back)
        for var in ("VIEW", "PRIMARIES", "CAPDATE", "GMT", "SOFTWARE", "LATLONG", "FRAME",
                    "NCOMP", "WAVELENGTH_SPLITS"):
            checks.expect(before.get(var) == after.get(var), "%s: %s %r became %r"
                          % (name, var, before.get(var), after.get(var)))
        for var in ("EXPOSURE", "PIXASPECT"):
            a, b = product(before.get(var, [])), product(after.get(var, []))
            checks.expect(math.isclose(a, b, rel_tol=1e-6),
                          "%s: %s product %g became %g" % (name, var, a, b))
        checks.expect(header_text_lines(setup, picture) == header_text_lines(setup, back),
                      "%s: header lines differ:\n  %r\n  %r" % (
                          name, header_text_lines(setup, picture), header_text_lines(setup, back)))
        checks.expect(setup.resolution_line(picture) == setup.resolution_line(back),
                      "%s: resolution %r became %r" % (name, setup.resolution_line(picture),
                                                       setup.resolution_line(back)))
        channels = int(before.get("NCOMP", ["3"])[-1])
        expected = setup.radiance_floats(picture, channels)
        if channels == 3:
            expected = radiance_reencoded(setup, picture, expected)
        diff = s.same_bits(setup.radiance_floats(back, channels), expected)
        checks.expect(diff is None, "%s: pixels after the round trip: %s" % (name, diff))
    checks.finish()


main()
