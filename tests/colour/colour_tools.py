# SPDX-License-Identifier: Apache-2.0
"""Shared helpers of the colour tool tests: the tools, pictures made at test time, and an
independent (numpy) implementation of the colorimetry the tests compare against.

Nothing here calls the project's colour code; expectations come from the published formulas.
OpenImageIO's tools are those of the OIIO the build is for (../oiio_versions.py), iinfo being
`oiiotool --info` where that OIIO has none."""

import atexit
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_support import (Radiance, missing, optional_reference, require_numpy,  # noqa: E402,F401
                           sanitizer_preloads)
import oiio_versions  # noqa: E402

require_numpy()
import numpy as np  # noqa: E402


def require_env(name):
    value = os.environ.get(name)
    if not value:
        missing(f"{name} is not set (run through ctest)")
    return value


def require_tool(name):
    if name in ("oiiotool", "idiff"):
        return oiio_versions.require_tool(name)
    if name == "iinfo":
        return oiio_versions.require_tool(name if oiio_versions.tool(name) else "oiiotool")
    path = shutil.which(name)
    if not path:
        missing(f"{name} not found")
    return path


def require_pyopencolorio():
    """PyPI's opencolorio (PyOpenColorIO, its own OpenColorIO with the built-in configs), the
    independent OCIO the tests compare against; scripts/setup.sh installs it in the venv."""
    try:
        import PyOpenColorIO
    except ImportError:
        missing("PyOpenColorIO (PyPI opencolorio) is not installed in " + sys.executable)
    return PyOpenColorIO


def radiance_bin():
    """The folder of Radiance's programs (from pyradiance in the Python running the test)."""
    return Radiance().bin


def plugin_env(plugin_dir, base=None):
    """An environment in which OIIO's tools load the plugin from plugin_dir (and, in the
    sanitizer build, the ASan runtime first). From OIIO 2.5 on, OIIO's builtin hdr reader claims
    every "#?" file, XYZE ones too, so there the preload library is added, as plugin/README.md
    tells users to."""
    env = dict(os.environ if base is None else base)
    env["OIIO_LIBRARY_PATH"] = plugin_dir
    preloads = sanitizer_preloads(env)
    if oiio_versions.version()[:2] >= (2, 5):
        preloads.append(os.path.join(plugin_dir, "libradiance_oiio_preload.so"))
    if preloads:
        env["LD_PRELOAD"] = ":".join(preloads)
    return env


def run(args, **kwargs):
    """Run a program (OpenImageIO's tools: this build's OIIO's); its stdout, iinfo's as iinfo 2.4
    prints it."""
    command = oiio_versions.command(args)
    result = subprocess.run(command, capture_output=True, **kwargs)
    if result.returncode != 0:
        raise RuntimeError(f"{command} failed ({result.returncode}): "
                           f"{result.stderr.decode(errors='replace')}")
    if args[0] == "iinfo":
        return oiio_versions.info_lines(result.stdout.decode(errors="replace")).encode()
    return result.stdout


def workdir():
    """A scratch directory, removed when the test exits."""
    path = tempfile.mkdtemp(prefix="radiance-colour-")
    atexit.register(shutil.rmtree, path, ignore_errors=True)
    return path


# ---- pictures and pixel files ----

def write_pfm(path, pixels):
    """A one-row float PFM (little-endian), readable by OpenImageIO."""
    pixels = np.asarray(pixels, dtype="<f4").reshape(-1, 3)
    with open(path, "wb") as f:
        f.write(b"PF\n%d 1\n-1.0\n" % len(pixels))
        f.write(pixels.tobytes())


def make_rgbe(rb, path, pixels, width, height, header_lines=()):
    """An RGBE picture from float pixels via pvalue -r, with extra header lines via getinfo -a."""
    raw = path + ".f32"
    with open(raw, "wb") as f:
        f.write(np.asarray(pixels, dtype="<f4").tobytes())
    picture = run([os.path.join(rb, "pvalue"), "-r", "-h", "-df", "-Y", str(height), "+X",
                   str(width), raw])
    if header_lines:
        picture = run([os.path.join(rb, "getinfo"), "-a", *header_lines], input=picture)
    with open(path, "wb") as f:
        f.write(picture)


def radiance_decode(rb, path):
    """Pixels as Radiance's programs see them (pvalue's decoding, (m + 0.5) * 2^(e - 136))."""
    data = run([os.path.join(rb, "pvalue"), "-h", "-H", "-df", path])
    return np.frombuffer(data, "<f4").reshape(-1, 3).astype(np.float64)


def oiiotool_pixels(path):
    """Every pixel of an image, through oiiotool --dumpdata (9 decimals)."""
    text = run(["oiiotool", "--dumpdata", path, "--info"]).decode()
    rows = [line.split(":", 1)[1].split() for line in text.splitlines()
            if line.strip().startswith("Pixel (")]
    return np.array(rows, dtype=np.float64)


def oiiotool_convert(config, pixels, source, target, tmp):
    """Convert float RGB pixels with oiiotool --colorconfig CONFIG --colorconvert SOURCE TARGET."""
    src = os.path.join(tmp, "convert-in.pfm")
    dst = os.path.join(tmp, "convert-out.exr")
    write_pfm(src, pixels)
    run(["oiiotool", "--colorconfig", config, src, "--colorconvert", source, target, "-o", dst])
    return oiiotool_pixels(dst)


def oiiotool_matrix(config, source, target, tmp):
    """The linear map oiiotool applies between two spaces (column j = image of unit vector j),
    checked to be linear on a few other pixels."""
    rng = np.random.default_rng(1)
    probes = rng.uniform(0.05, 3.0, (8, 3))
    out = oiiotool_convert(config, np.vstack([np.eye(3), probes]), source, target, tmp)
    m = out[:3].T
    expect_close(out[3:], probes @ m.T, 1e-6, f"linearity of {source} -> {target}")
    return m


def expect_close(actual, expected, relative, what):
    """Each pixel within `relative` of its expected value, relative to the pixel's magnitude."""
    actual = np.asarray(actual, dtype=np.float64)
    expected = np.asarray(expected, dtype=np.float64)
    scale = np.maximum(np.abs(expected).max(axis=-1, keepdims=True), 1e-30)
    error = (np.abs(actual - expected) / scale).max()
    if not error <= relative:
        raise AssertionError(f"{what}: relative error {error:.3g} > {relative:g}\n"
                             f"actual\n{actual}\nexpected\n{expected}")
    print(f"ok: {what} (relative error {error:.2g})")


# ---- colorimetry, from the definitions ----

WHITE_E = (1 / 3, 1 / 3)
WHITE_D65 = (0.3127, 0.3290)
WHITE_ACES = (0.32168, 0.33767)
RADIANCE = ((0.640, 0.330), (0.290, 0.600), (0.150, 0.060), WHITE_E)
XYZ_E = ((1, 0), (0, 1), (0, 0), WHITE_E)
REC709 = ((0.64, 0.33), (0.30, 0.60), (0.15, 0.06), WHITE_D65)
AP1 = ((0.713, 0.293), (0.165, 0.830), (0.128, 0.044), WHITE_ACES)
AP0 = ((0.7347, 0.2653), (0.0, 1.0), (0.0001, -0.0770), WHITE_ACES)

# Bradford's cone response matrix as published (Lam 1985; Lindbloom).
BRADFORD = np.array([[0.8951, 0.2664, -0.1614],
                     [-0.7502, 1.7135, 0.0367],
                     [0.0389, -0.0685, 1.0296]])


def xyz_of_white(white):
    x, y = white
    return np.array([x / y, 1.0, (1.0 - x - y) / y])


def np_rgb_to_xyz(space):
    """RGB -> XYZ for primaries and white, white scaled to Y = 1, no adaptation."""
    *primaries, white = space
    columns = np.array([[x, y, 1.0 - x - y] for x, y in primaries]).T
    gains = np.linalg.solve(columns, xyz_of_white(white))
    return columns * gains


def np_bradford(source_white, target_white):
    gain = (BRADFORD @ xyz_of_white(target_white)) / (BRADFORD @ xyz_of_white(source_white))
    return np.linalg.inv(BRADFORD) @ np.diag(gain) @ BRADFORD


def np_to_xyz_d65(space):
    """The relative colorimetric reading: RGB -> XYZ, then the white adapted to D65."""
    return np_bradford(space[3], WHITE_D65) @ np_rgb_to_xyz(space)


def np_rgb_to_rgb(source, target):
    return np.linalg.inv(np_to_xyz_d65(target)) @ np_to_xyz_d65(source)


def srgb_encode(linear):
    """IEC 61966-2-1 (valid here for values in the power segment, above 0.0031308)."""
    linear = np.asarray(linear, dtype=np.float64)
    return np.where(linear <= 0.0031308, 12.92 * linear,
                    1.055 * np.abs(linear) ** (1 / 2.4) - 0.055)
