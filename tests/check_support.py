# SPDX-License-Identifier: Apache-2.0
"""What the Python checks in tests/radiance, tests/oiio and tests/colour share.

Exiting as skipped (77, ctest's skip code) or failed, with a message; the shared corpus; Radiance's
programs from the pyradiance package of the Python running the check; and the environment OIIO's
stock tools need to load the plugin of the sanitizer build. Each folder's own module imports this
one (its folder's parent is put on sys.path) and adds what only its checks use.
"""
import os
import subprocess
import sys

SKIP = 77


def skip(message):
    print("SKIP: " + message)
    sys.exit(SKIP)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def require_numpy():
    try:
        import numpy  # noqa: F401
    except ImportError:
        skip("numpy is not installed for " + sys.executable)


def require_corpus(shared):
    if not os.path.isdir(os.path.join(shared, "corpus")):
        skip("shared corpus not found (looked in '%s'); set RADIANCE_SHARED_DIR" % shared)


class Radiance:
    """Radiance 6.0a's programs as the pyradiance wheel carries them; the check is skipped
    without them."""

    def __init__(self):
        try:
            import pyradiance
        except ImportError:
            skip("pyradiance is not installed for " + sys.executable)
        root = os.path.dirname(pyradiance.__file__)
        self.bin = os.path.join(root, "bin")
        self.lib = os.path.join(root, "lib")
        if not os.path.exists(os.path.join(self.bin, "pvalue")):
            skip("Radiance binaries not found in " + self.bin)
        self.env = dict(os.environ)
        self.env["PATH"] = self.bin + os.pathsep + self.env.get("PATH", "")
        self.env["RAYPATH"] = "." + os.pathsep + self.lib

    def run(self, args, stdin=None, cwd=None, check=True):
        """Run a Radiance program (args[0] is its name); returns stdout bytes. The timeout only
        turns a hang into a failure; no check depends on how long anything takes."""
        cmd = [os.path.join(self.bin, args[0])] + [str(a) for a in args[1:]]
        try:
            r = subprocess.run(cmd, input=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               cwd=cwd, env=self.env, timeout=300)
        except subprocess.TimeoutExpired:
            fail("hung: " + " ".join(cmd))
        self.last_returncode = r.returncode
        if check and r.returncode != 0:
            fail("%s exited %d: %s" % (" ".join(cmd), r.returncode,
                                       r.stderr.decode(errors="replace").strip()))
        return r.stdout

    def run_to_file(self, args, out_path, stdin=None, cwd=None):
        with open(out_path, "wb") as f:
            f.write(self.run(args, stdin=stdin, cwd=cwd))
        return out_path

    def pvalue_floats(self, picture):
        """pvalue -h -H -df: the decoded samples, little-endian float32, file order."""
        return self.run(["pvalue", "-h", "-H", "-df", picture])


def sanitizer_preloads(env):
    """In the sanitizer build the plugin is instrumented, so the ASan runtime
    (RADIANCE_ASAN_RUNTIME) must load first in OIIO's stock tools. Returns the libraries to
    preload for that (none in other builds) and turns off leak reports in `env`: the stock tools'
    own leaks are not ours."""
    asan = os.environ.get("RADIANCE_ASAN_RUNTIME", "")
    if not asan:
        return []
    env["ASAN_OPTIONS"] = "detect_leaks=0"
    return [asan]
