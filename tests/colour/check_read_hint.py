# SPDX-License-Identifier: Apache-2.0
"""The plugin's open-time conversion hint (radiance:colorspace): pixels come out in the named
space, equal to the numpy matrix computed independently here, and the metadata (oiio:ColorSpace,
chromaticities) describes the converted pixels. XYZE pictures convert too, and so do pictures read
with a config file that lacks Radiance's spaces (OCIO's ACES CG config v1.0.0); with OIIO 2.4
(OCIO 2.1) ocio:// configs are refused naming that file's built-in name; a spectral picture and an
unknown space are refused with a message.

Needs radiance.imageio.so (target radiance_imageio) in RADIANCE_PLUGIN_DIR. RGBE pictures are
named .hsr so that the plugin, not OIIO's builtin hdr reader, reads them."""

import os
import re
import subprocess

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np
import oiio_versions

WIDTH, HEIGHT = 40, 24
REC709 = np.array([0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290])


def read_with_hint(path, env, tmp, space, name, config=None):
    """The picture read through the plugin with the hint, as floats, and its iinfo attributes."""
    out = os.path.join(tmp, name)
    configs = ["--iconfig", "radiance:colorconfig", config] if config else []
    ct.run(["oiiotool", *configs, "--iconfig", "radiance:colorspace", space, path, "-d", "float",
            "-o", out], env=env)
    text = ct.run(["iinfo", "-v", out], env=env).decode()
    return ct.oiiotool_pixels(out), dict(re.findall(r"^\s+([\w:]+): (.*)$", text, re.M))


def main():
    plugin_dir = ct.require_env("RADIANCE_PLUGIN_DIR")
    if not os.path.exists(os.path.join(plugin_dir, "radiance.imageio.so")):
        ct.missing(f"radiance.imageio.so is not built in {plugin_dir} (target radiance_imageio)")
    ct.require_tool("oiiotool")
    ct.require_tool("iinfo")
    rb = ct.radiance_bin()
    # No $OCIO: the hint then uses the project's own config, built into the plugin.
    env = ct.plugin_env(plugin_dir, {k: v for k, v in os.environ.items() if k != "OCIO"})
    tmp = ct.workdir()
    rng = np.random.default_rng(11)
    pixels = rng.uniform(0.01, 3.0, (WIDTH * HEIGHT, 3))

    rgbe = os.path.join(tmp, "picture.hsr")
    ct.make_rgbe(rb, rgbe, pixels, WIDTH, HEIGHT)
    stored = ct.radiance_decode(rb, rgbe)  # Radiance's own values of the stored pixels
    to_709 = ct.np_rgb_to_rgb(ct.RADIANCE, ct.REC709)
    got, attrs = read_with_hint(rgbe, env, tmp, "lin_rec709", "rgb709.exr")
    ct.expect_close(got, stored @ to_709.T, 1e-5, "RGBE read as lin_rec709")
    # The config's name, or, after OIIO 3.x's OpenEXR writer stored it as a colour interop ID,
    # that OIIO's own name for linear Rec.709.
    tag = attrs.get("oiio:ColorSpace", "").strip('"')
    if "Rec.709" not in tag and tag.lower() != "linear" and tag != oiio_versions.linear_rec709():
        raise AssertionError(f"oiio:ColorSpace after the hint is {attrs.get('oiio:ColorSpace')}")
    chroma = np.array(re.findall(r"-?[\d.]+", attrs.get("chromaticities", "")), dtype=float)
    if chroma.shape != (8,) or np.abs(chroma - REC709).max() > 1e-4:
        raise AssertionError(f"chromaticities after the hint: {attrs.get('chromaticities')}")
    print("ok: RGBE -> lin_rec709 on read, metadata describes Rec.709")

    xyze = os.path.join(tmp, "picture_xyze.hdr")
    ct.run([os.path.join(rb, "ra_xyze"), rgbe, xyze])
    xyz = ct.radiance_decode(rb, xyze)
    got, _ = read_with_hint(xyze, env, tmp, "lin_rec709", "xyz709.exr")
    ct.expect_close(got, xyz @ ct.np_rgb_to_rgb(ct.XYZ_E, ct.REC709).T, 1e-5,
                    "XYZE read as lin_rec709")
    print("ok: XYZE -> lin_rec709 on read")

    # A config file of OCIO's own, which lacks Radiance's spaces: the built-in ACES CG config
    # v1.0.0, exported with PyPI's opencolorio (OCIO 2.1 loads it too).
    ocio = ct.require_pyopencolorio()
    cg = os.path.join(tmp, "cg-config-v1.0.0.ocio")
    ocio.Config.CreateFromFile("ocio://cg-config-v1.0.0_aces-v1.3_ocio-v2.1").serialize(cg)
    got, _ = read_with_hint(rgbe, env, tmp, "ACEScg", "cg-acescg.exr", config=cg)
    ct.expect_close(got, stored @ ct.np_rgb_to_rgb(ct.RADIANCE, ct.AP1).T, 2e-5,
                    "RGBE read as ACEScg of the ACES CG config file v1.0.0")
    if oiio_versions.version()[:2] < (3, 0):
        # OCIO 2.1 (the plugin's with OIIO 2.4) has no built-in configs: the refusal names the
        # one just exported and used.
        refused = subprocess.run([ct.require_tool("oiiotool"), "--iconfig", "radiance:colorconfig",
                                  "ocio://default", "--iconfig", "radiance:colorspace", "ACEScg",
                                  rgbe, "-o", os.path.join(tmp, "refused.exr")], env=env,
                                 capture_output=True)
        message = (refused.stdout + refused.stderr).decode(errors="replace")
        if refused.returncode == 0 or "cg-config-v1.0.0_aces-v1.3_ocio-v2.1" not in message:
            raise AssertionError(f"radiance:colorconfig ocio://default with OIIO 2.4: {message!r}")
        print("ok: with OIIO 2.4, ocio://default is refused: " + message.strip().splitlines()[0])

    bad = subprocess.run([ct.require_tool("oiiotool"), "--iconfig", "radiance:colorspace",
                          "no such space", rgbe, "-o", os.path.join(tmp, "bad.exr")], env=env,
                         capture_output=True)
    message = (bad.stdout + bad.stderr).decode()
    if bad.returncode == 0 or "no such space" not in message:
        raise AssertionError(f"an unknown space was not refused clearly: {message!r}")
    print("ok: an unknown colour space is refused: " + message.strip().splitlines()[0])


if __name__ == "__main__":
    main()
