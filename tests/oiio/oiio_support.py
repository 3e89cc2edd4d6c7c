# SPDX-License-Identifier: Apache-2.0
"""Plumbing for the checks of the plugin inside OpenImageIO's tools, on top of ../check_support.py.

Runs Radiance's programs and OIIO's tools with the plugin on OIIO_LIBRARY_PATH (and, when asked,
the preload library that makes it take .hdr/.pic), reads pixels through the plugin with the
oiio_pixels helper, and renders small test pictures with rpict. A check calls missing() (skip, or
fail in strict mode) when something it needs is not there.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_support import (Radiance, fail, missing, optional_reference,  # noqa: E402,F401
                           require_corpus, require_numpy, sanitizer_preloads)
import oiio_versions  # noqa: E402

# A small scene with no symmetry, so every flip and rotation of a render is a different raster.
SCENE = """
void light bright 0 0 3 60 60 55
bright source sun 0 0 4 0.6 -1 1.5 6
void glow skyglow 0 0 4 0.15 0.25 0.6 0
skyglow source sky 0 0 4 0 0 1 180
void plastic red 0 0 5 0.8 0.1 0.1 0 0
void plastic green 0 0 5 0.1 0.7 0.2 0 0
void plastic blue 0 0 5 0.1 0.2 0.8 0 0
void plastic grey 0 0 5 0.5 0.5 0.5 0 0
red sphere s1 0 0 4 -1.1 0 0.4 0.6
green sphere s2 0 0 4 0.9 1.5 1.3 0.7
blue sphere s3 0 0 4 0.4 -1 0 0.35
grey polygon floor 0 0 12 -6 -6 -0.4 6 -6 -0.4 6 8 -0.4 -6 8 -0.4
"""
VIEW = ["-vp", "0", "-6", "1", "-vd", "0", "1", "-0.1", "-vu", "0", "0", "1", "-vh", "40",
        "-vv", "30"]


class Checks:
    """Counts failures so one run reports every problem, then exits accordingly."""

    def __init__(self):
        self.failures = []
        self.passes = 0

    def expect(self, ok, message):
        if ok:
            self.passes += 1
        else:
            self.failures.append(message)
            print("FAIL: " + message)
        return ok

    def finish(self):
        if self.failures:
            print("%d of %d checks failed" % (len(self.failures), len(self.failures) + self.passes))
            sys.exit(1)
        if self.passes == 0:
            fail("no check ran")
        print("%d checks passed" % self.passes)
        sys.exit(0)


class Setup:
    def __init__(self, description, need_shared=False):
        p = argparse.ArgumentParser(description=description)
        p.add_argument("--plugin-dir", required=True, help="directory of radiance.imageio.so")
        p.add_argument("--preload", required=True, help="libradiance_oiio_preload.so")
        p.add_argument("--pixels", required=True, help="the oiio_pixels helper")
        p.add_argument("--which", required=True, help="the oiio_which helper")
        p.add_argument("--shared", default=os.environ.get("RADIANCE_SHARED_DIR", ""))
        args = p.parse_args()
        self.plugin_dir = args.plugin_dir
        self.preload = args.preload
        self.pixels_tool = args.pixels
        self.which_tool = args.which
        self.shared = args.shared
        if not os.path.exists(os.path.join(self.plugin_dir, "radiance.imageio.so")):
            fail("radiance.imageio.so not found in " + self.plugin_dir)
        for tool in ("oiiotool", "idiff"):  # iinfo and iconvert, where absent, via oiiotool
            oiio_versions.require_tool(tool)
        self.oiio_version = oiio_versions.version()
        if need_shared:
            require_corpus(self.shared)
        self.rad = Radiance()
        self.tmp = tempfile.TemporaryDirectory(prefix="radiance-oiio-")
        self.dir = self.tmp.name

    def corpus(self, *parts):
        return os.path.join(self.shared, "corpus", *parts)

    def corpus_pictures(self):
        """Every picture of the shared corpus, sorted by folder (none when it is absent and the
        run is not strict)."""
        found = []
        if optional_reference(self.corpus(), "the shared corpus"):
            for pattern in ("real/*.hdr", "real/*.pic", "radiance-tools/*.hdr",
                            "radiance-tools/*.hsr", "radiance-tools/edge/*.hdr"):
                found += sorted(glob.glob(self.corpus(*pattern.split("/"))))
        return found

    def path(self, name):
        return os.path.join(self.dir, name)

    # ---- running things ----

    def oiio_env(self, preload=False, library_path=True):
        env = dict(os.environ)
        env.pop("LD_PRELOAD", None)
        env.pop("OIIO_LIBRARY_PATH", None)
        if library_path:
            env["OIIO_LIBRARY_PATH"] = self.plugin_dir
        preloads = sanitizer_preloads(env) if preload or library_path else []
        if preload:
            preloads.append(self.preload)
        if preloads:
            env["LD_PRELOAD"] = ":".join(preloads)
        return env

    def run(self, cmd, env=None, check=True, stdin=None):
        # The timeout only turns a hang (such as the loading deadlock the preload library avoids)
        # into a failure; no check depends on how long anything takes.
        cmd = oiio_versions.command(cmd)
        try:
            r = subprocess.run([str(c) for c in cmd], input=stdin, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, env=env, timeout=300)
        except subprocess.TimeoutExpired:
            fail("hung: " + " ".join(str(c) for c in cmd))
        if check and r.returncode != 0:
            fail("%s exited %d: %s%s" % (" ".join(str(c) for c in cmd), r.returncode,
                                         r.stdout.decode(errors="replace"),
                                         r.stderr.decode(errors="replace")))
        return r

    def oiio(self, cmd, preload=False, library_path=True, check=True):
        """An OIIO tool; returns its CompletedProcess (stdout and stderr as bytes)."""
        return self.run(cmd, env=self.oiio_env(preload, library_path), check=check)

    def radiance(self, cmd, check=True, stdin=None, cwd=None):
        return self.rad.run(cmd, stdin=stdin, cwd=cwd, check=check)

    def radiance_to(self, cmd, out, stdin=None):
        return self.rad.run_to_file(cmd, out, stdin=stdin)

    # ---- pictures ----

    def render(self, name="render.hdr", extra=()):
        """rpict of SCENE, 32 x 24 at most, no ambient bounces."""
        rad = self.path("scene.rad")
        octree = self.path("scene.oct")
        if not os.path.exists(octree):
            with open(rad, "w") as f:
                f.write(SCENE)
            self.radiance_to(["oconv", rad], octree)
        out = self.path(name)
        return self.radiance_to(["rpict"] + VIEW + ["-x", 32, "-y", 24, "-ab", 0] + list(extra) +
                                [octree], out)

    def getinfo(self, picture):
        """The header lines getinfo prints, without the file name line and the blank end."""
        text = self.radiance(["getinfo", picture]).decode("latin-1")
        return [l.strip() for l in text.split("\n")[1:] if l.strip()]

    def resolution_line(self, picture):
        text = self.radiance(["getinfo", "-d", picture]).decode("latin-1").strip()
        return text.split(":", 1)[1].strip()

    def header_variables(self, picture):
        """{name: [values...]} for the variable lines getinfo shows (NAME=value)."""
        found = {}
        for line in self.getinfo(picture):
            m = re.match(r"^([A-Za-z_]+)=(.*)$", line)
            if m:
                found.setdefault(m.group(1), []).append(m.group(2).strip())
        return found

    def radiance_floats(self, picture, channels):
        """Radiance's own decode, file order: pvalue -df for 3 channels (float32); for spectra
        rmtxop -ff in the plugin's unit, spectral radiance per nm (float64): divided by the width
        of the WAVELENGTH_SPLITS range, as plugin/README.md documents (rmtxop has already
        divided by EXPOSURE)."""
        import numpy as np
        if channels == 3:
            return np.frombuffer(self.radiance(["pvalue", "-h", "-H", "-df", picture]),
                                 dtype="<f4")
        out = self.radiance(["rmtxop", "-ff", picture])
        values = np.frombuffer(out[out.index(b"\n\n") + 2:], dtype="<f4").astype(np.float64)
        splits = self.header_variables(picture).get("WAVELENGTH_SPLITS", ["780 588 480 380"])
        wavelengths = [float(w) for w in splits[-1].split()]
        return values / abs(wavelengths[0] - wavelengths[3])

    def plugin_pixels(self, image, fmt="radiance", cache=False, subimage=0, preload=False):
        """(info, float32 array rows x columns x channels) read through OIIO."""
        import numpy as np
        out = self.path("pixels.f")
        cmd = [self.pixels_tool, image, out, "--subimage", subimage]
        if fmt:
            cmd += ["--format", fmt]
        if cache:
            cmd.append("--cache")
        r = self.oiio(cmd, preload=preload)
        info = json.loads(r.stdout.decode())
        data = np.fromfile(out, dtype="<f4")
        return info, data.reshape(info["height"], info["width"], info["channels"])

    def iinfo(self, image, preload=False, library_path=True):
        """`iinfo -v` (or, where there is no iinfo, `oiiotool --info -v`) of the image."""
        r = self.oiio(["iinfo", "-v", image], preload=preload, library_path=library_path)
        return oiio_versions.info_lines(r.stdout.decode(errors="replace"))


def iinfo_attributes(text):
    """{name: value text} from `iinfo -v` output."""
    attrs = {}
    for line in text.split("\n"):
        m = re.match(r"^\s+([A-Za-z][A-Za-z0-9_: ]*?): (.*)$", line)
        if m:
            attrs[m.group(1)] = m.group(2).strip()
    return attrs


def iinfo_format(text):
    """The format name iinfo reports on its first line ("... 3 channel, float radiance")."""
    first = text.split("\n", 1)[0]
    return first.rsplit(" ", 1)[-1].strip()


def same_as_radiance(pixels, reference):
    """None when the plugin's pixels are Radiance's decode (radiance_floats): the same bits, or
    for spectra, whose unit conversion rounds twice in float, within 2^-22 of it."""
    import numpy as np
    if reference.dtype != np.float64:
        return same_bits(pixels, reference)
    a = np.ascontiguousarray(pixels, dtype=np.float64).ravel()
    if a.size != reference.size:
        return "%d vs %d samples" % (a.size, reference.size)
    bad = np.nonzero(np.abs(a - reference) > np.abs(reference) * 2.0 ** -22)[0]
    if bad.size == 0:
        return None
    i = int(bad[0])
    return "sample %d: %r vs %r (%d samples differ)" % (i, a[i], reference[i], bad.size)


def same_bits(a, b):
    import numpy as np
    a = np.ascontiguousarray(a, dtype="<f4").ravel()
    b = np.ascontiguousarray(b, dtype="<f4").ravel()
    if a.size != b.size:
        return "%d vs %d samples" % (a.size, b.size)
    bad = np.nonzero(a.view("<u4") != b.view("<u4"))[0]
    if bad.size == 0:
        return None
    i = int(bad[0])
    return "sample %d: %r vs %r (%d samples differ)" % (i, a[i], b[i], bad.size)
