# SPDX-License-Identifier: Apache-2.0
"""Which reader OpenImageIO gives each file, with and without the plugin's ways of claiming
Radiance's extensions, on the OIIO of this build, through every entry point a user has.

The ways: the preload library in the stock tools (oiiotool; iinfo where the OIIO ships it),
radiance_oiio::register_format() in a C++ program (ImageInput::open and an ImageCache, through
the oiio_which helper), and `import radiance_oiio` first in Python (ImageInput.open and ImageBuf).

- Radiance pictures (RGBE .hdr, .pic, .rgbe; XYZE .hdr and .pic; spectral .hdr) are read by the
  plugin, "radiance".
- Every other file keeps the reader OIIO gives it without the plugin: Softimage PIC, OpenEXR, TIFF
  and PNG files named .hdr and .pic, made here (the Softimage ones by this test, as OIIO has no
  Softimage writer; the rest by oiiotool), and OIIO's own bomb-40000.pic from the shared corpus.
  The expected reader is the one that made the file, and the run without the plugin must agree
  (so the expectation is OIIO's own behaviour, not the plugin's).
- That holds for a file opened first in a process and for one opened after all the others, in
  both orders.
"""
import os
import re
import shutil
import struct
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

ERROR = "error"


def softimage_pic(path, width=5, height=3):
    """A Softimage PIC: 104-byte header (magic 0x5380F634, version, comment, "PICT", size, aspect,
    fields), one channel packet (uncompressed, 8 bits, R G B), then rows of R G B bytes."""
    header = struct.pack(">If80s4sHHfHH", 0x5380F634, 3.71, b"radiance-oiio test", b"PICT",
                         width, height, 1.0, 3, 0)
    packet = struct.pack(">BBBB", 0, 8, 0, 0xE0)
    pixels = bytes(v for y in range(height) for x in range(width) for v in (40 * x, 60 * y, 90))
    with open(path, "wb") as f:
        f.write(header + packet + pixels)
    return path


def make_files(setup):
    """[(path, expected reader)]: Radiance pictures and their neighbours."""
    rgb = setup.render()
    xyz = setup.render("xyz_render.hdr", ["-pXYZ"])
    files = []

    def copy(src, name, expected):
        dst = setup.path(name)
        shutil.copy(src, dst)
        files.append((dst, expected))

    for name in ("rgbe.hdr", "rgbe.pic", "rgbe.rgbe"):
        copy(rgb, name, "radiance")
    for name in ("xyze.hdr", "xyze.pic"):
        copy(xyz, name, "radiance")
    copy(setup.corpus("radiance-tools", "spectral6.hdr"), "spectral.hdr", "radiance")

    base = setup.path("neighbour.exr")
    setup.oiio(["oiiotool", "--pattern", "fill:top=0.1,0.5,0.9:bottom=0.8,0.3,0.1", "16x8", "3",
                "-d", "half", "-o", base])
    for fmt, ext, extra in (("openexr", "exr", []), ("tiff", "tif", ["-d", "uint8"]),
                            ("png", "png", ["-d", "uint8"])):
        made = setup.path("neighbour." + ext)
        if ext != "exr":
            setup.oiio(["oiiotool", base] + extra + ["-o", made])
        for radiance_ext in ("hdr", "pic"):
            copy(made, "%s_named.%s" % (fmt, radiance_ext), fmt)
    soft = softimage_pic(setup.path("softimage_made.pic"))
    copy(soft, "softimage.pic", "softimage")
    copy(soft, "softimage_named.hdr", "softimage")
    # Whatever OIIO does with it without the plugin (2.4 opens it, 3.2 refuses it as a bomb).
    copy(setup.corpus("real-world", "oiio_softimage_bomb-40000.pic"), "softimage_bomb.pic", None)
    return files


class Entry:
    """One way of opening files: a name, and read(paths, claim) -> a reader name (or ERROR) per
    path, all in one process."""

    def __init__(self, name, read):
        self.name, self.read = name, read


def tool_info_entries(setup):
    """oiiotool --info (ImageInput::create without opening, as an ImageCache does) and, where the
    OIIO ships it, iinfo (ImageInput::open), each with the preload library as the claim."""
    line = re.compile(r"^(.*?)\s*:\s+\d+\s+x\s+\d+, \d+ channel, .* (\S+)$")

    def reader(tool):
        def read(paths, claim):
            # oiiotool stops at the first file it cannot read: without the claim one process a
            # file; with it, main() gives several files only when each of them is readable.
            if tool == "oiiotool" and not claim and len(paths) > 1:
                return [read([p], claim)[0] for p in paths]
            found = {}
            r = setup.oiio([tool] + (["--info"] if tool == "oiiotool" else []) + paths,
                           preload=claim, check=False)
            for text in s.oiio_versions.info_lines(r.stdout.decode(errors="replace")).split("\n"):
                m = line.match(text)
                if m:
                    found[m.group(1).strip()] = m.group(2)
            return [found.get(p, ERROR) for p in paths]
        return read

    entries = [Entry("oiiotool --info", reader("oiiotool"))]
    if s.oiio_versions.tool("iinfo"):
        entries.append(Entry("iinfo", reader("iinfo")))
    return entries


def cpp_entries(setup):
    def reader(cache):
        def read(paths, claim):
            cmd = [setup.which_tool] + (["--register"] if claim else []) + \
                (["--cache"] if cache else []) + paths
            out = setup.oiio(cmd).stdout.decode(errors="replace").split("\n")
            return [ERROR if l.startswith("error:") else l.strip() for l in out[:len(paths)]]
        return read
    return [Entry("C++ ImageInput::open", reader(False)),
            Entry("C++ ImageCache", reader(True))]


def python_entries(setup):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "which_reader.py")

    runs = {}

    def run(paths, claim):  # one process answers for both entries
        key = (tuple(paths), claim)
        if key not in runs:
            runs[key] = run_script(paths, claim)
        return runs[key]

    def run_script(paths, claim):
        env = setup.oiio_env()
        env["PYTHONPATH"] = os.pathsep.join(
            [os.path.join(setup.plugin_dir, "python"), s.oiio_versions.python_path()])
        cmd = [sys.executable, script] + (["--import-first"] if claim else []) + paths
        r = setup.run(cmd, env=env)
        return [l.split() for l in r.stdout.decode().split("\n") if l and
                not l.startswith("warning:")]

    return [Entry("Python ImageInput.open", lambda p, c: [r[0] for r in run(p, c)]),
            Entry("Python ImageBuf", lambda p, c: [r[1] for r in run(p, c)])]


def main():
    setup = s.Setup(__doc__, need_shared=True)
    checks = s.Checks()
    files = make_files(setup)
    entries = tool_info_entries(setup) + cpp_entries(setup) + python_entries(setup)
    for entry in entries:
        # Without the plugin claiming anything, OIIO has declared all its readers before the
        # first file, so one process tells what each file gets.
        plain = dict(zip((p for p, _ in files), entry.read([p for p, _ in files], False)))
        for path, expected in files:
            without = plain[path]
            alone = entry.read([path], True)[0]
            name = os.path.basename(path)
            if expected == "radiance":
                checks.expect(alone == "radiance", "%s: %s, first file: %s, not radiance"
                              % (entry.name, name, alone))
                continue
            if expected is not None:
                checks.expect(without == expected, "%s without the plugin: %s read by %s, not %s"
                              % (entry.name, name, without, expected))
            checks.expect(alone == without, "%s: %s, first file: %s with the plugin, %s without"
                          % (entry.name, name, alone, without))
        readable = [(p, e) for p, e in files if e == "radiance" or plain[p] != ERROR]
        for order in (readable, readable[::-1]):
            got = entry.read([p for p, _ in order], True)
            for (path, expected), reader in zip(order, got):
                want = "radiance" if expected == "radiance" else plain[path]
                checks.expect(reader == want, "%s: %s among others: %s, not %s"
                              % (entry.name, os.path.basename(path), reader, want))
    checks.finish()


main()
