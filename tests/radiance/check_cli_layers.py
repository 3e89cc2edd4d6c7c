# SPDX-License-Identifier: Apache-2.0
"""radiance-io info, decode and encode on render layers and matrices, against Radiance's own tools.

Decode: every depth, normal and identifier map and z-buffer of the shared corpus (radiance-aov)
against the decodes Radiance's tools made of them (rcode_depth -r and -p, rcode_norm -r, rcode_ident
-r -n, the z-buffer's own floats), and every ascii, float and double matrix against rmtxop -ff run
here. Then layers made here, at sizes, orientations and REFDEPTH values of their own, by Radiance's
encoders (the reference tools, built by the test radiance_reference_tools) from random floats:
radiance-io's decode of them against rcode_depth -r / -p and rcode_norm -r, and radiance-io's encode
of the same floats, given the header lines the encoder wrote, against the encoder's output byte for
byte (rcode_depth, rcode_norm, rmtxop in each FORMAT it writes). info --json is checked against
what is read here from the file's bytes: header lines, REFDEPTH, VIEW, resolution line, the
identifier table after the indices, NROWS/NCOLS/NCOMP/BigEndian.
"""
import json
import os
import subprocess

import radiance_tools as rt

VIEW = "-vtv -vp 0 -6 1 -vd 0 1 -0.1 -vu 0 0 1 -vh 40 -vv 30"
# Radiance's resolution axes -> EXIF orientation (spec A.3).
ORIENTATION = {("-Y", "+X"): 1, ("-Y", "-X"): 2, ("+Y", "-X"): 3, ("+Y", "+X"): 4,
               ("+X", "+Y"): 8, ("-X", "+Y"): 7, ("-X", "-Y"): 6, ("+X", "-Y"): 5}


def split_header(data):
    """(header lines without the id line, offset after the empty line), per the spec."""
    end = data.index(b"\n\n") + 2
    lines = data[:end - 2].decode("latin-1").split("\n")
    if lines and lines[0].startswith("#?"):
        lines = lines[1:]
    return lines, end


def resolution_line(data, offset):
    nl = data.index(b"\n", offset)
    return data[offset:nl].decode(), nl + 1


def expected_raster(line):
    s1, n1, s2, n2 = line.split()
    sizes = {s1[1]: int(n1), s2[1]: int(n2)}
    return {"width": sizes["X"], "height": sizes["Y"], "scanline_count": int(n1),
            "scanline_length": int(n2), "orientation": ORIENTATION[(s1, s2)]}


def last_value(lines, name):
    values = [l[len(name) + 1:] for l in lines if l.startswith(name + "=")]
    return values[-1] if values else None


class Check:
    def __init__(self, io, rad, ref_bin, work):
        self.io, self.rad, self.ref_bin, self.work = io, rad, ref_bin, work
        self.problems = []
        self.counts = {}

    def count(self, what):
        self.counts[what] = self.counts.get(what, 0) + 1

    def ref(self, args, stdin=None, folder=None):
        """The output of a reference tool (args[0] names it; from pyradiance's folder when
        `folder` says so). It goes to a file, not a pipe: Radiance's encoders pad the FORMAT line
        only when their output can tell its offset (ftell), as a file can and a pipe cannot."""
        cmd = [os.path.join(folder or self.ref_bin, args[0])] + [str(a) for a in args[1:]]
        out_path = os.path.join(self.work, "ref.out")
        with open(out_path, "wb") as out:
            r = subprocess.run(cmd, input=stdin, stdout=out, stderr=subprocess.PIPE,
                               env=self.rad.env, timeout=300)
        if r.returncode != 0:
            rt.fail("%s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr.decode()))
        with open(out_path, "rb") as f:
            return f.read()

    def same(self, what, ours, theirs):
        diff = rt.first_difference(ours, theirs)
        if diff:
            self.problems.append("%s: %s" % (what, diff))

    def info(self, path, extra=()):
        return json.loads(self.io.run(["info", path, "--json"] + list(extra)).stdout)

    def check_fields(self, path, info, want):
        for key, value in want.items():
            if info.get(key) != value:
                self.problems.append("%s: info %s = %r, expected %r"
                                     % (path, key, info.get(key), value))

    # ---- info against the bytes ----

    def header_info(self, path, kind, data):
        lines, end = split_header(data)
        info = self.info(path)
        view = last_value(lines, "VIEW")
        want = {"kind": kind, "lines": [l for l in lines if not l.startswith("FORMAT=")],
                # A matrix without FORMAT= is text, as rmtxop takes it.
                "format": (last_value(lines, "FORMAT") or "ascii").strip()}
        if view is not None:
            # One VIEW line with every option, as the encoders copy it from rtrace.
            got = info.get("view") or ""
            if got.split()[:2] != view.split()[:2]:
                self.problems.append("%s: view %r, header VIEW=%r" % (path, got, view))
        elif info.get("view") is not None:
            self.problems.append("%s: view %r without a VIEW line" % (path, info["view"]))
        self.check_fields(path, info, want)
        return info, lines, end

    def raster_info(self, path, kind, data):
        info, lines, end = self.header_info(path, kind, data)
        if last_value(lines, "NROWS") is None:
            line, end = resolution_line(data, end)
            self.check_fields(path, info, expected_raster(line))
        else:
            self.check_fields(path, info, {"width": int(last_value(lines, "NCOLS")),
                                           "height": int(last_value(lines, "NROWS")),
                                           "resolution": None})
        return info, lines, end

    def depth_info(self, path, data):
        info, lines, _ = self.raster_info(path, "depth", data)
        refdepth = last_value(lines, "REFDEPTH")
        if refdepth is not None:
            number, _, unit = refdepth.partition("/")
            self.check_fields(path, info, {"refdepth": refdepth, "reference_depth": float(number),
                                           "depth_unit": unit or None})
        self.count("depth info")

    def identifier_info(self, path, data):
        info, lines, end = self.raster_info(path, "identifier", data)
        bits = {"8-bit_indexed_name": 8, "16-bit_indexed_name": 16,
                "24-bit_indexed_name": 24}[info["format"]]
        table = data[end + info["width"] * info["height"] * bits // 8:]
        names = [n.decode("latin-1") for n in table.split(b"\0")[:-1]]
        self.check_fields(path, info, {"index_bits": bits, "identifier_count": len(names),
                                       "identifiers": names})
        self.count("identifier info")
        return names

    def matrix_info(self, path, data):
        info, lines, _ = self.header_info(path, "matrix", data)
        big = last_value(lines, "BigEndian")
        fmt = info["format"]
        order = None if fmt == "ascii" else ("big-endian" if big and big.startswith("1")
                                             else "little-endian")
        self.check_fields(path, info, {"rows": int(last_value(lines, "NROWS")),
                                       "columns": int(last_value(lines, "NCOLS")),
                                       "components": int(last_value(lines, "NCOMP") or 3),
                                       "byte_order": order})
        self.count("matrix info")

    # ---- the corpus ----

    def corpus(self, aov):
        import numpy as np
        pairs = [("layers", "layers_ref"), ("pipeline", "pipeline_ref")]
        for folder, refs in pairs:
            for name in sorted(os.listdir(os.path.join(aov, folder))):
                path = os.path.join(aov, folder, name)
                stem, ext = os.path.splitext(name)
                with open(path, "rb") as f:
                    data = f.read()
                ref = os.path.join(aov, refs, stem + ".f32")
                if ext == ".dpt":
                    self.depth_info(path, data)
                    self.same(path, self.io.decode(path), open(ref, "rb").read())
                    self.count("depth decode")
                elif ext == ".nrm" and os.path.exists(ref):
                    self.raster_info(path, "normal", data)
                    self.same(path, self.io.decode(path), open(ref, "rb").read())
                    self.count("normal decode")
                elif ext == ".idx":
                    names = self.identifier_info(path, data)
                    want = np.loadtxt(os.path.join(aov, refs, stem + ".ndx.txt"), dtype="<u4")
                    self.same(path, self.io.decode(path), want.astype("<u4").tobytes())
                    table = open(os.path.join(aov, refs, stem + ".table.txt")).read()
                    for n in names:
                        if n not in table:
                            self.problems.append("%s: %r not in rcode_ident -r -l's table"
                                                 % (path, n))
                    self.count("identifier decode")
        wpos = os.path.join(aov, "layers", "d_firstsurf.dpt")
        self.same(wpos + " --world-positions",
                  self.io.decode(wpos, ["--world-positions"]),
                  open(os.path.join(aov, "layers_ref", "d_firstsurf.wpos.f32"), "rb").read())
        self.count("world positions")
        for name in ("rpict", "rxpict", "rtpict_spec"):
            path = os.path.join(aov, "pictures", name + ".zbf")
            info = self.info(path)
            with open(os.path.join(aov, "pictures", name + (".hsr" if "spec" in name
                                                            else ".hdr")), "rb") as f:
                pic = f.read()
            line, _ = resolution_line(pic, split_header(pic)[1])
            self.check_fields(path, info, dict(expected_raster(line), kind="zbuffer"))
            self.same(path, self.io.decode(path), open(path, "rb").read())
            self.count("zbuffer")
        for name in sorted(os.listdir(os.path.join(aov, "matrices"))):
            path = os.path.join(aov, "matrices", name)
            with open(path, "rb") as f:
                data = f.read()
            if not name.endswith(".mtx") or b"FORMAT=32-bit" in data or b"spectra" in data:
                continue  # RGBE, XYZE and spectra matrices are pictures, checked as such
            self.matrix_info(path, data)
            self.same(path, self.io.decode(path),
                      self.rad.run(["getinfo", "-"], stdin=self.rad.run(["rmtxop", "-ff", path])))
            self.count("matrix decode")

    # ---- made here ----

    def made_here(self, work):
        import numpy as np
        rng = np.random.default_rng(19)
        cases = [(23, 17, "-Y +X", "2.5/m"), (9, 31, "+X -Y", "1/meter"), (40, 7, "+Y -X", "0.75")]
        for width, height, axes, refdepth in cases:
            a1, a2 = axes.split()
            n1, n2 = (height, width) if a1[1] == "Y" else (width, height)
            res = "%s %d %s %d" % (a1, n1, a2, n2)
            depths = rng.uniform(0.01, 20, width * height).astype("<f4")
            depths[:4] = [0, float(refdepth.split("/")[0]), 1e12, np.inf]
            raw = os.path.join(work, "depth.f32")
            depths.tofile(raw)
            # rcode_depth reads the input's header and resolution line, as from rtrace.
            src = ("#?RADIANCE\nVIEW= %s\nFORMAT=float\n\n%s\n" % (VIEW, res)).encode()
            theirs = self.ref(["rcode_depth", "-d", refdepth, "-ff"], stdin=src + depths.tobytes())
            dpt = os.path.join(work, "theirs.dpt")
            with open(dpt, "wb") as f:
                f.write(theirs)
            self.depth_info(dpt, theirs)
            self.same("decode of rcode_depth -d %s %s" % (refdepth, res), self.io.decode(dpt),
                      self.ref(["rcode_depth", "-r", "-ff", "-ho", "-Ho", dpt]))
            self.same("world positions of %s" % res, self.io.decode(dpt, ["--world-positions"]),
                      self.ref(["rcode_depth", "-p", "-ff", "-ho", "-Ho", dpt]))
            self.encode_same("depth %s %s" % (refdepth, res), theirs, raw, width, height,
                             ["--depth", refdepth, "--resolution", "%s %s" % (a1, a2)], work)
            self.count("depth made here")

            normals = rng.normal(size=(width * height, 3)).astype("<f4")
            normals[0] = 0
            normals[1] = [0, 0, -3]
            raw = os.path.join(work, "normals.f32")
            normals.tofile(raw)
            src = ("#?RADIANCE\nVIEW= %s\nFORMAT=float\n\n%s\n" % (VIEW, res)).encode()
            theirs = self.ref(["rcode_norm", "-ff"], stdin=src + normals.tobytes())
            nrm = os.path.join(work, "theirs.nrm")
            with open(nrm, "wb") as f:
                f.write(theirs)
            self.raster_info(nrm, "normal", theirs)
            self.same("decode of rcode_norm %s" % res, self.io.decode(nrm),
                      self.ref(["rcode_norm", "-r", "-ff", "-ho", "-Ho", nrm]))
            self.encode_same("normals %s" % res, theirs, raw, width, height,
                             ["--normals", "--resolution", "%s %s" % (a1, a2)], work)
            self.count("normals made here")

        pool = ["floor", "wall 1", "*", "a_much_longer_identifier.with.dots", "sky"]
        pool += ["box.%d" % i for i in range(300)]
        for bits, count in ((8, 5), (16, 300), (24, 305)):
            width, height = 13, 11
            ids = [pool[i] for i in rng.integers(0, count, width * height)]
            text = os.path.join(work, "ids.txt")
            with open(text, "w") as f:
                f.write("\n".join(ids) + "\n")
            idx = os.path.join(work, "theirs.idx")
            self.ref(["rcode_ident", "-%d" % bits, "-h", "-x", width, "-y", height, text, idx])
            with open(idx, "rb") as f:
                data = f.read()
            names = self.identifier_info(idx, data)
            want = np.array(self.ref(["rcode_ident", "-r", "-n", "-h", "-H", idx]).split(),
                            dtype="<u4")
            self.same("decode of rcode_ident -%d" % bits, self.io.decode(idx), want.tobytes())
            got = [names[i] if i < len(names) else None
                   for i in np.frombuffer(self.io.decode(idx), "<u4")]
            if got != ids:
                self.problems.append("rcode_ident -%d: indices and table do not give the names "
                                     "that went in" % bits)
            self.count("identifiers made here")

        values = rng.uniform(-5, 100, (4, 5, 3)).astype("<f4")
        raw = os.path.join(work, "m.f32")
        values.tofile(raw)
        src = os.path.join(work, "m_src.mtx")
        with open(src, "wb") as f:
            f.write(b"#?RADIANCE\nNROWS=4\nNCOLS=5\nNCOMP=3\nFORMAT=float\n\n" + values.tobytes())
        for letter, fmt in (("a", "ascii"), ("f", "float"), ("d", "double"),
                            ("c", "32-bit_rle_rgbe")):
            theirs = self.ref(["rmtxop", "-f" + letter, src], folder=self.rad.bin)
            self.encode_same("matrix " + fmt, theirs, raw, 5, 4, ["--matrix", fmt], work)
            self.count("matrix encode")

    def contract(self, aov, work):
        """Options that do not fit the file are usage errors (2); a z-buffer that cannot be sized
        fails (1) naming the file."""
        nrm = os.path.join(aov, "layers", "perturbed.nrm")
        raw = os.path.join(work, "z.f32")
        with open(raw, "wb") as f:
            f.write(bytes(4 * 6))
        lone = os.path.join(work, "lone.zbf")
        with open(lone, "wb") as f:
            f.write(bytes(4 * 6))
        out = os.path.join(work, "x.out")
        cases = [(["decode", nrm, out, "--world-positions"], 2, None),
                 (["decode", nrm, out, "--no-offset"], 2, None),
                 (["encode", raw, 3, 2, out, "--depth", "1", "--normals"], 2, None),
                 (["encode", raw, 3, 2, out, "--components", 2], 2, None),
                 (["encode", raw, 3, 2, out, "--matrix", "floats"], 2, None),
                 (["encode", raw, 3, 2, out, "--depth", "-1/m"], 1, None),
                 (["info", lone], 1, lone),
                 (["info", lone, "--zbuffer-resolution", "-Y 3 +X 3"], 1, lone)]
        for argv, code, name in cases:
            r = self.io.run(argv, check=False)
            message = r.stderr.decode()
            if r.returncode != code or (name and name not in message):
                self.problems.append("radiance-io %s: exit %d (%r), expected %d"
                                     % (" ".join(map(str, argv)), r.returncode, message, code))
            self.count("contract case")
        info = self.info(lone, ["--zbuffer-resolution", "+X 3 -Y 2"])
        self.check_fields(lone, info, {"kind": "zbuffer", "width": 3, "height": 2,
                                       "orientation": 5, "size_from": "--zbuffer-resolution"})

    def encode_same(self, what, theirs, raw, width, height, options, work):
        """radiance-io encode of `raw`, given the header lines `theirs` has (but those the writer
        sets itself), must be `theirs` byte for byte."""
        lines, _ = split_header(theirs)
        own = ("FORMAT=", "REFDEPTH=", "NROWS=", "NCOLS=", "NCOMP=", "BigEndian=")
        header = []
        for line in lines:
            if line and not line.startswith(own):
                header += ["--header", line]
        out = os.path.join(work, "ours.out")
        self.io.encode(raw, width, height, out, options + ["--no-history"] + header)
        with open(out, "rb") as f:
            ours = f.read()
        if ours != theirs:
            at = next((i for i, (x, y) in enumerate(zip(ours, theirs)) if x != y),
                      min(len(ours), len(theirs)))
            self.problems.append("encode %s: differs from Radiance's at byte %d (%d vs %d bytes)"
                                 % (what, at, len(ours), len(theirs)))


def main():
    args = rt.arguments(__doc__, need_shared=True)
    rt.require_numpy()
    rad = rt.Radiance()
    ref = os.environ.get("RADIANCE_REF_DIR", "")
    for tool in ("rcode_depth", "rcode_norm", "rcode_ident"):
        if not ref or not os.access(os.path.join(ref, "bin", tool), os.X_OK):
            rt.missing("Radiance's reference tool %s (built into RADIANCE_REF_DIR by the test "
                       "radiance_reference_tools)" % tool)
    aov = os.path.join(args.shared, "corpus", "radiance-aov")
    if not os.path.isdir(aov):
        rt.missing("the render layer corpus (%s)" % aov)
    with rt.workdir() as work:
        check = Check(rt.RadianceIo(args.radiance_io), rad, os.path.join(ref, "bin"), work)
        check.corpus(aov)
        check.made_here(work)
        check.contract(aov, work)
    print("cli layers: " + ", ".join("%d %s" % (n, what) for what, n in sorted(
        check.counts.items())))
    if check.problems:
        for p in check.problems[:30]:
            print("FAIL: " + p)
        rt.fail("%d problems" % len(check.problems))


if __name__ == "__main__":
    main()
