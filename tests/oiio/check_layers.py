# SPDX-License-Identifier: Apache-2.0
"""Render layers and matrices through OpenImageIO, against Radiance's own decoders.

Scenes are rendered here, at test time: rtpict (Radiance's reference tools, built by the test
radiance_reference_tools) writes a picture, depth maps, normal maps and identifier maps in two
views, sizes and reference depths; rpict writes a picture with its z-buffer; rmtxop turns a matrix
of random numbers into each FORMAT it writes. Read through the plugin (ImageInput, ImageCache,
oiiotool), every layer must equal what Radiance's decoders give for the same file, bit for bit:
rcode_depth -r and -p (world positions), rcode_norm -r, rcode_ident -r (indices and names), rmtxop
-ff (matrices); z-buffers the floats of the file itself. Also: the channel names and types, the
metadata (reference depth and unit, the identifier table) and that it survives OpenEXR, files
opened by content under other names, the oiiotool workflow that puts a picture, its depth and its
normals in one EXR, and errors that name the file.

Writing: depth and normals from OpenEXR (as read back from the plugin's own EXRs, scaled so that
they are not values a code decodes to) written as .dpt and .nrm, by extension and by
-o:fileformatname=radiance with rad:Layer, must decode (rcode_depth -r, rcode_norm -r) exactly as
what Radiance's own encoders (rcode_depth -d REF -ff, rcode_norm -ff) make of the same floats, and
a depth map through OpenEXR and back must decode as the original.
"""
import json
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

# (what, view, x, y, rtpict -d value or None)
RENDERS = [
    ("perspective", ["-vtv", "-vp", "0", "-6", "1", "-vd", "0", "1", "-0.1", "-vu", "0", "0", "1",
                     "-vh", "40", "-vv", "30"], 40, 30, "2.5/m"),
    ("parallel", ["-vtl", "-vp", "0", "-6", "3", "-vd", "0", "1", "-0.5", "-vu", "0", "0", "1",
                  "-vh", "8", "-vv", "12"], 24, 36, None),
]


class Reference:
    """Radiance's reference tools (rcode_*, rtpict) and pyradiance's programs on one PATH."""

    def __init__(self, setup):
        ref = os.environ.get("RADIANCE_REF_DIR", "")
        for tool in ("rcode_depth", "rcode_norm", "rcode_ident", "rtpict"):
            if not ref or not os.access(os.path.join(ref, "bin", tool), os.X_OK):
                s.missing("Radiance's reference tool %s (built into RADIANCE_REF_DIR by the test "
                          "radiance_reference_tools)" % tool)
        self.env = dict(setup.rad.env)
        self.env["PATH"] = os.pathsep.join([os.path.join(ref, "bin"), setup.rad.bin,
                                            self.env.get("PATH", "")])

    def run(self, args, cwd, stdout=None):
        import subprocess
        out = open(stdout, "wb") if stdout else subprocess.PIPE
        try:
            r = subprocess.run([str(a) for a in args], stdout=out, stderr=subprocess.PIPE,
                               cwd=cwd, env=self.env, timeout=300)
        finally:
            if stdout:
                out.close()
        if r.returncode != 0:
            s.fail("%s exited %d: %s" % (" ".join(str(a) for a in args), r.returncode,
                                         r.stderr.decode(errors="replace")))
        return r.stdout


def pixels(setup, image, hints=(), fmt=None, cache=False):
    """(info, array rows x columns x channels) through oiio_pixels (floats; uint32 for uint)."""
    import numpy as np
    out = setup.path("pixels.f")
    cmd = [setup.pixels_tool, image, out]
    if fmt:
        cmd += ["--format", fmt]
    if cache:
        cmd.append("--cache")
    for hint in hints:
        cmd += ["--hint", hint]
    r = setup.oiio(cmd, check=False)
    if r.returncode != 0:
        return {"error": r.stderr.decode(errors="replace")}, None
    info = json.loads(r.stdout.decode())
    data = np.fromfile(out, dtype="<u4" if info["type"] == "uint" else "<f4")
    return info, data.reshape(info["height"], info["width"], info["channels"])


def floats(path):
    import numpy as np
    return np.fromfile(path, dtype="<f4")


def check_depth(setup, ref, checks, dpt, refdepth):
    name = os.path.basename(dpt)
    theirs = setup.path("theirs.f")
    ref.run(["rcode_depth", "-r", "-ff", "-ho", "-Ho", dpt], setup.dir, stdout=theirs)
    for cache in (False, True):
        info, ours = pixels(setup, dpt, cache=cache)
        if not checks.expect(ours is not None, "%s does not open: %s" % (name, info.get("error"))):
            return
        how = "ImageCache" if cache else "ImageInput"
        checks.expect(info["format"] == "radiance", "%s: read by %s" % (name, info["format"]))
        checks.expect(info["names"] == ["Z"], "%s: channels %s" % (name, info["names"]))
        diff = s.same_bits(ours, floats(theirs))
        checks.expect(diff is None, "%s (%s) against rcode_depth -r: %s" % (name, how, diff))
    attrs = info["attributes"]
    checks.expect(attrs.get("rad:Layer") == "depth", "%s: rad:Layer %r" % (name, attrs))
    checks.expect(attrs.get("rad:REFDEPTH") == (refdepth or "1"),
                  "%s: rad:REFDEPTH %r" % (name, attrs.get("rad:REFDEPTH")))
    unit = refdepth.split("/", 1)[1] if refdepth else None
    checks.expect(attrs.get("rad:DepthUnit") == unit,
                  "%s: rad:DepthUnit %r, not %r" % (name, attrs.get("rad:DepthUnit"), unit))
    checks.expect("rad:VIEW" in attrs, "%s: no rad:VIEW" % name)
    ref.run(["rcode_depth", "-p", "-ff", "-ho", "-Ho", dpt], setup.dir, stdout=theirs)
    info, ours = pixels(setup, dpt, hints=["radiance:world_positions=1"])
    if checks.expect(ours is not None, "%s world positions: %s" % (name, info.get("error"))):
        checks.expect(info["names"] == ["P.X", "P.Y", "P.Z"],
                      "%s world positions: channels %s" % (name, info["names"]))
        diff = s.same_bits(ours, floats(theirs))
        checks.expect(diff is None, "%s world positions against rcode_depth -p: %s" % (name, diff))


def check_normals(setup, ref, checks, nrm):
    name = os.path.basename(nrm)
    theirs = setup.path("theirs.f")
    ref.run(["rcode_norm", "-r", "-ff", "-ho", "-Ho", nrm], setup.dir, stdout=theirs)
    info, ours = pixels(setup, nrm)
    if not checks.expect(ours is not None, "%s does not open: %s" % (name, info.get("error"))):
        return
    checks.expect(info["names"] == ["N.X", "N.Y", "N.Z"], "%s: channels %s" % (name, info["names"]))
    diff = s.same_bits(ours, floats(theirs))
    checks.expect(diff is None, "%s against rcode_norm -r: %s" % (name, diff))


def check_identifiers(setup, ref, checks, idx):
    name = os.path.basename(idx)
    info, ours = pixels(setup, idx)
    if not checks.expect(ours is not None, "%s does not open: %s" % (name, info.get("error"))):
        return
    checks.expect(info["names"] == ["ID"] and info["type"] == "uint",
                  "%s: channels %s of %s" % (name, info["names"], info["type"]))
    indices = [int(v) for v in ours.ravel()]
    theirs = ref.run(["rcode_ident", "-r", "-n", "-h", "-H", idx], setup.dir).decode().split("\n")
    checks.expect([int(t) for t in theirs if t] == indices,
                  "%s: indices differ from rcode_ident -r -n" % name)
    table = info["attributes"].get("rad:Identifiers")
    table = [table] if isinstance(table, str) else table
    labels = ref.run(["rcode_ident", "-r", "-h", "-H", idx], setup.dir).decode().split("\n")[:-1]
    ours_labels = [table[i] if table and i < len(table) else None for i in indices]
    checks.expect(ours_labels == labels,
                  "%s: rad:Identifiers[ID] differ from rcode_ident -r's names" % name)


def render_layers(setup, ref, what, view, x, y, refdepth):
    folder = setup.path("layers_" + what)
    depth = ["-d", refdepth] if refdepth else []
    # rsplit does not wait for the encoders it starts, so rtpict may return before they finish;
    # they hold its stderr, so reading that to its end waits for them.
    ref.run(["rtpict", "-n", "1"] + view + ["-x", x, "-y", y, "-pa", "0", "-pj", "0", "-ab", "0"] +
            depth + ["-ovlLnNsmM", folder, setup.path("scene.oct")], setup.dir)
    return folder


def check_layers(setup, ref, checks):
    for what, view, x, y, refdepth in RENDERS:
        folder = render_layers(setup, ref, what, view, x, y, refdepth)
        for dpt in ("d_effective", "d_firstsurf"):
            check_depth(setup, ref, checks, os.path.join(folder, dpt + ".dpt"), refdepth)
        for nrm in ("perturbed", "unperturbed"):
            check_normals(setup, ref, checks, os.path.join(folder, nrm + ".nrm"))
        for idx in ("surface", "modifier", "material"):
            check_identifiers(setup, ref, checks, os.path.join(folder, idx + ".idx"))
        info, _ = pixels(setup, os.path.join(folder, "d_effective.dpt"))
        checks.expect((info.get("width"), info.get("height")) == (x, y),
                      "%s: %s is not %dx%d" % (what, info, x, y))
    return setup.path("layers_perspective")


def check_by_content(setup, checks, folder):
    """Layers under names no format claims open by what they hold, and by the format name."""
    for layer, names in (("d_effective.dpt", ["Z"]), ("perturbed.nrm", ["N.X", "N.Y", "N.Z"]),
                         ("surface.idx", ["ID"])):
        renamed = setup.path("layer_" + layer.replace(".", "_") + ".dat")
        shutil.copyfile(os.path.join(folder, layer), renamed)
        original = pixels(setup, os.path.join(folder, layer))[1]
        for fmt in (None, "radiance"):
            info, ours = pixels(setup, renamed, fmt=fmt)
            ok = ours is not None and info["names"] == names and s.same_bits(ours, original) is None
            checks.expect(ok, "%s named .dat (format %s): %s" % (layer, fmt, info))


def check_matrices(setup, ref, checks):
    import numpy as np
    rng = np.random.default_rng(7)
    rows, cols = 5, 7
    text = setup.path("m.txt")
    with open(text, "w") as f:
        f.write("#?RADIANCE\nNROWS=%d\nNCOLS=%d\nNCOMP=3\nFORMAT=ascii\n\n" % (rows, cols))
        for value in rng.uniform(-3, 1000, rows * cols * 3):
            f.write("%.7g\n" % value)
    made = {"ascii": ["-fa"], "float": ["-ff"], "double": ["-fd"]}
    grey = setup.path("m.grey.mtx")
    ref.run(["rmtxop", "-ff", "-c", "0.3", "0.6", "0.1", text], setup.dir, stdout=grey)
    files = [(grey, 1, ["Y"])]
    for fmt, option in made.items():
        path = setup.path("m.%s.smx" % fmt)
        ref.run(["rmtxop"] + option + [text], setup.dir, stdout=path)
        files.append((path, 3, ["R", "G", "B"]))
    # Named as no format is named, and in double: opened by content.
    dat = setup.path("coefficients.dat")
    shutil.copyfile(setup.path("m.double.smx"), dat)
    files.append((dat, 3, ["R", "G", "B"]))
    for path, ncomp, names in files:
        name = os.path.basename(path)
        data = ref.run(["rmtxop", "-ff", path], setup.dir)
        theirs = np.frombuffer(data[data.index(b"\n\n") + 2:], dtype="<f4")
        info, ours = pixels(setup, path)
        if not checks.expect(ours is not None, "%s does not open: %s" % (name, info.get("error"))):
            continue
        checks.expect((info["width"], info["height"], info["names"]) == (cols, rows, names),
                      "%s: %dx%d %s" % (name, info["width"], info["height"], info["names"]))
        diff = s.same_bits(ours, theirs)
        checks.expect(diff is None, "%s against rmtxop -ff: %s" % (name, diff))


def check_zbuffer(setup, checks):
    picture = setup.render("zview.hdr", ["-z", setup.path("zview.zbf")])
    info, ours = pixels(setup, setup.path("zview.zbf"))
    if checks.expect(ours is not None, "zview.zbf does not open: %s" % info.get("error")):
        checks.expect((info["width"], info["height"], info["names"]) == (32, 24, ["Z"]),
                      "zview.zbf: %s" % info)
        diff = s.same_bits(ours, floats(setup.path("zview.zbf")))
        checks.expect(diff is None, "zview.zbf against its own floats: %s" % diff)
    # Without the picture beside it: the size from a hint, or an error naming what was tried.
    lone = setup.path("lone.zbf")
    shutil.copyfile(setup.path("zview.zbf"), lone)
    info, ours = pixels(setup, lone)
    checks.expect(ours is None and "lone.hdr" in info["error"],
                  "a z-buffer without its picture: %s" % info)
    resolution = setup.resolution_line(picture)
    for hints in (["radiance:zbuffer_resolution=" + resolution],
                  ["radiance:zbuffer_picture=" + picture]):
        info, ours = pixels(setup, lone, hints=hints)
        checks.expect(ours is not None and s.same_bits(ours, floats(lone)) is None,
                      "z-buffer with %s: %s" % (hints, info))
    info, _ = pixels(setup, lone, hints=["radiance:zbuffer_resolution=-Y 24 +X 31"])
    checks.expect("error" in info and "lone.zbf" in info["error"],
                  "a z-buffer of the wrong size: %s" % info)


def check_exr_workflow(setup, checks, folder):
    """The compositor's EXR: picture, depth and normals in one file, metadata kept."""
    exr = setup.path("layers.exr")
    setup.oiio(["oiiotool", os.path.join(folder, "radiance.hdr"),
                os.path.join(folder, "d_effective.dpt"), "--chappend",
                os.path.join(folder, "perturbed.nrm"), "--chappend", "-o", exr], preload=True)
    info, ours = pixels(setup, exr)
    if not checks.expect(ours is not None, "layers.exr does not open: %s" % info.get("error")):
        return
    expected = {"R", "G", "B", "Z", "N.X", "N.Y", "N.Z"}
    checks.expect(set(info["names"]) == expected, "layers.exr channels %s" % info["names"])
    sources = {"Z": (os.path.join(folder, "d_effective.dpt"), 0)}
    for i, c in enumerate(("N.X", "N.Y", "N.Z")):
        sources[c] = (os.path.join(folder, "perturbed.nrm"), i)
    for channel, (path, index) in sources.items():
        if channel not in info["names"]:
            continue
        layer = pixels(setup, path)[1]
        diff = s.same_bits(ours[:, :, info["names"].index(channel)], layer[:, :, index])
        checks.expect(diff is None, "layers.exr %s against %s: %s" % (channel, path, diff))
    # A depth map alone keeps its reference depth and unit through OpenEXR.
    depth_exr = setup.path("depth.exr")
    setup.oiio(["oiiotool", os.path.join(folder, "d_effective.dpt"), "-o", depth_exr])
    attrs = pixels(setup, depth_exr)[0].get("attributes", {})
    checks.expect(attrs.get("rad:REFDEPTH") == "2.5/m" and attrs.get("rad:DepthUnit") == "m" and
                  attrs.get("rad:ReferenceDepth") == 2.5,
                  "depth.exr keeps rad:REFDEPTH, rad:DepthUnit, rad:ReferenceDepth: %s" % attrs)
    ids_exr = setup.path("ids.exr")
    setup.oiio(["oiiotool", os.path.join(folder, "modifier.idx"), "-o", ids_exr])
    ids = pixels(setup, os.path.join(folder, "modifier.idx"))[0]["attributes"]
    back = pixels(setup, ids_exr)[0].get("attributes", {})
    checks.expect(back.get("rad:Identifiers") == ids.get("rad:Identifiers"),
                  "ids.exr keeps rad:Identifiers: %s vs %s" % (back.get("rad:Identifiers"),
                                                               ids.get("rad:Identifiers")))


def float_stream(setup, values, width, height, name):
    """A Radiance float stream (header, resolution line, little-endian floats) of `values`, the
    input Radiance's encoders take."""
    import numpy as np
    path = setup.path(name)
    ncomp = values.size // (width * height)
    with open(path, "wb") as f:
        f.write(b"#?RADIANCE\nNCOMP=%d\nBigEndian=0\nFORMAT=float\n\n-Y %d +X %d\n"
                % (ncomp, height, width))
        f.write(np.ascontiguousarray(values, dtype="<f4").tobytes())
    return path


def decoded(setup, ref, layer, tool=None):
    tool = tool or ("rcode_norm" if layer.endswith(".nrm") else "rcode_depth")
    out = setup.path("decoded.f")
    ref.run([tool, "-r", "-ff", "-ho", "-Ho", layer], setup.dir, stdout=out)
    return floats(out)


def expect_encoded_as_radiance(setup, ref, checks, ours, values, width, height, refdepth, what):
    """`ours` (written by the plugin) decodes as Radiance's encoding of `values`: depths with
    `refdepth`, or normals when it is None."""
    stream = float_stream(setup, values, width, height, "stream.f")
    theirs = setup.path("theirs.layer")
    if refdepth:
        tool = "rcode_depth"
        ref.run([tool, "-d", refdepth, "-ff", stream], setup.dir, stdout=theirs)
    else:
        tool = "rcode_norm"
        ref.run([tool, "-ff", stream], setup.dir, stdout=theirs)
    diff = s.same_bits(decoded(setup, ref, ours, tool), decoded(setup, ref, theirs, tool))
    checks.expect(diff is None, "%s against Radiance's encoder: %s" % (what, diff))


def check_writing(setup, ref, checks):
    for what, view, x, y, refdepth in RENDERS:
        folder = setup.path("layers_" + what)
        dpt = os.path.join(folder, "d_effective.dpt")
        nrm = os.path.join(folder, "perturbed.nrm")
        # Through OpenEXR and back: the same depths, REFDEPTH kept by rad:REFDEPTH.
        exr = setup.path("depth_%s.exr" % what)
        back = setup.path("back_%s.dpt" % what)
        setup.oiio(["oiiotool", dpt, "-o", exr])
        setup.oiio(["oiiotool", exr, "-o", back])
        diff = s.same_bits(decoded(setup, ref, back), decoded(setup, ref, dpt))
        checks.expect(diff is None, "%s: .dpt -> .exr -> .dpt decodes differently: %s" % (what, diff))
        info, _ = pixels(setup, back)
        checks.expect(info.get("attributes", {}).get("rad:REFDEPTH") == (refdepth or "1"),
                      "%s: back.dpt REFDEPTH %s" % (what, info))
        # Depths and normals no code decodes to, from OpenEXR, by extension and by format name.
        scaled = setup.path("scaled_%s.exr" % what)
        setup.oiio(["oiiotool", dpt, "--mulc", "1.37", "-o", scaled])
        z = pixels(setup, scaled)[1]
        for out, output in ((setup.path("scaled_%s.dpt" % what), "-o"),
                            (setup.path("scaled_%s.depthmap" % what),
                             "-o:fileformatname=radiance")):
            setup.oiio(["oiiotool", scaled, output, out])
            expect_encoded_as_radiance(setup, ref, checks, out, z, x, y, refdepth or "1",
                                       "%s: %s" % (what, os.path.basename(out)))
        bent = setup.path("bent_%s.exr" % what)
        setup.oiio(["oiiotool", nrm, "--mulc", "1.3,0.7,1.1", "-o", bent])
        n = pixels(setup, bent)[1]
        ours = setup.path("bent_%s.nrm" % what)
        setup.oiio(["oiiotool", bent, "-o", ours])
        expect_encoded_as_radiance(setup, ref, checks, ours, n, x, y, None,
                                   "%s: bent normals" % what)
        # The compositor's EXR written back, each layer taking its own channels.
        layers = setup.path("layers_%s.exr" % what)
        setup.oiio(["oiiotool", os.path.join(folder, "radiance.hdr"), scaled, "--chappend", bent,
                    "--chappend", "-o", layers], preload=True)
        # --chappend keeps the first image's metadata, the picture's: no rad:REFDEPTH, so 1.
        for out, values, reference in ((setup.path("from_layers_%s.dpt" % what), z, "1"),
                                       (setup.path("from_layers_%s.nrm" % what), n, None)):
            setup.oiio(["oiiotool", layers, "-o", out])
            expect_encoded_as_radiance(setup, ref, checks, out, values, x, y, reference,
                                       "%s: %s" % (what, os.path.basename(out)))
    # What a layer cannot hold is refused, naming the file.
    r = setup.oiio(["oiiotool", os.path.join(setup.path("layers_perspective"), "radiance.hdr"),
                    "-o", setup.path("colour.dpt")], preload=True, check=False)
    message = (r.stdout + r.stderr).decode(errors="replace")
    checks.expect(r.returncode != 0 and "colour.dpt" in message and "Z" in message,
                  "a picture written as a depth map: exit %d, %s" % (r.returncode, message))


def check_errors(setup, checks, folder):
    """A damaged layer fails with the file's name and the byte."""
    with open(os.path.join(folder, "d_effective.dpt"), "rb") as f:
        data = f.read()
    cut = setup.path("cut.dpt")
    with open(cut, "wb") as f:
        f.write(data[:len(data) - 7])
    r = setup.oiio(["oiiotool", cut, "-o", setup.path("cut.exr")], check=False)
    message = (r.stdout + r.stderr).decode(errors="replace")
    checks.expect(r.returncode != 0 and "cut.dpt" in message and "byte" in message,
                  "a cut depth map: exit %d, %s" % (r.returncode, message.strip()))


def main():
    setup = s.Setup(__doc__)
    s.require_numpy()
    ref = Reference(setup)
    with open(setup.path("scene.rad"), "w") as f:
        f.write(s.SCENE)
    setup.radiance_to(["oconv", setup.path("scene.rad")], setup.path("scene.oct"))
    checks = s.Checks()
    folder = check_layers(setup, ref, checks)
    check_by_content(setup, checks, folder)
    check_matrices(setup, ref, checks)
    check_zbuffer(setup, checks)
    check_exr_workflow(setup, checks, folder)
    check_errors(setup, checks, folder)
    check_writing(setup, ref, checks)
    checks.finish()


if __name__ == "__main__":
    main()
