# SPDX-License-Identifier: Apache-2.0
"""Radiance's own readers accept everything `radiance-io encode` writes: RGBE and XYZE in all
eight orientations, flat and RLE widths (--min-rle 8 included), header variables and history
lines, and spectral pictures of 4..24 samples. getinfo must show the header lines and the
resolution line; pvalue must decode RGB/XYZ to exactly the floats radiance-io decodes (and honour
EXPOSURE with -o); rmtxop must read spectral pictures back sample for sample; pvalue must read them
too (it averages bands into RGB). Header views built from VIEW= lines and rendering command lines
must accumulate to the VIEW= line `rpict -vf` writes after reading the same header; header lines
longer than Radiance's line buffer must survive."""
import os

import radiance_tools as rt

ORIENTATIONS = ["-Y +X", "-Y -X", "+Y -X", "+Y +X", "+X +Y", "-X +Y", "-X -Y", "+X -Y"]
HEADER = ["EXPOSURE=2", "VIEW= -vtv -vp 1 2 3 -vd 0 1 0 -vh 30 -vv 20",
          "SOFTWARE= radiance-io cross-check", "a history line", "CAPDATE= 2026:12:14 01:02:03"]


VIEW_HEADERS = [
    ["VIEW= -vtv -vp 1 2 3", "VIEW= -vh 20"],
    ["rpict -vp 0 -6 1 -vd 0 1 0 -vh 40 -vv 30 -x 32 scene.oct", "VIEW= -vv 10"],
    ["/usr/local/bin/rvu -vtl -vh 12 -vv 8 scene.oct", "pfilt -x 10 -vh 99"],
    ["rpiece -vta -vh 180 -vv 180", "pinterp -vp 5 5 5 x.hdr x.z", "VIEW= -vs .25 -vl -.1"],
    ["VIEW= -vth -vo 1 -va 100 -vd 0 3 0"],
    ["rview -vp 1 1 1 -vd 1 0 0 -vu 0 1 0"],
    ["VIEW= -vtc -vh 360 -vv 90", "rxpiece -vh 300"],
    ["VIEW= -vtv -vp 1.234567891 2 3 -vd 0.6 0.8 0 -vh 33.33333"],
    ["oconv -vh 10 scene.rad", "myrpict -vh 11"],
    ["rpict -x 32 -vh 20 -y 10 -vv 30 -ab 1 -vp .5 -1e-3 +2 scene.oct"],
    ["VIEW= -vh 20 -x 10 -vv 30"],
    ["VIEW= -vh 4.5e1 -vv 3E1 -vp 1e2 -2.5e-1 0"],
    ["VIEW= -vtv", "VIEW=-vh 33", "VIEW=  -vv 44"],
    ["rpict -vtv -vh 20 -vv 20 -vp 0 0 0 scene.oct", "rpict -vh 25 scene.oct"],
]


def values_for(np, rng, w, h, channels):
    px = np.ldexp(rng.random((w * h, channels)), rng.integers(-20, 20, size=(w * h, 1)))
    px[rng.random(w * h) < 0.3] = px[0]  # some runs
    return px.astype("<f4")


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    import numpy as np
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    rng = np.random.default_rng(5)
    problems = []
    pictures = samples = 0
    with rt.workdir() as work:
        floats = os.path.join(work, "in.f")
        cases = []
        for model in ("rgb", "xyz"):
            for res in ORIENTATIONS:
                for (w, h) in ((1, 1), (9, 4), (17, 3), (40, 7), (33000, 2)):
                    cases.append((model, res, w, h, []))
        for w in (8, 12, 16):
            cases.append(("rgb", "-Y +X", w, 5, ["--min-rle", "8"]))
        for n in (4, 6, 9, 24):
            for (w, h) in ((3, 2), (20, 5)):
                cases.append(("spectral", "-Y +X", w, h, ["--spectral", str(n)]))
        for i, (model, res, w, h, extra) in enumerate(cases):
            channels = int(extra[1]) if model == "spectral" else 3
            data = values_for(np, rng, w, h, channels)
            data.tofile(floats)
            out = os.path.join(work, "pic%d.hdr" % i)
            opts = list(extra) + ["--resolution", res]
            if model == "xyz":
                opts.append("--xyze")
            for line in HEADER:
                opts += ["--header", line]
            io.encode(floats, w, h, out, opts)
            what = "%s %s %dx%d %s" % (model, res, w, h, " ".join(extra))
            # getinfo: header lines present, in order, and the resolution line as written.
            shown = [l[1:] for l in rad.run(["getinfo", out]).decode().split("\n") if l.startswith("\t")]
            positions = [shown.index(l) if l in shown else -1 for l in HEADER]
            if -1 in positions or positions != sorted(positions):
                problems.append("%s: getinfo shows %r" % (what, shown))
            fmt = {"rgb": "FORMAT=32-bit_rle_rgbe", "xyz": "FORMAT=32-bit_rle_xyze",
                   "spectral": "FORMAT=Radiance_spectra"}[model]
            if fmt not in shown or shown.index(fmt) != len([l for l in shown if l]) - 1:
                problems.append("%s: FORMAT line missing or not last: %r" % (what, shown))
            res_line = rad.run(["getinfo", "-d", out]).decode().split(": ", 1)[1].strip()
            if res_line.split()[0::2] != res.split():
                problems.append("%s: getinfo -d says %r" % (what, res_line))
            ours = io.decode(out)
            halved = (np.frombuffer(ours, "<f4") / np.float32(2)).astype("<f4").tobytes()
            if model == "spectral":
                # rmtxop divides by the EXPOSURE=2 of the header.
                theirs = rad.run(["getinfo", "-"], stdin=rad.run(["rmtxop", "-ff", out]))
                diff = rt.first_difference(halved, theirs)
                if diff:
                    problems.append("%s: rmtxop -ff reads %s" % (what, diff))
                rgb = np.frombuffer(rad.pvalue_floats(out), "<f4")
                if rgb.size != w * h * 3 or not np.isfinite(rgb).all():
                    problems.append("%s: pvalue read %d samples" % (what, rgb.size))
                if "NCOMP=%s" % extra[1] not in shown:
                    problems.append("%s: no NCOMP line: %r" % (what, shown))
            else:
                diff = rt.first_difference(ours, rad.pvalue_floats(out))
                if diff:
                    problems.append("%s: pvalue -df reads %s" % (what, diff))
                original = rad.run(["pvalue", "-o", "-h", "-H", "-df", out])
                diff = rt.first_difference(original, halved)
                if diff:
                    problems.append("%s: pvalue -o (EXPOSURE=2) gives %s" % (what, diff))
            pictures += 1
            samples += len(ours) // 4
        views = 0
        for i, lines in enumerate(VIEW_HEADERS):
            np.full(3, 0.5, dtype="<f4").tofile(floats)
            out = os.path.join(work, "view%d.hdr" % i)
            opts = []
            for line in lines:
                opts += ["--header", line]
            io.encode(floats, 1, 1, out, opts)
            ours_view = io.info(out)["view"]
            theirs_view = rt.view_by_rpict(rad, work, out)
            if ours_view != theirs_view:
                problems.append("header %r: view %r, rpict -vf accumulates %r"
                                % (lines, ours_view, theirs_view))
            views += 1
        # Header lines longer than Radiance's 2047-byte line buffer: getinfo must show them
        # whole and pvalue must still see the EXPOSURE line that follows.
        for length in (2046, 2047, 2048, 5000, 70000):
            long_line = "L" * (length - 1) + "!"
            np.full(6, 0.5, dtype="<f4").tofile(floats)
            out = os.path.join(work, "long%d.hdr" % length)
            io.encode(floats, 2, 1, out, ["--header", long_line, "--header", "EXPOSURE=2"])
            shown = [l[1:] for l in rad.run(["getinfo", out]).decode().split("\n")
                     if l.startswith("\t")]
            if long_line not in shown:
                problems.append("a %d-character header line: getinfo shows lines of %s characters"
                                % (length, [len(l) for l in shown]))
            halved = np.frombuffer(rad.run(["pvalue", "-o", "-h", "-H", "-df", out]), "<f4")
            if not np.array_equal(halved, np.frombuffer(io.decode(out), "<f4") / 2):
                problems.append("a %d-character header line: pvalue -o misses EXPOSURE" % length)
    print("view accumulation: %d headers agree with rpict -vf; 5 long header lines read whole"
          % views)
    print("tools read ours: %d pictures (8 orientations x RGB/XYZ x 5 sizes, min-rle 8, "
          "spectral N=4..24) read by getinfo and pvalue/rmtxop, %d float samples identical"
          % (pictures, samples))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
