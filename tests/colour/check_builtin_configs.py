# SPDX-License-Identifier: Apache-2.0
"""OpenColorIO's built-in configs inside an OIIO 3.x process (registered for builds whose OIIO is
2.5 or later; the wheels carry OCIO 2.4 or 2.5 inside libOpenImageIO, beside the Debian OCIO
2.1 that the plugin links).

- With no $OCIO, that OIIO uses ocio://default.
- The plugin's read hint radiance:colorspace=ACEScg converts with the plugin's own OCIO; the
  picture is then tagged ACEScg, a name the built-in configs know, and OIIO's own OCIO turns it
  into lin_rec709_scene with ocio://default and with the studio config: the result equals
  Radiance RGB -> linear Rec.709 computed here with numpy (Bradford, E to D65), so both OCIOs of
  the process agree on the colorimetry.
- ocio:// URIs given to the plugin's hint (radiance:colorconfig) or to radiance-io ocio-config
  --base are refused with a message that says why: the OCIO they use is older than 2.2.
"""

import os
import subprocess

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

WIDTH, HEIGHT = 24, 16
TOLERANCE = 1e-4  # the configs' matrices carry 7 to 10 digits; float32 pixels in between


def main():
    plugin_dir = ct.require_env("RADIANCE_PLUGIN_DIR")
    radiance_io = ct.require_env("RADIANCE_IO")
    oiiotool = ct.require_tool("oiiotool")
    rb = ct.radiance_bin()
    env = ct.plugin_env(plugin_dir, {k: v for k, v in os.environ.items() if k != "OCIO"})
    tmp = ct.workdir()

    info = ct.run([oiiotool, "--colorconfiginfo"], env=env).decode()
    if "ocio://default" not in info:
        raise AssertionError(f"OIIO without $OCIO does not use ocio://default:\n{info[:300]}")
    print("ok: " + " / ".join(info.splitlines()[:2]))

    rng = np.random.default_rng(17)
    pixels = rng.uniform(0.01, 3.0, (WIDTH * HEIGHT, 3))
    picture = os.path.join(tmp, "picture.hdr")
    ct.make_rgbe(rb, picture, pixels, WIDTH, HEIGHT)
    expected = ct.radiance_decode(rb, picture) @ ct.np_rgb_to_rgb(ct.RADIANCE, ct.REC709).T
    for config in ("ocio://default", "ocio://studio-config-latest"):
        out = os.path.join(tmp, "rec709.exr")
        ct.run([oiiotool, "--colorconfig", config, "--iconfig", "radiance:colorspace", "ACEScg",
                picture, "--tocolorspace", "lin_rec709_scene", "-d", "float", "-o", out], env=env)
        ct.expect_close(ct.oiiotool_pixels(out), expected, TOLERANCE,
                        f"hint ACEScg, then {config}'s ACEScg -> lin_rec709_scene")

    refused = subprocess.run([oiiotool, "--iconfig", "radiance:colorconfig", "ocio://default",
                              "--iconfig", "radiance:colorspace", "ACEScg", picture, "-o",
                              os.path.join(tmp, "refused.exr")], env=env, capture_output=True)
    message = (refused.stdout + refused.stderr).decode(errors="replace")
    if refused.returncode == 0 or "OpenColorIO 2.2" not in message:
        raise AssertionError(f"radiance:colorconfig ocio://default: {message!r}")
    print("ok: the hint with ocio://default is refused: " + message.strip().splitlines()[0])
    refused = subprocess.run([radiance_io, "ocio-config", "--base", "ocio://default", "-o",
                              os.path.join(tmp, "x.ocio")], capture_output=True)
    message = (refused.stdout + refused.stderr).decode(errors="replace")
    if refused.returncode == 0 or "OpenColorIO 2.2" not in message:
        raise AssertionError(f"radiance-io ocio-config --base ocio://default: {message!r}")
    print("ok: radiance-io --base ocio://default is refused: " + message.strip())


if __name__ == "__main__":
    main()
