# SPDX-License-Identifier: Apache-2.0
"""Plumbing for the cross-checks against Radiance's own programs, on top of ../check_support.py
(missing references and strict mode, failing, Radiance's programs): the radiance-io command, the
shared corpus, and an independent reading of picture bytes (the header end and resolution line, per
the format spec) so checks can compare scanline data. The checks' RGBE reference is
../rgbe_reference.py, here as rt.rgbe_reference.
"""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_support import (Radiance, fail, missing, optional_reference,  # noqa: E402,F401
                           require_corpus, require_numpy)
import rgbe_reference  # noqa: E402,F401


def arguments(description, need_shared=False):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--radiance-io", required=True, help="path of the radiance-io command")
    p.add_argument("--shared", default=os.environ.get("RADIANCE_SHARED_DIR", ""),
                   help="the shared/ folder with corpus/")
    args = p.parse_args()
    if not os.access(args.radiance_io, os.X_OK):
        fail("radiance-io not found at " + args.radiance_io)
    if need_shared:
        require_corpus(args.shared)
    return args


class RadianceIo:
    def __init__(self, path):
        self.path = path

    def run(self, args, check=True):
        r = subprocess.run([self.path] + [str(a) for a in args], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        if check and r.returncode != 0:
            fail("radiance-io %s exited %d: %s" % (" ".join(str(a) for a in args), r.returncode,
                                                   r.stderr.decode(errors="replace").strip()))
        return r

    def info(self, picture):
        import json
        return json.loads(self.run(["info", picture, "--json"]).stdout)

    def decode(self, picture, extra=()):
        return self.run(["decode", picture, "-"] + list(extra)).stdout

    def encode(self, floats_path, width, height, out_path, extra=()):
        return self.run(["encode", floats_path, width, height, out_path] + list(extra))


def view_by_rpict(rad, work, path):
    """The view rpict accumulates from a picture's header (rpict -vf reads VIEW= lines and
    rendering command lines the way Radiance does) (None when it finds none)."""
    octree = os.path.join(work, "empty.oct")
    if not os.path.exists(octree):
        rad.run_to_file(["oconv", "-"], octree, stdin=b"")
    out = rad.run(["rpict", "-vf", path, "-x", 1, "-y", 1, "-ab", 0, octree], check=False)
    for line in out.split(b"\n\n", 1)[0].split(b"\n"):
        if line.startswith(b"VIEW="):
            return line[5:].decode().strip()
    return None


def split_picture(data):
    """(header bytes, resolution line bytes, scanline bytes), found as the spec says: the header
    ends at the first line that is exactly '\\n' or '\\r\\n'; the resolution line follows."""
    pos = 0
    while True:
        nl = data.index(b"\n", pos)
        line = data[pos:nl]
        pos = nl + 1
        if line in (b"", b"\r"):
            break
    res_end = data.index(b"\n", pos) + 1
    return data[:pos], data[pos:res_end], data[res_end:]


def header_lines(data):
    head, _, _ = split_picture(data)
    return [l.rstrip(b"\r").decode("latin-1") for l in head.split(b"\n")[:-2]]


def first_difference(a, b, sample_size=4):
    """Index of the first differing float32 sample of two byte strings, or None."""
    import numpy as np
    if len(a) != len(b):
        return "length %d vs %d bytes" % (len(a), len(b))
    x = np.frombuffer(a, dtype="<u4")
    y = np.frombuffer(b, dtype="<u4")
    bad = np.nonzero(x != y)[0]
    if len(bad) == 0:
        return None
    i = int(bad[0])
    return "sample %d: %r vs %r (%d samples differ)" % (
        i, np.frombuffer(a, "<f4")[i], np.frombuffer(b, "<f4")[i], len(bad))



def spectral_decode_differences(rad, path, ours, channels):
    """How radiance-io's decode `ours` of a spectral picture differs from rmtxop -ff's and from
    the spec's formula applied to the stored bytes (pvalue converts spectral pictures to RGB, so
    it cannot be the reference): a list of (what, first difference), empty when both agree."""
    import numpy as np
    found = []
    theirs = rad.run(["getinfo", "-"], stdin=rad.run(["rmtxop", "-ff", path]))
    diff = first_difference(ours, theirs)
    if diff:
        found.append(("rmtxop -ff", diff))
    with open(path, "rb") as f:
        _, _, data = split_picture(f.read())
    px = np.frombuffer(data, dtype=np.uint8).reshape(-1, channels + 1)
    formula = rgbe_reference.decode(px[:, :channels], px[:, channels]).astype("<f4").tobytes()
    diff = first_difference(ours, formula)
    if diff:
        found.append(("the spec's formula", diff))
    return found

def workdir():
    return tempfile.TemporaryDirectory(prefix="radiance-xcheck-")
