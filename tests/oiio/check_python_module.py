# SPDX-License-Identifier: Apache-2.0
"""`import radiance_oiio` in the Python of this build's OpenImageIO, as plugin/README.md says.

- Imported first: radiance_oiio.claimed is True, no warning; ImageBuf and ImageInput read RGBE,
  XYZE and spectral .hdr pictures through the plugin with Radiance's pixels (pvalue -h -H -df,
  rmtxop -ff), and ImageBuf.write of an .hdr goes through the plugin's writer (the header keeps
  the source's VIEW line, which OIIO's own writer drops).
- Imported after an image was opened: a RuntimeWarning, claimed is False, RGBE .hdr files stay
  with OIIO's builtin reader while .xyze files still come to the plugin.
- Never imported (only OIIO_LIBRARY_PATH): RGBE .hdr files are read by OIIO's builtin reader.
- Built for another OIIO minor version than the running module: ImportError naming both.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

PROBE = r"""
import sys, warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    if sys.argv[1] == "first":
        import radiance_oiio
    import OpenImageIO as oiio
    if sys.argv[1] == "late":
        oiio.ImageInput.open(sys.argv[2]).close()
        import radiance_oiio
claimed = sys.modules["radiance_oiio"].claimed if "radiance_oiio" in sys.modules else None
print("claimed", claimed)
for w in caught:
    print("warning", w.category.__name__, w.message)
for path in sys.argv[3:]:
    buf = oiio.ImageBuf(path)
    ok = buf.read(0, 0, True, oiio.FLOAT)
    print("read", path, buf.file_format_name if ok else "error:" + buf.geterror())
    if ok and path.endswith(".hdr"):
        buf.get_pixels(oiio.FLOAT).astype("<f4").tofile(path + ".f")
        buf.write(path + ".out.hdr")
"""


def main():
    s.require_numpy()
    setup = s.Setup(__doc__, need_shared=True)
    checks = s.Checks()
    import numpy as np
    module_dir = os.path.join(setup.plugin_dir, "python")
    oiio_python = s.oiio_versions.python_path()
    probe = setup.path("probe.py")
    with open(probe, "w") as f:
        f.write(PROBE)

    def python(mode, opener, paths, path_entries=(module_dir,)):
        env = setup.oiio_env()
        env["PYTHONPATH"] = os.pathsep.join(list(path_entries) + [oiio_python])
        r = setup.run([sys.executable, probe, mode, opener] + paths, env=env, check=False)
        out = r.stdout.decode(errors="replace") + r.stderr.decode(errors="replace")
        readers = {}
        for line in out.split("\n"):
            parts = line.split(" ", 2)
            if parts[0] == "read":
                readers[parts[1]] = parts[2]
        return r.returncode, out, readers

    rgb = setup.render("rgb.hdr")
    xyz = setup.render("xyz.hdr", ["-pXYZ"])
    spectral = setup.path("spectral.hdr")
    shutil.copy(setup.corpus("radiance-tools", "spectral6.hdr"), spectral)
    xyze = setup.path("xyz.xyze")
    shutil.copy(xyz, xyze)
    png = setup.path("opener.png")
    setup.oiio(["oiiotool", "--pattern", "constant:color=0.5,0.5,0.5", "4x4", "3", "-d", "uint8",
                "-o", png])

    code, out, readers = python("first", png, [rgb, xyz, spectral])
    checks.expect(code == 0 and "claimed True" in out and "warning" not in out,
                  "imported first: %s" % out)
    for path, channels in ((rgb, 3), (xyz, 3), (spectral, 6)):
        checks.expect(readers.get(path) == "radiance", "imported first: %s read by %s"
                      % (path, readers.get(path)))
        if os.path.exists(path + ".f"):
            diff = s.same_as_radiance(np.fromfile(path + ".f", dtype="<f4"),
                                      setup.radiance_floats(path, channels))
            checks.expect(diff is None, "%s through Python vs Radiance: %s" % (path, diff))
    written = rgb + ".out.hdr"
    checks.expect(os.path.exists(written) and
                  setup.header_variables(written).get("VIEW") == setup.header_variables(rgb)["VIEW"],
                  "ImageBuf.write of .hdr did not go through the plugin (VIEW lost)")
    if os.path.exists(written):
        checks.expect(s.same_bits(setup.radiance_floats(written, 3), setup.radiance_floats(rgb, 3))
                      is None, "ImageBuf .hdr -> .hdr changed Radiance's pixels")

    code, out, readers = python("late", png, [rgb, xyze])
    checks.expect(code == 0 and "claimed False" in out and "RuntimeWarning" in out,
                  "imported late: %s" % out)
    checks.expect(readers.get(rgb) == "hdr", "imported late: RGBE .hdr read by %s, not OIIO's "
                  "builtin hdr" % readers.get(rgb))
    checks.expect(readers.get(xyze) == "radiance", "imported late: .xyze read by %s"
                  % readers.get(xyze))

    code, out, readers = python("none", png, [rgb])
    checks.expect(readers.get(rgb) == "hdr", "never imported: RGBE .hdr read by %s"
                  % readers.get(rgb))

    # A copy of the module that says it was built for another OIIO minor version.
    other = setup.path("other")
    shutil.copytree(module_dir, other)
    with open(os.path.join(other, "radiance_oiio", "_build.py"), "w") as f:
        f.write('OIIO_VERSION = "1.9.0.0"\n')
    code, out, _ = python("first", png, [rgb], path_entries=(other,))
    checks.expect(code != 0 and "ImportError" in out and "1.9.0.0" in out,
                  "a module built for another OIIO: %s" % out[-400:])
    checks.finish()


main()
