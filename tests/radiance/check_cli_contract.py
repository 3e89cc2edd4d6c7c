# SPDX-License-Identifier: Apache-2.0
"""The radiance-io command keeps its contract: `info --json` reports every documented key for
every corpus picture, with values recomputed here from the file's bytes (header lines, Radiance's
cumulative rules, resolution flags, EXIF orientation, data offset); `decode` to a file equals
decode to stdout; usage mistakes exit 2 and failures exit 1 with a message naming the file."""
import os

import radiance_tools as rt
from check_corpus_decode import corpus_pictures

KEYS = ["format", "model", "channels", "width", "height", "scanline_length", "scanline_count",
        "resolution", "flags", "orientation", "exposure", "colorcorr", "pixaspect", "primaries",
        "view", "software", "capdate", "gmt", "latlong", "frame", "ncomp", "wavelength_splits",
        "lines", "history", "data_offset"]
KNOWN = ("EXPOSURE=", "COLORCORR=", "PIXASPECT=", "PRIMARIES=", "VIEW=", "SOFTWARE=", "CAPDATE=",
         "GMT=", "LATLONG=", "FRAME=", "NCOMP=", "WAVELENGTH_SPLITS=")
VIEW_PROGRAMS = ("rpict", "rvu", "rpiece", "rxpiece", "pinterp", "rview")
# Spec A.3: resolution axis order and signs -> (flags, EXIF orientation).
ORIENTATION = {("-Y", "+X"): (6, 1), ("-Y", "-X"): (7, 2), ("+Y", "-X"): (5, 3),
               ("+Y", "+X"): (4, 4), ("+X", "+Y"): (0, 8), ("-X", "+Y"): (1, 7),
               ("-X", "-Y"): (3, 6), ("+X", "-Y"): (2, 5)}


def expected_info(data):
    head, res, _ = rt.split_picture(data)
    raw = [l for l in head.decode("latin-1").split("\n")[:-2]]
    if raw and raw[0].startswith("#?"):
        raw = raw[1:]
    lines = [l for l in raw if not l.startswith("FORMAT=")]
    formats = [l[7:].strip() for l in raw if l.startswith("FORMAT=")]
    e = {"lines": [l.rstrip("\r") for l in lines], "format": formats[-1] if formats else ""}
    e["history"] = [l.rstrip("\r") for l in lines if not l.startswith(KNOWN)]
    prod = lambda name: [float(l[len(name):].split()[0]) for l in lines if l.startswith(name)]
    e["exposure"] = 1.0
    for v in prod("EXPOSURE="):
        e["exposure"] *= v
    e["pixaspect"] = 1.0
    for v in prod("PIXASPECT="):
        e["pixaspect"] *= v
    cc = [1.0, 1.0, 1.0]
    for l in lines:
        if l.startswith("COLORCORR="):
            cc = [a * float(b) for a, b in zip(cc, l[10:].split()[:3])]
    e["colorcorr"] = cc
    prim = [l for l in lines if l.startswith("PRIMARIES=")]
    e["primaries"] = [float(v) for v in prim[-1][10:].split()[:8]] if prim else None
    ncomp = [int(l[6:]) for l in lines if l.startswith("NCOMP=")]
    e["ncomp"] = ncomp[-1] if ncomp else None
    model = {"": "rgb", "32-bit_rle_rgbe": "rgb", "32-bit_rle_xyze": "xyz",
             "Radiance_spectra": "spectral"}[e["format"]]
    e["model"] = model
    e["channels"] = e["ncomp"] if model == "spectral" else 3
    words = res.decode().split()
    (s1, n1, s2, n2) = words
    e["flags"], e["orientation"] = ORIENTATION[(s1, s2)]
    sizes = {s1[1]: int(n1), s2[1]: int(n2)}
    e["width"], e["height"] = sizes["X"], sizes["Y"]
    e["scanline_count"], e["scanline_length"] = int(n1), int(n2)
    e["resolution"] = res.decode().rstrip("\n").rstrip("\r")
    e["data_offset"] = len(head) + len(res)
    has_view = any(l.startswith("VIEW=") or os.path.basename(l.split()[0] if l.split() else "")
                   .startswith(VIEW_PROGRAMS) for l in lines)
    return e, has_view


def close(a, b):
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return a is not None and b is not None and abs(a - b) <= 1e-9 * max(1, abs(b))
    return a == b


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    io = rt.RadianceIo(args.radiance_io)
    problems = []
    pictures = []
    if rt.optional_reference(os.path.join(args.shared, "corpus"), "the shared corpus"):
        pictures = corpus_pictures(args.shared)
    for path in pictures:
        info = io.info(path)
        missing = [k for k in KEYS if k not in info]
        if missing:
            problems.append("%s: info lacks %s" % (path, missing))
            continue
        with open(path, "rb") as f:
            want, has_view = expected_info(f.read())
        for key, value in want.items():
            got = info[key]
            if key in ("lines", "history", "resolution"):
                got = [l.rstrip("\r") for l in got] if isinstance(got, list) else got.rstrip("\r")
            if not close(got, value):
                problems.append("%s: %s = %r, expected %r" % (path, key, info[key], value))
        if (info["view"] is not None) != has_view:
            problems.append("%s: view %r but the header %s view lines"
                            % (path, info["view"], "has" if has_view else "has no"))
    with rt.workdir() as work:
        # decode to a file equals decode to stdout.
        f32 = os.path.join(work, "out.f32")
        pic = os.path.join(work, "pic.hdr")
        raw = os.path.join(work, "in.f")
        import numpy as np
        np.arange(4 * 3 * 3, dtype="<f4").tofile(raw)
        io.encode(raw, 4, 3, pic, ["--header", "EXPOSURE=2", "--header", "EXPOSURE=3",
                                   "--header", "my history"])
        info = io.info(pic)
        if info["exposure"] != 6 or "my history" not in info["history"]:
            problems.append("encode --header: info %r" % info)
        io.run(["decode", pic, f32])
        with open(f32, "rb") as f:
            if f.read() != io.decode(pic):
                problems.append("decode to a file differs from decode to stdout")
        # Exit codes.
        usage = [[], ["no-such-command"], ["decode", pic], ["encode", raw, "4", pic],
                 ["encode", raw, "four", "3", pic], ["info"]]
        for argv in usage:
            r = io.run(argv, check=False)
            if r.returncode != 2:
                problems.append("radiance-io %s: exit %d, expected 2 (usage)" % (argv, r.returncode))
        missing = os.path.join(work, "missing.hdr")
        truncated = os.path.join(work, "truncated.hdr")
        with open(pic, "rb") as f:
            whole = f.read()
        with open(truncated, "wb") as f:
            f.write(whole[:-5])
        failing = [(["decode", missing, f32], missing), (["info", missing], missing),
                   (["decode", truncated, f32], truncated),
                   (["encode", raw, "5", "3", os.path.join(work, "x.hdr")], raw)]
        for argv, name in failing:
            r = io.run(argv, check=False)
            message = r.stderr.decode()
            if r.returncode != 1 or name not in message:
                problems.append("radiance-io %s: exit %d, message %r; expected 1 naming %s"
                                % (argv, r.returncode, message.strip(), name))
        r = io.run(["decode", truncated, f32], check=False)
        if "byte" not in r.stderr.decode():
            problems.append("truncated decode: no byte offset in %r" % r.stderr.decode())
        # Other formats' files are named for what they are (signatures from their own specs).
        others = {"exr.hdr": (b"\x76\x2f\x31\x01\x02\0\0\0channels\0chlist\0" + bytes(200),
                              "an OpenEXR image"),
                  "png.hdr": (b"\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR" + bytes(40), "a PNG image"),
                  "lfs.hdr": (b"version https://git-lfs.github.com/spec/v1\noid sha256:00\n"
                              b"size 1234\n", "a Git LFS pointer")}
        for name, (data, kind) in others.items():
            path = os.path.join(work, name)
            with open(path, "wb") as f:
                f.write(data)
            for argv in (["info", path], ["decode", path, f32]):
                r = io.run(argv, check=False)
                message = r.stderr.decode()
                wanted = "%s: byte 0: not a Radiance picture (it looks like %s" % (path, kind)
                if r.returncode != 1 or wanted not in message:
                    problems.append("radiance-io %s: exit %d, message %r; expected 1 and %r"
                                    % (argv[0], r.returncode, message.strip(), wanted))
                failing.append((argv, path))
    print("cli contract: info keys and values checked on %d corpus pictures; exit codes on %d "
          "usage and %d failure cases" % (len(pictures), len(usage), len(failing)))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
