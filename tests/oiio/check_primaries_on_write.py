# SPDX-License-Identifier: Apache-2.0
"""Writing keeps the colours: PRIMARIES come from chromaticities, oiio:ColorSpace or OpenEXR's
default, and the writer says when it cannot know.

Images made here by oiiotool: EXRs without chromaticities (OpenEXR defines them as Rec.709, D65)
and with ACEScg's; images tagged with each colour space name, alias and role of the shipped OCIO
config (plugin/ocio/radiance.ocio); an image with no colour information. Expected primaries are
the published coordinates of each space, typed here. Radiance must agree on the colours:
ra_xyze (Radiance's RGB -> XYZ from the header's PRIMARIES) of the written picture equals
ra_xyze of a picture made here by hand with the expected PRIMARIES line. EXR -> .hdr -> EXR keeps
the chromaticities.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

REC709 = [0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290]
AP1 = [0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767]
AP0 = [0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767]
# Per space of the shipped config: the expected PRIMARIES (None: no line, Radiance's own
# primaries) and FORMAT.
EXPECTED = {
    "CIE XYZ-D65 - Scene-referred": (None, "32-bit_rle_xyze"),
    "Radiance RGB": (None, "32-bit_rle_rgbe"),
    "Radiance XYZ": (None, "32-bit_rle_xyze"),
    "Linear Rec.709 (sRGB)": (REC709, "32-bit_rle_rgbe"),
    "ACEScg": (AP1, "32-bit_rle_rgbe"),
    "ACES2065-1": (AP0, "32-bit_rle_rgbe"),
    "sRGB - Texture": (REC709, "32-bit_rle_rgbe"),
}
COLOUR = "0.8,0.4,0.2"


def config_spaces(path):
    """{name or alias or role: colour space name} of an OCIO config's YAML."""
    text = open(path).read()
    names = {}
    for block in text.split("!<ColorSpace>")[1:]:
        name = re.search(r"^\s*name:\s*(.+)$", block, re.M).group(1).strip()
        names[name] = name
        aliases = re.search(r"^\s*aliases:\s*\[(.*)\]", block, re.M)
        for alias in (aliases.group(1).split(",") if aliases else []):
            if alias.strip():
                names[alias.strip()] = name
    roles = re.search(r"^roles:\n((?:[ ]+.+\n)+)", text, re.M).group(1)
    for line in roles.strip().split("\n"):
        role, space = line.split(":", 1)
        names[role.strip()] = space.strip()
    return names


def primaries_line(setup, picture):
    found = setup.header_variables(picture).get("PRIMARIES")
    return [float(x) for x in found[-1].split()] if found else None


def format_line(setup, picture):
    return (setup.header_variables(picture).get("FORMAT") or [""])[-1]


def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    return len(a) == len(b) and all(math.isclose(x, y, abs_tol=1.5e-4) for x, y in zip(a, b))


def write(setup, args, name):
    out = setup.path(name)
    if os.path.exists(out):
        os.remove(out)
    env = setup.oiio_env(preload=True)
    env.pop("OCIO", None)  # the plugin's own config is the active one
    r = setup.run(["oiiotool"] + args + ["-o", out], env=env, check=False)
    return r, out, (r.stdout + r.stderr).decode(errors="replace")


def hand_made(setup, name, primaries):
    """A 1x1 picture of 0.8 0.4 0.2 with this PRIMARIES line, written here byte by byte."""
    out = setup.path(name)
    header = "#?RADIANCE\n"
    if primaries:
        header += "PRIMARIES= " + " ".join("%.4f" % p for p in primaries) + "\n"
    header += "FORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n"
    with open(out, "wb") as f:
        # 0.8 0.4 0.2 = (204.8 102.4 51.2) / 256: mantissas 204 102 51, exponent 128.
        f.write(header.encode() + bytes([204, 102, 51, 128]))
    return out


def radiance_xyz(setup, picture):
    xyz = setup.path("xyz_of_" + os.path.basename(picture))
    setup.radiance_to(["ra_xyze", picture], xyz)
    return [float(v) for v in setup.radiance(["pvalue", "-h", "-H", "-d", xyz]).split()[:3]]


def main():
    setup = s.Setup(__doc__)
    checks = s.Checks()
    config = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "plugin",
                          "ocio", "radiance.ocio")
    spaces = config_spaces(config)
    checks.expect(set(EXPECTED) | {"Raw"} == set(spaces.values()),
                  "the shipped config's spaces changed: %r" % sorted(set(spaces.values())))
    pattern = ["--pattern", "constant:color=" + COLOUR, "1x1", "3", "-d", "float"]

    # Every name, alias and role of the shipped config, on an image that is not from OpenEXR.
    for name, space in sorted(spaces.items()):
        r, out, text = write(setup, pattern + ["--attrib", "oiio:ColorSpace", name],
                             "space.hdr")
        checks.expect(r.returncode == 0, "%s: %s" % (name, text))
        if r.returncode != 0:
            continue
        if space == "Raw":
            checks.expect(primaries_line(setup, out) is None and "warning" in text and
                          '"%s"' % name in text, "%s (data): PRIMARIES %r, stderr %r"
                          % (name, primaries_line(setup, out), text))
            continue
        primaries, fmt = EXPECTED[space]
        checks.expect(close(primaries_line(setup, out), primaries) and format_line(setup, out) == fmt,
                      "%s: PRIMARIES %r FORMAT %s, expected %r %s" % (
                          name, primaries_line(setup, out), format_line(setup, out), primaries,
                          fmt))
        checks.expect("warning" not in text, "%s: warned %r" % (name, text))
        if fmt.endswith("rgbe"):
            want = radiance_xyz(setup, hand_made(setup, "hand.hdr", primaries))
            got = radiance_xyz(setup, out)
            checks.expect(all(math.isclose(a, b, rel_tol=2e-2) for a, b in zip(got, want)),
                          "%s: Radiance's XYZ %r, expected %r" % (name, got, want))

    # An EXR without chromaticities is Rec.709 by OpenEXR's definition; one with ACEScg's keeps
    # them; both come back to OpenEXR with those chromaticities.
    plain_exr = setup.path("plain.exr")
    setup.oiio(["oiiotool"] + pattern + ["--eraseattrib", "oiio:ColorSpace", "-o", plain_exr])
    ap1_exr = setup.path("ap1.exr")
    setup.oiio(["oiiotool"] + pattern + ["--attrib:type=float[8]", "chromaticities",
                                         ",".join(str(v) for v in AP1), "-o", ap1_exr])
    rec709_xyz = radiance_xyz(setup, hand_made(setup, "hand709.hdr", REC709))
    radiance_default_xyz = radiance_xyz(setup, hand_made(setup, "hand_default.hdr", None))
    checks.expect(not all(math.isclose(a, b, rel_tol=2e-2) for a, b in
                          zip(rec709_xyz, radiance_default_xyz)),
                  "ra_xyze cannot tell Rec.709 from Radiance's primaries")
    for exr, primaries in ((plain_exr, REC709), (ap1_exr, AP1)):
        name = os.path.basename(exr)
        r, out, text = write(setup, [exr], name.replace(".exr", ".hdr"))
        checks.expect(r.returncode == 0 and "warning" not in text, "%s: %s" % (name, text))
        checks.expect(close(primaries_line(setup, out), primaries),
                      "%s: PRIMARIES %r, expected %r" % (name, primaries_line(setup, out),
                                                         primaries))
        if primaries is REC709:
            got = radiance_xyz(setup, out)
            checks.expect(all(math.isclose(a, b, rel_tol=2e-2) for a, b in zip(got, rec709_xyz)),
                          "%s: Radiance's XYZ %r, expected %r" % (name, got, rec709_xyz))
        back = setup.path("back_" + name)
        setup.oiio(["oiiotool", out, "-o", back], preload=True)
        attrs = s.iinfo_attributes(setup.iinfo(back))
        got = [float(v) for v in attrs.get("chromaticities", "").replace(",", " ").split()]
        checks.expect(close(got, primaries), "%s -> .hdr -> EXR: chromaticities %r, expected %r"
                      % (name, got, primaries))

    # Nothing says what the colours are: written with Radiance's primaries, and the user is told.
    for extra in ([], ["--attrib", "oiio:ColorSpace", "no_such_space"]):
        r, out, text = write(setup, pattern + ["--eraseattrib", "oiio:ColorSpace"] + extra,
                             "unknown.hdr")
        checks.expect(r.returncode == 0 and primaries_line(setup, out) is None,
                      "unknown colours %r: %s" % (extra, text))
        checks.expect("warning" in text and "PRIMARIES" in text,
                      "unknown colours %r: no warning: %r" % (extra, text))
    checks.finish()


main()
