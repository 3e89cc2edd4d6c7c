# SPDX-License-Identifier: Apache-2.0
"""Stock oiiotool with the installed plugin only: OIIO_LIBRARY_PATH names the installed plugin
folder and nothing else points at the build tree. Checks that the plugin, not OIIO's builtin hdr
reader, handled each file (the format name oiiotool prints, and the pixel values: the plugin
decodes as Radiance does, with the 0.5 offset the builtin reader lacks), against Radiance's pvalue:
  - an XYZE picture named .xyze, through OIIO_LIBRARY_PATH alone;
  - an RGBE .hdr picture, with the installed preload library (LD_PRELOAD);
  - a .pic written by oiiotool (OIIO's only .pic writer is the plugin), read back by pvalue."""
import argparse
import os
import re
import shutil

from install_support import (Radiance, clean_env, fail, make_inputs, radiance_pixels, run,
                             sanitizer_preloads)

PIXEL = re.compile(r"^\s*Pixel \((\d+), (\d+)\):((?:\s+\S+)+)\s*$")


def oiiotool_pixels(oiiotool, path, env):
    """The format oiiotool read `path` with, and its pixels (float32 triples in file order)."""
    out = run([oiiotool, "--dumpdata", "--info", path], env=env)
    lines = out.splitlines()
    pixels = []
    for line in lines[1:]:
        m = PIXEL.match(line)
        if m:
            pixels.append(tuple(float(v) for v in m.group(3).split()))
    return lines[0].split()[-1] if lines else "", pixels


def same_pixels(got, expected):
    # oiiotool prints 9 decimals: enough to tell the two decodings apart, not to round-trip.
    return len(got) == len(expected) and all(
        abs(g - e) <= 1e-6 * max(1.0, abs(e)) for gp, ep in zip(got, expected)
        for g, e in zip(gp, ep))


def check_plugin(plugin_dir, work, oiiotool, version):
    """Runs the checks above with the plugin folder `plugin_dir`; files go to `work`."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    picture, _ = make_inputs(work)
    xyze = os.path.join(work, "picture.xyze")
    Radiance().run_to_file(["ra_xyze", picture], xyze)

    env = clean_env(OIIO_LIBRARY_PATH=plugin_dir)
    preload = sanitizer_preloads(env)
    if preload:
        env["LD_PRELOAD"] = ":".join(preload)
    listed = run([oiiotool, "--help"], env=env)
    if "radiance-oiio %s" % version not in listed:
        fail("oiiotool with OIIO_LIBRARY_PATH=%s does not list radiance-oiio %s" %
             (plugin_dir, version))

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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--plugin-dir", required=True, help="relative to the prefix, or absolute")
    ap.add_argument("--work", required=True)
    ap.add_argument("--oiiotool", default="oiiotool")
    ap.add_argument("--version", required=True)
    a = ap.parse_args()
    check_plugin(os.path.join(a.prefix, a.plugin_dir), a.work, a.oiiotool, a.version)
    print("oiiotool used the installed plugin for .xyze, .pic output and (preloaded) .hdr")


if __name__ == "__main__":
    main()
