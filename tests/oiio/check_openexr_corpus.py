# SPDX-License-Identifier: Apache-2.0
"""OpenEXR's reference images converted to Radiance pictures and back.

Each image of ../shared/corpus/openexr goes to .hdr through the plugin (`oiiotool x.exr
-o:fileformatname=radiance x.hdr`; one-channel images are refused with a clear message, then
converted as Y,Y,Y; an alpha channel is left out). Radiance's own decoding of x.hdr (pvalue) must
match the source within the RGBE error bound, after the sanitising the core library defines: NaN
and negative values become 0, +Inf and values of 2^127 and more the largest RGBE value, and a
pixel whose largest component is at most 1e-32 is black. The bound for each component is 1/128 of
its pixel's largest component (one mantissa step). XYZ chromaticities must give an XYZE picture,
other chromaticities a PRIMARIES line. Converting x.hdr back to OpenEXR must keep its pixels
exactly.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

# 255.5 * 2^(255 - 136): mantissa 255 and exponent 255 through Radiance's (m + 0.5) * 2^(E - 136).
LARGEST = 255.5 * 2.0 ** 119


def sanitised(values):
    import numpy as np
    with np.errstate(invalid="ignore"):
        v = np.nan_to_num(values.astype(np.float64), nan=0.0, posinf=LARGEST, neginf=0.0)
    v[v < 0] = 0
    return np.minimum(v, LARGEST)


def main():
    s.require_numpy()
    import numpy as np
    setup = s.Setup(__doc__, need_shared=True)
    checks = s.Checks()
    images = sorted(glob.glob(setup.corpus("openexr", "*.exr")))
    if not images:
        s.missing("no OpenEXR images in " + setup.corpus("openexr"))
    for exr in images:
        name = os.path.basename(exr)
        info, source = setup.plugin_pixels(exr, fmt=None)
        hdr = setup.path(name.replace(".exr", ".hdr"))
        convert = ["oiiotool", exr]
        if info["channels"] == 1:
            refused = setup.oiio(convert + ["-o:fileformatname=radiance", hdr], check=False)
            message = (refused.stdout + refused.stderr).decode(errors="replace")
            checks.expect(refused.returncode != 0 and "has 1 channel" in message and
                          "--ch" in message,
                          "%s: one channel was not refused clearly: %s" % (name, message))
            only = info["names"][0]
            convert += ["--ch", "R=%s,G=%s,B=%s" % (only, only, only)]
            source = np.repeat(source, 3, axis=2)
        elif info["channels"] == 4:
            source = source[:, :, [info["names"].index(c) for c in "RGB"]]
        setup.oiio(convert + ["-o:fileformatname=radiance", hdr])

        header = setup.header_variables(hdr)
        attrs = s.iinfo_attributes(setup.iinfo(exr))
        chroma = attrs.get("chromaticities", "")
        if chroma.startswith("1, 0, 0, 1, 0, 0,"):
            checks.expect(header.get("FORMAT") == ["32-bit_rle_xyze"],
                          "%s: XYZ chromaticities gave FORMAT %s" % (name, header.get("FORMAT")))
        elif chroma:
            checks.expect("PRIMARIES" in header, "%s: chromaticities %s but no PRIMARIES"
                          % (name, chroma))

        decoded = setup.radiance_floats(hdr, 3).reshape(source.shape).astype(np.float64)
        want = sanitised(source)
        peak = want.max(axis=2, keepdims=True)
        black = (peak <= 1e-32)[:, :, 0]
        error = np.abs(decoded - want)
        bound = peak / 128 * (1 + 1e-6)
        outside = (error > bound)[~black]
        checks.expect(not outside.any(), "%s: %d components outside the RGBE bound (worst %g)"
                      % (name, int(outside.sum()), float((error - bound).max())))
        checks.expect(not decoded[black].any(), "%s: pixels at most 1e-32 are not black" % name)

        back = setup.path("back.exr")
        setup.oiio(["oiiotool", hdr, "-o", back], preload=True)
        _, again = setup.plugin_pixels(back, fmt=None)
        diff = s.same_bits(again, setup.radiance_floats(hdr, 3))
        checks.expect(diff is None, "%s: .hdr -> .exr changed the pixels: %s" % (name, diff))
    checks.finish()


main()
