# SPDX-License-Identifier: Apache-2.0
"""A plugin built for one OIIO, loaded by another: never ignored without a word.

Registered in builds for an OIIO other than the one whose oiiotool is on PATH (the OIIO 3.x
builds, with Debian's 2.4 oiiotool there). That oiiotool, given this build's plugin on
OIIO_LIBRARY_PATH, must not list the radiance format (OIIO closes a plugin of another ABI), and
the plugin must have said so on stderr, naming both versions; `strings` of the plugin file names
the OIIO it is built for.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_support import fail  # noqa: E402
import oiio_versions  # noqa: E402


def main():
    plugin_dir = oiio_versions.plugin_dir()
    other = shutil.which("oiiotool")
    if not other:
        oiio_versions.missing("no oiiotool on PATH (Debian's openimageio-tools)")
    out = subprocess.run([other, "--version"], stdout=subprocess.PIPE).stdout.decode().strip()
    other_version = tuple(int(p) for p in out.split()[-1].split(".")[:2])
    built_for = oiio_versions.version()[:2]
    if other_version == built_for:
        fail("the oiiotool on PATH is OpenImageIO %s, the version this build is for" % out)
    env = dict(os.environ, OIIO_LIBRARY_PATH=plugin_dir)
    env.pop("LD_PRELOAD", None)
    r = subprocess.run([other, "--list-formats"], env=env, capture_output=True)
    listed = r.stdout.decode(errors="replace")
    said = r.stderr.decode(errors="replace")
    if "radiance" in listed.split(",") or "radiance" in listed:
        fail("OpenImageIO %d.%d listed a plugin built for %d.%d: %s"
             % (other_version + built_for + (listed,)))
    want = "built for OpenImageIO %d.%d" % built_for
    runs = "this process runs OpenImageIO %d.%d" % other_version
    if want not in said or runs not in said:
        fail("no word on stderr about the ABI (wanted %r and %r): %r" % (want, runs, said))
    with open(os.path.join(plugin_dir, "radiance.imageio.so"), "rb") as f:
        stamp = "(built for OpenImageIO %s" % ".".join(map(str, oiio_versions.version()))
        if stamp.encode() not in f.read():
            fail("radiance.imageio.so does not carry %r" % stamp)
    print("ok: OpenImageIO %d.%d leaves the %d.%d plugin out and the plugin says: %s"
          % (other_version + built_for + (said.strip(),)))


main()
