# SPDX-License-Identifier: Apache-2.0
"""The plugin's colour tags with the shipped config: an XYZE picture converted to Rec.709 matches
converting its RGBE original, and chromaticities survive a round trip through OpenEXR.

Needs radiance.imageio.so (target radiance_imageio) in RADIANCE_PLUGIN_DIR. RGBE pictures are
named .hsr here so that the plugin, not OIIO's builtin hdr reader, reads them; XYZE .hdr files
reach the plugin because OIIO 2.4's builtin reader refuses XYZE (on 2.5 and later, which claim
them, through the preload library: colour_tools.plugin_env)."""

import os
import re

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

WIDTH, HEIGHT = 48, 32
FLOAT_SLACK = 1e-6


def attributes(path, env):
    text = ct.run(["iinfo", "-v", path], env=env).decode()
    return dict(re.findall(r"^\s+([\w:]+): (.*)$", text, re.M))


def expect_tag(path, env, expected):
    tag = attributes(path, env).get("oiio:ColorSpace", "").strip('"')
    if tag != expected:
        raise AssertionError(f"{path}: oiio:ColorSpace is {tag!r}, expected {expected!r}")
    print(f"ok: {os.path.basename(path)} is tagged {expected!r}")


def header_primaries(rb, path):
    text = ct.run([os.path.join(rb, "getinfo"), path]).decode()
    found = re.findall(r"PRIMARIES=\s*(.*)", text)
    if not found:
        raise AssertionError(f"{path} has no PRIMARIES line:\n{text}")
    return np.array(found[-1].split(), dtype=np.float64)


def main():
    plugin_dir = ct.require_env("RADIANCE_PLUGIN_DIR")
    if not os.path.exists(os.path.join(plugin_dir, "radiance.imageio.so")):
        ct.missing(f"radiance.imageio.so is not built in {plugin_dir} (target radiance_imageio)")
    config = ct.require_env("RADIANCE_SHIPPED_OCIO")
    ct.require_tool("oiiotool")
    ct.require_tool("iinfo")
    rb = ct.radiance_bin()
    env = ct.plugin_env(plugin_dir)
    tmp = ct.workdir()
    rng = np.random.default_rng(5)
    pixels = rng.uniform(0.02, 2.0, (WIDTH * HEIGHT, 3))

    rgbe = os.path.join(tmp, "original.hsr")
    xyze = os.path.join(tmp, "converted.hdr")
    ct.make_rgbe(rb, rgbe, pixels, WIDTH, HEIGHT)
    ct.run([os.path.join(rb, "ra_xyze"), rgbe, xyze])
    expect_tag(rgbe, env, "Radiance RGB")
    expect_tag(xyze, env, "Radiance XYZ")

    # Each picture converted to Rec.709 by its own tag (--tocolorspace).
    def to_rec709(path, name):
        out = os.path.join(tmp, name)
        ct.run(["oiiotool", "--colorconfig", config, path, "--tocolorspace", "linear", "-o", out],
               env=env)
        return ct.oiiotool_pixels(out)

    from_rgbe = to_rec709(rgbe, "from-rgbe.exr")
    from_xyze = to_rec709(xyze, "from-xyze.exr")
    rgb = ct.radiance_decode(rb, rgbe)
    ct.expect_close(from_rgbe, rgb @ ct.np_rgb_to_rgb(ct.RADIANCE, ct.REC709).T, 1e-5,
                    "RGBE picture -> Rec.709 through its tag")
    # The XYZE picture holds the RGBE one's XYZ rounded to 8-bit mantissas: each value is within
    # half a step of the exact XYZ, so the Rec.709 results may differ by |M| times half a step.
    xyz = ct.radiance_decode(rb, xyze)
    step = 2.0 ** (np.floor(np.log2(xyz.max(axis=1, keepdims=True))) - 7)
    xyz_to_709 = ct.np_rgb_to_rgb(ct.XYZ_E, ct.REC709)
    bound = (np.abs(xyz_to_709).sum(axis=1)[None, :] * step / 2
             + FLOAT_SLACK * np.abs(from_rgbe).max(axis=1, keepdims=True))
    worst = (np.abs(from_xyze - from_rgbe) / bound).max()
    if not worst <= 1.0:
        raise AssertionError(f"XYZE and RGBE conversions differ beyond XYZE's rounding "
                             f"({worst:.3g} of the bound)")
    print(f"ok: XYZE -> Rec.709 matches RGBE -> Rec.709 within XYZE's rounding "
          f"({worst:.2f} of the bound)")

    # Chromaticities through OpenEXR and back.
    primaries = "0.68 0.32 0.265 0.69 0.15 0.06 0.3127 0.329"
    tagged = os.path.join(tmp, "p3.hsr")
    ct.make_rgbe(rb, tagged, pixels, WIDTH, HEIGHT, [f"PRIMARIES= {primaries}"])
    expect_tag(tagged, env, "radiance_rgb_0.68_0.32_0.265_0.69_0.15_0.06_0.3127_0.329")
    for source, expected in ((tagged, primaries), (xyze, "1 0 0 1 0 0 0.333333 0.333333")):
        exr = source + ".exr"
        back = source + ".back.hsr"
        ct.run(["oiiotool", source, "-o", exr], env=env)
        stored = attributes(exr, env).get("chromaticities", "")
        values = np.array(re.findall(r"-?[\d.]+(?:e-?\d+)?", stored), dtype=np.float64)
        want = np.array(expected.split(), dtype=np.float64)
        if values.shape != (8,) or np.abs(values - want).max() > 1e-5:
            raise AssertionError(f"{exr}: chromaticities {stored!r}, expected {expected}")
        ct.run(["oiiotool", exr, "-o", back], env=env)
        if source == xyze:
            # The XYZ set means XYZE, which Radiance writes without PRIMARIES.
            if "FORMAT=32-bit_rle_xyze" not in ct.run([os.path.join(rb, "getinfo"), back]).decode():
                raise AssertionError(f"{back} is not XYZE")
        elif np.abs(header_primaries(rb, back) - want).max() > 1e-4:
            raise AssertionError(f"{back}: PRIMARIES {header_primaries(rb, back)}, "
                                 f"expected {expected}")
        print(f"ok: chromaticities {expected} survive {os.path.basename(source)} -> EXR -> .hsr")


if __name__ == "__main__":
    main()
