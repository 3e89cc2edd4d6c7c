# SPDX-License-Identifier: Apache-2.0
"""Stock OpenImageIO (the OIIO this build is for: its oiiotool and Python module) with the
installed plugin only: OIIO_LIBRARY_PATH and PYTHONPATH name the installed plugin folder and
nothing points at the build tree. Checks that the plugin, not OIIO's builtin hdr reader, handled
each file (the format name OIIO reports, and the pixels: the plugin decodes as Radiance does,
with the 0.5 offset the builtin reader lacks), against Radiance's pvalue:
  - an XYZE picture named .xyze, through OIIO_LIBRARY_PATH alone;
  - a .pic written by oiiotool (OIIO's only .pic writer is the plugin), read back by pvalue;
  - an RGBE .hdr picture, with the installed preload library (LD_PRELOAD);
  - the same in OIIO's Python after `import radiance_oiio` from the installed folder."""
import argparse
import os
import re
import shutil
import sys

from install_support import (Radiance, clean_env, expect_plugin_version, fail, make_inputs,
                             radiance_pixels, run, sanitizer_preloads)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import oiio_versions  # noqa: E402

PIXEL = re.compile(r"^\s*Pixel \((\d+), (\d+)\):((?:\s+\S+)+)\s*$")
PYTHON_PROBE = r"""
import sys
import radiance_oiio
import OpenImageIO as oiio
buf = oiio.ImageBuf(sys.argv[1])
if not buf.read(0, 0, True, oiio.FLOAT):
    sys.exit("read failed: " + buf.geterror())
print(buf.file_format_name)
for y in range(buf.spec().height):
    for x in range(buf.spec().width):
        print(" ".join("%.9g" % v for v in buf.getpixel(x, y)))
"""


def oiiotool_pixels(oiiotool, path, env):
    """The format oiiotool read `path` with, and its pixels (float32 triples in file order)."""
    lines = oiio_versions.info_lines(run([oiiotool, "--dumpdata", "--info", path],
                                         env=env)).splitlines()
    pixels = []
    for line in lines[1:]:
        m = PIXEL.match(line)
        if m:
            pixels.append(tuple(float(v) for v in m.group(3).split()))
    return lines[0].split()[-1] if lines else "", pixels


def same_pixels(got, expected):
    # The tools print 9 digits: enough to tell the two decodings apart, not to round-trip.
    return len(got) == len(expected) and all(
        abs(g - e) <= 1e-6 * max(1.0, abs(e)) for gp, ep in zip(got, expected)
        for g, e in zip(gp, ep))


def check_plugin(plugin_dir, work, version):
    """Runs the checks above with the plugin folder `plugin_dir`; files go to `work`."""
    oiiotool = oiio_versions.require_tool("oiiotool")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    picture, _ = make_inputs(work)
    xyze = os.path.join(work, "picture.xyze")
    Radiance().run_to_file(["ra_xyze", picture], xyze)

    env = clean_env(OIIO_LIBRARY_PATH=plugin_dir)
    preload = sanitizer_preloads(env)
    if preload:
        env["LD_PRELOAD"] = ":".join(preload)
    expect_plugin_version(oiiotool, env, version, "OIIO_LIBRARY_PATH=" + plugin_dir)

    fmt, pixels = oiiotool_pixels(oiiotool, xyze, env)
    if fmt != "radiance" or not same_pixels(pixels, radiance_pixels(xyze)):
        fail("oiiotool read %s with %r, not the plugin in %s, or got other pixels than pvalue" %
             (xyze, fmt, plugin_dir))

    written = os.path.join(work, "written.pic")
    run([oiiotool, xyze, "-o", written], env=env)
    if radiance_pixels(written) != radiance_pixels(xyze):
        fail("pvalue reads other pixels from %s than from %s" % (written, xyze))

    with_preload = dict(env)
    with_preload["LD_PRELOAD"] = ":".join(
        preload + [os.path.join(plugin_dir, "libradiance_oiio_preload.so")])
    fmt, pixels = oiiotool_pixels(oiiotool, picture, with_preload)
    if fmt != "radiance" or not same_pixels(pixels, radiance_pixels(picture)):
        fail("with the preload library of %s oiiotool read %s with %r, or got other pixels "
             "than pvalue" % (plugin_dir, picture, fmt))

    python_env = dict(env)
    python_env["PYTHONPATH"] = os.pathsep.join([os.path.join(plugin_dir, "python"),
                                                oiio_versions.python_path()])
    lines = run([sys.executable, "-c", PYTHON_PROBE, picture], env=python_env).splitlines()
    pixels = [tuple(float(v) for v in line.split()) for line in lines[1:]]
    if lines[:1] != ["radiance"] or not same_pixels(pixels, radiance_pixels(picture)):
        fail("OIIO's Python with the installed radiance_oiio module read %s with %r, or got "
             "other pixels than pvalue" % (picture, lines[:1]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--plugin-dir", required=True, help="relative to the prefix, or absolute")
    ap.add_argument("--work", required=True)
    ap.add_argument("--version", required=True)
    a = ap.parse_args()
    check_plugin(os.path.join(a.prefix, a.plugin_dir), a.work, a.version)
    print("OpenImageIO %s used the installed plugin for .xyze, .pic output, preloaded .hdr and "
          "Python" % ".".join(map(str, oiio_versions.version())))


if __name__ == "__main__":
    main()
