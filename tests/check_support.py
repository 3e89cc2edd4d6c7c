# SPDX-License-Identifier: Apache-2.0
"""What the Python checks in tests/radiance, tests/oiio and tests/colour share.

Strictness. A check that cannot find something it compares against (the shared folder and its
corpus, pyradiance's Radiance programs, numpy, an OpenImageIO tool or SDK, a build product) calls
missing(). Normally that exits 77, which ctest counts as skipped. In strict mode it exits 1, a
failure, so a run where a cross-check never happened cannot pass. Strict mode is on when
RADIANCE_STRICT=1, or when RADIANCE_STRICT is unset and CI=true (as .ci/run sets it); RADIANCE_STRICT=0
turns it off even under CI. The C++ tests (tests/support/test_support.hpp) and the shell tests
(tests/support/strict.sh) follow the same rule. Never exit 77 yourself.

Also here: failing with a message; the shared corpus; Radiance's programs from the pyradiance
package of the Python running the check; and the environment OIIO's stock tools need to load the
plugin of the sanitizer build. Each folder's own module imports this one (its folder's parent is put
on sys.path) and adds what only its checks use.
"""
import os
import subprocess
import sys

SKIP = 77  # ctest's skip code (SKIP_RETURN_CODE of every test); only missing() uses it


def strict():
    """True when a missing reference must fail the check (see the module's docstring)."""
    setting = os.environ.get("RADIANCE_STRICT", "").strip().lower()
    if setting:
        return setting not in ("0", "false", "no", "off")
    return os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")


def missing(message):
    """Something the check needs is not there: skip, or fail in strict mode."""
    if strict():
        print("FAIL: missing reference (strict mode, CI/RADIANCE_STRICT): " + message)
        sys.exit(1)
    print("SKIP: " + message)
    sys.exit(SKIP)


def optional_reference(path, what):
    """For a reference that only part of a check uses: True when `path` exists. When it does not,
    strict mode fails the check; otherwise the part is left out with a note and False returned."""
    if os.path.exists(path):
        return True
    if strict():
        missing("%s not found at %s" % (what, path))
    print("note: %s not found at %s; that part is not checked" % (what, path))
    return False


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def require_numpy():
    try:
        import numpy  # noqa: F401
    except ImportError:
        missing("numpy is not installed for " + sys.executable)


def require_corpus(shared):
    if not os.path.isdir(os.path.join(shared, "corpus")):
        missing("shared corpus not found (looked in '%s'); set RADIANCE_SHARED_DIR" % shared)


class Radiance:
    """Radiance 6.0a's programs as the pyradiance wheel carries them; missing() without them."""

    def __init__(self):
        try:
            import pyradiance
        except ImportError:
            missing("pyradiance is not installed for " + sys.executable)
        root = os.path.dirname(pyradiance.__file__)
        self.bin = os.path.join(root, "bin")
        self.lib = os.path.join(root, "lib")
        if not os.path.exists(os.path.join(self.bin, "pvalue")):
            missing("Radiance binaries not found in " + self.bin)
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
    own leaks are not ours. The C++ runtime comes right after it: ASan finds the functions it
    intercepts (such as __cxa_throw) when it starts, and a program that does not link libstdc++
    itself (Python) would otherwise abort at the plugin's first exception."""
    asan = os.environ.get("RADIANCE_ASAN_RUNTIME", "")
    if not asan:
        return []
    env["ASAN_OPTIONS"] = "detect_leaks=0"
    return [asan, "libstdc++.so.6"]
