# SPDX-License-Identifier: Apache-2.0
"""Conversions through oiiotool and the shipped config against matrices computed here with numpy
from the chromaticities (written apart from the C++ generator), within 1e-5 relative."""

import os

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

TOLERANCE = 1e-5


def main():
    config = ct.require_env("RADIANCE_SHIPPED_OCIO")
    radiance_io = ct.require_env("RADIANCE_IO")
    ct.require_tool("oiiotool")
    tmp = ct.workdir()
    rng = np.random.default_rng(6)
    pixels = np.vstack([np.eye(3), np.ones((1, 3)), rng.uniform(0.01, 4.0, (40, 3))])

    def check(source, target, matrix, what=None):
        ct.expect_close(ct.oiiotool_convert(config, pixels, source, target, tmp),
                        pixels @ matrix.T, TOLERANCE, what or f"{source} -> {target}")

    rad_to_709 = ct.np_rgb_to_rgb(ct.RADIANCE, ct.REC709)
    check("Radiance RGB", "Linear Rec.709 (sRGB)", rad_to_709)
    # The names the plugin tags with, and the usual aliases, resolve to the same spaces.
    check("radiance_rgb", "linear", rad_to_709)
    check("Radiance RGB", "lin_rec709", rad_to_709)
    check("Radiance RGB", "lin_srgb", rad_to_709)
    check("Radiance RGB", "lin_rec709_scene", rad_to_709)
    check("Radiance XYZ", "linear", ct.np_rgb_to_rgb(ct.XYZ_E, ct.REC709))
    check("Radiance RGB", "Radiance XYZ", ct.np_rgb_to_xyz(ct.RADIANCE),
          "Radiance RGB -> Radiance XYZ is ra_xyze's matrix (both have white E)")
    check("Radiance RGB", "lin_ciexyzd65_scene", ct.np_to_xyz_d65(ct.RADIANCE))
    check("Radiance RGB", "ACEScg", ct.np_rgb_to_rgb(ct.RADIANCE, ct.AP1))
    check("Radiance RGB", "ACES2065-1", ct.np_rgb_to_rgb(ct.RADIANCE, ct.AP0))
    check("linear", "ACEScg", ct.np_rgb_to_rgb(ct.REC709, ct.AP1))
    # Radiance's white stays neutral: R = G = B in Radiance RGB is R = G = B in Rec.709.
    white = ct.oiiotool_convert(config, np.ones((1, 3)), "Radiance RGB", "linear", tmp)
    ct.expect_close(white, np.ones((1, 3)), 1e-6, "Radiance white -> Rec.709 white")

    # The sRGB-encoded space (pixels whose Rec.709 values lie on the curve's power segment).
    bright = pixels[(pixels @ rad_to_709.T).min(axis=1) > 0.004]
    ct.expect_close(ct.oiiotool_convert(config, bright, "Radiance RGB", "sRGB", tmp),
                    ct.srgb_encode(bright @ rad_to_709.T), TOLERANCE, "Radiance RGB -> sRGB")

    # A generated space for other PRIMARIES, added by radiance-io ocio-config.
    primaries = ((0.70, 0.28), (0.21, 0.71), (0.14, 0.05), (0.3457, 0.3585))
    flat = [str(v) for xy in primaries for v in xy]
    name = ct.run([radiance_io, "colourspace", *flat]).decode().splitlines()[0].split(": ", 1)[1]
    assert name.startswith("radiance_rgb_"), name
    extended = os.path.join(tmp, "generated.ocio")
    ct.run([radiance_io, "ocio-config", "--add-primaries", *flat, "-o", extended])
    ct.expect_close(ct.oiiotool_convert(extended, pixels, name, "linear", tmp),
                    pixels @ ct.np_rgb_to_rgb(primaries, ct.REC709).T, TOLERANCE,
                    f"{name} -> linear")
    print("all conversions agree")


if __name__ == "__main__":
    main()
