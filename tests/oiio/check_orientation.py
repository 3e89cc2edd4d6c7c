# SPDX-License-Identifier: Apache-2.0
"""Orientation: pflip/protate outputs, read through the plugin and reoriented, equal the original.

Radiance's pflip and protate (without -c) reorder the stored scanlines and change the resolution
line so that the true image stays the same (pvalue's coordinates show it). Chained, they give all
eight orientations. For each, the stored raster read through the plugin must be a reordering of
the original's and, turned upright by its Orientation attribute (the EXIF rules, written here with
numpy), must equal the original render. The same must hold for `oiiotool --reorient`, except that OIIO before
3.2 swaps orientations 5 and 7 in reorient (OIIO issue #4661): there the check expects that swap,
so a fixed OIIO shows up as a failure to update. Writing a picture back through the plugin must
keep its resolution line.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402


def upright(stored, orientation):
    """The displayed image of a stored raster with this EXIF orientation."""
    import numpy as np
    return {
        1: lambda a: a,
        2: lambda a: a[:, ::-1],
        3: lambda a: a[::-1, ::-1],
        4: lambda a: a[::-1, :],
        5: lambda a: a.transpose(1, 0, 2),
        6: lambda a: np.rot90(a, -1),
        7: lambda a: a[::-1, ::-1].transpose(1, 0, 2),
        8: lambda a: np.rot90(a, 1),
    }[orientation](stored)


def main():
    s.require_numpy()
    import numpy as np
    setup = s.Setup(__doc__)
    checks = s.Checks()
    render = setup.render()
    _, original = setup.plugin_pixels(render)

    def radiance(name, *steps):
        src = render
        for i, step in enumerate(steps):
            dst = setup.path("%s_%d.hdr" % (name, i))
            setup.radiance_to(step + [src], dst)
            src = dst
        return src

    variants = [
        render,
        radiance("h", ["pflip", "-h"]),
        radiance("v", ["pflip", "-v"]),
        radiance("hv", ["pflip", "-h", "-v"]),
        radiance("cw", ["protate"]),
        radiance("ccw", ["protate", "-r"]),
        radiance("cwh", ["protate"], ["pflip", "-h"]),
        radiance("cwv", ["protate"], ["pflip", "-v"]),
    ]
    reorient_swaps = setup.oiio_version[:2] < (3, 2)
    seen = set()
    for path in variants:
        info, stored = setup.plugin_pixels(path)
        o = info["orientation"]
        seen.add(o)
        expected = original
        checks.expect(path == render or not np.array_equal(stored, original),
                      "%s: the stored raster was not reordered" % path)
        shown = upright(stored, o)
        checks.expect(shown.shape == expected.shape and np.array_equal(shown, expected),
                      "%s (Orientation %d, %s): upright raster differs from the original's"
                      % (path, o, setup.resolution_line(path)))

        exr = setup.path("reoriented.exr")
        setup.oiio(["oiiotool", path, "--reorient", "-o", exr], preload=True)
        _, reoriented = setup.plugin_pixels(exr, fmt=None)
        want = expected
        if reorient_swaps and o in (5, 7):
            want = upright(stored, 12 - o)
        checks.expect(reoriented.shape == want.shape and np.array_equal(reoriented, want),
                      "%s: oiiotool --reorient of Orientation %d" % (path, o))

        back = setup.path("back.hdr")
        setup.oiio(["oiiotool", path, "-o", back], preload=True)
        checks.expect(setup.resolution_line(back) == setup.resolution_line(path),
                      "%s: written back with resolution %s, not %s"
                      % (path, setup.resolution_line(back), setup.resolution_line(path)))
    checks.expect(seen == set(range(1, 9)), "orientations covered: %s" % sorted(seen))
    checks.finish()


main()
