# SPDX-License-Identifier: Apache-2.0
"""Which reader OIIO's stock tools use, and iconvert, idiff and frames through the plugin.

Precedence as documented in plugin/README.md, proven by the format name iinfo reports:
- with only OIIO_LIBRARY_PATH, OIIO's builtin hdr reader keeps RGBE .hdr, .rgbe and .pic files,
  while .xyze and .hsr files reach the plugin, and .pic output is written by the plugin (OIIO has
  no other .pic writer); XYZE and spectral pictures named .hdr reach it on OIIO 2.4, where the
  builtin reader refuses them, but on 2.5 and later that reader claims every "#?" file and the
  read fails;
- with the preload library (with or without OIIO_LIBRARY_PATH), the plugin reads them all.
Then iconvert .hdr -> .exr -> .hdr keeps Radiance's pixels, idiff passes equal pictures and fails
different ones, and two concatenated pictures read as two subimages.
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402


def main():
    s.require_numpy()
    setup = s.Setup(__doc__)
    checks = s.Checks()
    rgb = setup.render()
    xyz = setup.render("xyz.hdr", ["-pXYZ"])
    copies = {}
    for ext in ("pic", "rgbe"):
        copies[ext] = setup.path("render." + ext)
        shutil.copy(rgb, copies[ext])
    copies["xyze"] = setup.path("xyz.xyze")
    shutil.copy(xyz, copies["xyze"])
    spectral = setup.corpus("radiance-tools", "spectral12.hsr")

    def reader(path, **how):
        r = setup.oiio(["iinfo", "-v", path], check=False, **how)
        if r.returncode:
            return "error: " + (r.stdout + r.stderr).decode(errors="replace").strip()
        return s.iinfo_format(s.oiio_versions.info_lines(r.stdout.decode(errors="replace")))

    for path in (rgb, copies["pic"], copies["rgbe"]):
        checks.expect(reader(path) == "hdr", "%s without preload read by %s, not OIIO's hdr"
                      % (path, reader(path)))
        checks.expect(reader(path, preload=True) == "radiance",
                      "%s with preload read by %s" % (path, reader(path, preload=True)))
        checks.expect(reader(path, preload=True, library_path=False) == "radiance",
                      "%s with preload alone read by %s"
                      % (path, reader(path, preload=True, library_path=False)))
    others = [xyz, copies["xyze"]]
    if s.optional_reference(spectral, "corpus picture"):
        others.append(spectral)
    for path in others:
        found = reader(path)
        if path.endswith(".hdr") and setup.oiio_version[:2] >= (2, 5):
            checks.expect(found.startswith("error:"), "%s with only OIIO_LIBRARY_PATH on OIIO %s: "
                          "%s, not the builtin reader's failure" % (path, setup.oiio_version, found))
        else:
            checks.expect(found == "radiance", "%s with only OIIO_LIBRARY_PATH read by %s"
                          % (path, found))
        checks.expect(reader(path, preload=True) == "radiance", "%s with preload read by %s"
                      % (path, reader(path, preload=True)))

    pic = setup.path("out.pic")
    setup.oiio(["oiiotool", rgb, "-o", pic])
    checks.expect(os.path.exists(pic) and setup.header_variables(pic).get("SOFTWARE"),
                  ".pic output with only OIIO_LIBRARY_PATH did not come from the plugin")
    checks.expect(s.same_bits(setup.radiance_floats(pic, 3), setup.radiance_floats(rgb, 3))
                  is None, ".pic written from OIIO's hdr reading changed the pixels")

    exr, back = setup.path("iconvert.exr"), setup.path("iconvert.hdr")
    setup.oiio(["iconvert", rgb, exr], preload=True)
    setup.oiio(["iconvert", exr, back], preload=True)
    checks.expect(s.same_bits(setup.radiance_floats(back, 3), setup.radiance_floats(rgb, 3))
                  is None, "iconvert .hdr -> .exr -> .hdr changed the pixels")
    checks.expect(setup.header_variables(back).get("VIEW") == setup.header_variables(rgb)["VIEW"],
                  "iconvert lost the VIEW")

    same = setup.oiio(["idiff", rgb, back], preload=True, check=False)
    checks.expect(same.returncode == 0, "idiff of equal pictures: %s" % same.stdout.decode())
    darker = setup.radiance_to(["pfilt", "-e", "0.5", "-1", rgb], setup.path("darker.hdr"))
    differ = setup.oiio(["idiff", rgb, darker], preload=True, check=False)
    checks.expect(differ.returncode != 0, "idiff passed different pictures")

    frames = setup.path("frames.hdr")
    with open(frames, "wb") as out:
        for picture in (rgb, darker):
            with open(picture, "rb") as f:
                out.write(f.read())
    listing = s.oiio_versions.info_lines(
        setup.oiio(["iinfo", "-a", "-v", frames], preload=True).stdout.decode())
    checks.expect("2 subimages" in listing, "concatenated pictures: %s" % listing[:300])
    _, second = setup.plugin_pixels(frames, subimage=1)
    checks.expect(s.same_bits(second, setup.radiance_floats(darker, 3)) is None,
                  "the second frame's pixels differ from Radiance's")
    written = setup.path("frames_back.hdr")
    setup.oiio(["oiiotool", "-a", frames, "-o", written], preload=True)
    _, second_back = setup.plugin_pixels(written, subimage=1)
    checks.expect(s.same_bits(second_back, second) is None, "frames written back lost frame 2")
    checks.finish()


main()
