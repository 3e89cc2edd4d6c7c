# SPDX-License-Identifier: Apache-2.0
"""Other writers' habits, through the plugin and radiance-io: nothing dropped or changed quietly.

On ../shared/corpus/real-world (expected behaviour from its README) and files made here from an
rpict render by editing its header the way those writers do:
- Photoshop's `PRIMARIES= 0 0 0 0 0 0 0 0`, collinear primaries and a `nan` coordinate: the
  picture gets the metadata of the same file without the line (chromaticities, oiio:ColorSpace),
  `rad:Warnings` and `radiance-io info` say the line was ignored.
- FreeImage's `EXPOSURE=0` (also padded): whiteLuminance is that of a picture without the line,
  physical units stay finite, and the user is told.
- `#?RGBE` (rgbe.c) and `NCOMP=3` (Radiance 6) come back from .hdr -> .exr -> .hdr, every header
  line in order (getinfo).
- A picture with no history has no `rad:History`; `worldtocamera` has no `-0`.
- Files that are not Radiance pictures (ENVI and Analyze `.hdr`, a Git LFS pointer, a Softimage
  `.pic`) are refused by the plugin and radiance-io with "not a Radiance picture (it looks like".
"""
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

STANDARD_PRIMARIES = [0.640, 0.330, 0.290, 0.600, 0.150, 0.060, 1 / 3, 1 / 3]


def with_header(setup, picture, name, first_line=None, add=(), drop=()):
    """A copy of `picture` with its first line replaced, lines starting with `drop` removed and
    the lines `add` put just before FORMAT."""
    data = open(picture, "rb").read()
    end = data.index(b"\n\n")
    lines = data[:end].split(b"\n")
    if first_line is not None:
        lines[0] = first_line.encode()
    lines = [l for l in lines if not any(l.startswith(d.encode()) for d in drop)]
    at = next((i for i, l in enumerate(lines) if l.startswith(b"FORMAT=")), len(lines))
    lines[at:at] = [a.encode() for a in add]
    out = setup.path(name)
    with open(out, "wb") as f:
        f.write(b"\n".join(lines) + data[end:])
    return out


def attributes(setup, picture):
    return s.iinfo_attributes(setup.iinfo(picture, preload=True))


def cli(args):
    tool = os.environ.get("RADIANCE_IO", "")
    if not os.path.exists(tool):
        s.fail("RADIANCE_IO does not name radiance-io: %r" % tool)
    r = subprocess.run([tool] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return r.returncode, (r.stdout + r.stderr).decode(errors="replace")


def numbers(text):
    return [float(x) for x in text.replace(",", " ").split()]


def main():
    s.require_numpy()
    setup = s.Setup(__doc__, need_shared=True)
    checks = s.Checks()
    render = setup.render()
    plain = with_header(setup, render, "plain.hdr", drop=("PRIMARIES=",))
    plain_attrs = attributes(setup, plain)
    checks.expect(numbers(plain_attrs["chromaticities"]) and
                  all(math.isclose(a, b, abs_tol=1e-5) for a, b in
                      zip(numbers(plain_attrs["chromaticities"]), STANDARD_PRIMARIES)),
                  "a picture without PRIMARIES: chromaticities %r" % plain_attrs["chromaticities"])

    # Degenerate PRIMARIES: the colour metadata of a picture without the line, and a warning.
    photoshop = setup.corpus("real-world", "three_blouberg_sunrise_2_1k.hdr")
    degenerate = [photoshop] + [
        with_header(setup, render, "degenerate%d.hdr" % i, add=["PRIMARIES=" + p])
        for i, p in enumerate(["0 0 0 0 0 0 0 0", " 0.1 0.1 0.2 0.2 0.3 0.3 0.3333 0.3333",
                               " 0.64 0.33 0.29 0.60 0.15 0.06 nan 0.3333"])]
    for picture in degenerate:
        name = os.path.basename(picture)
        attrs = attributes(setup, picture)
        for key in ("chromaticities", "oiio:ColorSpace", "whiteLuminance"):
            checks.expect(attrs.get(key) == plain_attrs.get(key), "%s: %s %r, not %r as without "
                          "PRIMARIES" % (name, key, attrs.get(key), plain_attrs.get(key)))
        checks.expect("PRIMARIES=" in attrs.get("rad:Warnings", ""),
                      "%s: rad:Warnings %r" % (name, attrs.get("rad:Warnings")))
        rc, text = cli(["info", picture])
        checks.expect(rc == 0 and "warning" in text and "PRIMARIES=" in text,
                      "%s: radiance-io info says %r" % (name, text))
        # The line itself stays, so the picture written back has it as the original had.
        checks.expect("PRIMARIES=" in attrs.get("rad:Header", ""), "%s: rad:Header lost "
                      "PRIMARIES" % name)

    # EXPOSURE=0, as FreeImage and Photoshop write it.
    for i, line in enumerate(["EXPOSURE=0", "EXPOSURE=          0.0000000000000"]):
        picture = with_header(setup, plain, "exposure0_%d.hdr" % i, add=[line])
        attrs = attributes(setup, picture)
        checks.expect(attrs.get("whiteLuminance") == plain_attrs.get("whiteLuminance"),
                      "%s: whiteLuminance %r" % (line, attrs.get("whiteLuminance")))
        checks.expect("EXPOSURE=" in attrs.get("rad:Warnings", ""),
                      "%s: rad:Warnings %r" % (line, attrs.get("rad:Warnings")))
        rc, text = cli(["info", picture])
        checks.expect("warning" in text and "EXPOSURE=" in text,
                      "%s: radiance-io info says %r" % (line, text))
        exr = setup.path("exposure0.exr")
        setup.oiio(["oiiotool", "--iconfig", "radiance:physical_units", "1", picture, "-o", exr],
                   preload=True)
        _, pixels = setup.plugin_pixels(exr, fmt=None)
        _, expected = setup.plugin_pixels(plain, fmt="radiance")
        import numpy as np
        checks.expect(bool(np.isfinite(pixels).all()) and np.array_equal(pixels, expected),
                      "%s: physical units are not those of the picture without it" % line)

    # Header lines through OpenEXR and back: the first line's program and NCOMP=3, in order.
    for name, first, add in (("rgbe.hdr", "#?RGBE", ()), ("ncomp.hdr", None, ["NCOMP=3"]),
                             ("both.hdr", "#?RGBE", ["NCOMP=3", "GAMMA=1"])):
        picture = with_header(setup, render, name, first_line=first, add=add)
        mid, back = setup.path("mid.exr"), setup.path("back_" + name)
        setup.oiio(["oiiotool", picture, "-o", mid], preload=True)
        setup.oiio(["oiiotool", mid, "-o:fileformatname=radiance", back])
        before = open(picture, "rb").read().split(b"\n\n")[0].split(b"\n")
        after = open(back, "rb").read().split(b"\n\n")[0].split(b"\n")
        checks.expect(after[0] == before[0], "%s: first line %r came back as %r"
                      % (name, before[0], after[0]))
        lines = setup.getinfo(picture), setup.getinfo(back)
        checks.expect(lines[0] == lines[1] or
                      [l for l in lines[0] if not l.startswith("FORMAT=")] ==
                      [l for l in lines[1] if not l.startswith("FORMAT=")],
                      "%s: header lines\n  %r\n  came back as\n  %r" % (name, lines[0], lines[1]))

    # No empty rad:History; no -0 in worldtocamera (the render's view is at the origin in x).
    bare = with_header(setup, plain, "bare.hdr", drop=("oconv", "rpict", "SOFTWARE", "CAPDATE", "GMT",
                                                       "VIEW", "EXPOSURE", "PIXASPECT"))
    checks.expect("rad:History" not in attributes(setup, bare), "a picture without history has "
                  "a rad:History")
    origin = with_header(setup, plain, "origin.hdr",
                         add=["VIEW= -vtv -vp 0 0 0 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30"])
    matrix = attributes(setup, origin).get("worldtocamera", "")
    checks.expect(matrix and "-0," not in matrix + "," and "-0 " not in matrix,
                  "worldtocamera %r" % matrix)

    # Not Radiance pictures.
    envi = setup.path("envi.hdr")
    with open(envi, "w") as f:
        f.write("ENVI\nsamples = 4\nlines = 4\nbands = 1\nheader offset = 0\n"
                "file type = ENVI Standard\ndata type = 4\ninterleave = bsq\nbyte order = 0\n")
    lfs = setup.path("lfs.hdr")
    with open(lfs, "w") as f:
        f.write("version https://git-lfs.github.com/spec/v1\noid sha256:" + "4d7a" * 16 +
                "\nsize 1234567\n")
    for picture, looks in ((envi, "ENVI"), (lfs, "Git LFS"),
                           (setup.corpus("real-world", "vips_analyze_t00740_tr1_segm.hdr"),
                            "Analyze"),
                           (setup.corpus("real-world", "oiio_softimage_bomb-40000.pic"),
                            "Softimage")):
        name = os.path.basename(picture)
        r = setup.oiio([setup.pixels_tool, picture, setup.path("x.f"), "--format", "radiance"],
                       check=False)
        text = (r.stdout + r.stderr).decode(errors="replace")
        checks.expect(r.returncode != 0 and "not a Radiance picture (it looks like" in text and
                      looks in text, "%s through the plugin: %r" % (name, text))
        rc, text = cli(["info", picture])
        checks.expect(rc != 0 and "not a Radiance picture (it looks like" in text and
                      looks in text, "%s through radiance-io: %r" % (name, text))
    checks.finish()


main()
