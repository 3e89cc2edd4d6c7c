# SPDX-License-Identifier: Apache-2.0
"""The plugin's read hint with OpenColorIO's built-in configs, in OIIO 3.x processes (registered
for builds whose OIIO is 3.0 or later; the wheels carry OCIO 2.4 or 2.5 inside libOpenImageIO, and
the plugin built for them converts through OIIO's ColorConfig, with that OCIO).

- With no $OCIO, that OIIO uses ocio://default.
- radiance:colorconfig=ocio://default (and ocio://studio-config-latest) with radiance:colorspace
  ACEScg or lin_rec709_scene, in oiiotool: RGBE and XYZE pixels equal (a) numpy's matrices from
  the published primaries (Bradford, white to D65) and (b) PyPI's opencolorio (another OCIO, in
  this test's process) applying the same built-in config from CIE XYZ-D65, where numpy puts the
  picture's pixels, to the target. oiio:ColorSpace and chromaticities describe the target.
- In a Python process with that OIIO's module (import radiance_oiio), the hint gives the same
  pixels, and the process maps no OpenColorIO library at all: the plugin names none (readelf), so
  Debian's 2.1 does not come in beside the one inside libOpenImageIO.
- An unknown config is refused with a message naming it.
"""

import os
import re
import subprocess
import sys

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

WIDTH, HEIGHT = 24, 16
TOLERANCE = 2e-5  # the configs' matrices carry 7 to 10 digits; float32 pixels in between
CONFIGS = ("ocio://default", "ocio://studio-config-latest")
TARGETS = {"ACEScg": ct.AP1, "lin_rec709_scene": ct.REC709}

PROBE = r"""
import sys
import numpy as np
import OpenImageIO as oiio
import radiance_oiio
path, config, space, out = sys.argv[1:5]
hints = oiio.ImageSpec()
hints.attribute("radiance:colorconfig", config)
hints.attribute("radiance:colorspace", space)
image = oiio.ImageInput.open(path, hints)
if not image:
    sys.exit("open failed: " + oiio.geterror())
np.asarray(image.read_image(oiio.FLOAT), dtype="<f4").tofile(out)
print("reader", image.format_name())
image.close()
with open("/proc/self/maps") as maps:
    libraries = sorted({line.split()[-1] for line in maps if ".so" in line})
print("plugin", any(l.endswith("radiance.imageio.so") for l in libraries))
print("ocio", [l for l in libraries if "OpenColorIO" in l])
"""


def pyocio_reference(ocio, config, xyz_d65, target):
    """PyPI's OpenColorIO: the config's own lin_ciexyzd65_scene -> target on these pixels."""
    processor = ocio.Config.CreateFromFile(config).getProcessor("lin_ciexyzd65_scene", target)
    pixels = np.ascontiguousarray(xyz_d65, dtype=np.float32)
    processor.getDefaultCPUProcessor().applyRGB(pixels)
    return pixels.astype(np.float64)


def hint_read(oiiotool, env, picture, config, space, out):
    """The pixels read with the hint, and the attributes of the image as the plugin gave it (not
    after OpenEXR, whose reader has its own ideas of oiio:ColorSpace)."""
    text = ct.run([oiiotool, "--iconfig", "radiance:colorconfig", config, "--iconfig",
                   "radiance:colorspace", space, "-i", picture, "--printinfo:verbose=1", "-d",
                   "float", "-o", out], env=env).decode()
    return ct.oiiotool_pixels(out), dict(re.findall(r"^\s+([\w:]+): (.*)$", text, re.M))


def main():
    plugin_dir = ct.require_env("RADIANCE_PLUGIN_DIR")
    oiiotool = ct.require_tool("oiiotool")
    ocio = ct.require_pyopencolorio()
    rb = ct.radiance_bin()
    env = ct.plugin_env(plugin_dir, {k: v for k, v in os.environ.items() if k != "OCIO"})
    tmp = ct.workdir()

    info = ct.run([oiiotool, "--colorconfiginfo"], env=env).decode()
    if "ocio://default" not in info:
        raise AssertionError(f"OIIO without $OCIO does not use ocio://default:\n{info[:300]}")
    print("ok: " + " / ".join(info.splitlines()[:2]))

    rng = np.random.default_rng(17)
    pixels = rng.uniform(0.01, 3.0, (WIDTH * HEIGHT, 3))
    rgbe = os.path.join(tmp, "picture.hdr")
    ct.make_rgbe(rb, rgbe, pixels, WIDTH, HEIGHT)
    xyze = os.path.join(tmp, "picture_xyze.hdr")
    ct.run([os.path.join(rb, "ra_xyze"), rgbe, xyze])
    pictures = {"RGBE": (rgbe, ct.RADIANCE), "XYZE": (xyze, ct.XYZ_E)}

    for config in CONFIGS:
        for kind, (picture, space) in pictures.items():
            stored = ct.radiance_decode(rb, picture)
            for target, primaries in TARGETS.items():
                got, attrs = hint_read(oiiotool, env, picture, config, target,
                                       os.path.join(tmp, "out.exr"))
                what = f"{kind} with the hint {target} in {config}"
                ct.expect_close(got, stored @ ct.np_rgb_to_rgb(space, primaries).T, TOLERANCE,
                                what + ", against numpy")
                xyz_d65 = stored @ ct.np_to_xyz_d65(space).T
                ct.expect_close(got, pyocio_reference(ocio, config, xyz_d65, target), TOLERANCE,
                                what + ", against PyPI's OpenColorIO " + ocio.GetVersion())
                canonical = ocio.Config.CreateFromFile(config).getCanonicalName(target)
                tag = attrs.get("oiio:ColorSpace", "").strip('"')
                if tag != canonical:
                    raise AssertionError(f"{what}: oiio:ColorSpace is {tag!r}, not {canonical!r}")
                chroma = np.array(re.findall(r"-?[\d.]+", attrs.get("chromaticities", "")),
                                  dtype=float)
                expected = np.array([c for xy in primaries for c in xy])
                if chroma.shape != (8,) or np.abs(chroma - expected).max() > 1e-4:
                    raise AssertionError(f"{what}: chromaticities {attrs.get('chromaticities')}")

    # One process, one OpenColorIO: that OIIO's Python module reads with the hint.
    readelf = subprocess.run(["readelf", "-d", os.path.join(plugin_dir, "radiance.imageio.so")],
                             capture_output=True, check=True).stdout.decode()
    needed = re.findall(r"\(NEEDED\).*\[(.*)\]", readelf)
    if not needed or any("OpenColorIO" in n for n in needed):
        raise AssertionError(f"the plugin built for OIIO 3.x names these libraries: {needed}")
    print("ok: the plugin needs no OpenColorIO library: " + " ".join(needed))
    probe = os.path.join(tmp, "probe.py")
    with open(probe, "w") as f:
        f.write(PROBE)
    py_env = dict(env)
    py_env["PYTHONPATH"] = os.pathsep.join([os.path.join(plugin_dir, "python"),
                                            ct.oiio_versions.python_path()])
    out = os.path.join(tmp, "probe.f32")
    result = subprocess.run([sys.executable, probe, rgbe, "ocio://default", "ACEScg", out],
                            env=py_env, capture_output=True)
    report = (result.stdout + result.stderr).decode(errors="replace")
    if result.returncode != 0 or "reader radiance" not in report or "plugin True" not in report:
        raise AssertionError(f"the Python read with the hint failed:\n{report}")
    got = np.fromfile(out, "<f4").reshape(-1, 3)
    stored = ct.radiance_decode(rb, rgbe)
    ct.expect_close(got, stored @ ct.np_rgb_to_rgb(ct.RADIANCE, ct.AP1).T, TOLERANCE,
                    "ACEScg in ocio://default, read by OIIO's Python module")
    if "ocio []" not in report:
        raise AssertionError(f"the Python process maps an OpenColorIO library:\n{report}")
    print("ok: that process maps no OpenColorIO library besides libOpenImageIO's own")

    bad = subprocess.run([oiiotool, "--iconfig", "radiance:colorconfig", "ocio://no-such-config",
                          "--iconfig", "radiance:colorspace", "ACEScg", rgbe, "-o",
                          os.path.join(tmp, "refused.exr")], env=env, capture_output=True)
    message = (bad.stdout + bad.stderr).decode(errors="replace")
    if bad.returncode == 0 or "ocio://no-such-config" not in message:
        raise AssertionError(f"an unknown built-in config was not refused clearly: {message!r}")
    print("ok: an unknown built-in config is refused: " + message.strip().splitlines()[0])


if __name__ == "__main__":
    main()
