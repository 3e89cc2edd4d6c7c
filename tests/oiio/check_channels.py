# SPDX-License-Identifier: Apache-2.0
"""Writing images of other channel counts to a Radiance picture through oiiotool never loses a
channel in silence.

EXRs made here by oiiotool (RGBA, RGBAZ, 5 unnamed channels, 20 channels, a multipart EXR whose
second part is depth, 1 and 2 channels) are written with the plugin. Expected, independently of
the plugin: the colour channels are stored (checked with Radiance's pvalue against the values the
pattern was made with), every other channel is named in a warning on stderr; what cannot be
written (fewer than three channels, a depth part) fails with a message naming the part and
oiiotool's --ch or --subimage, and leaves no file. A spectral picture keeps every band through
oiiotool (.hsr -> .exr -> .hsr, bit for bit by Radiance's rmtxop) and gives no warning.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

COLOUR = [1.0, 0.5, 0.25]


def make_exr(setup, name, values, channel_names=None):
    out = setup.path(name)
    cmd = ["oiiotool", "--pattern", "constant:color=" + ",".join(str(v) for v in values),
           "4x3", len(values)]
    if channel_names:
        cmd += ["--chnames", ",".join(channel_names)]
    setup.oiio(cmd + ["-d", "float", "-o", out])
    return out


def write_hdr(setup, source, name, extra=()):
    out = setup.path(name)
    if os.path.exists(out):
        os.remove(out)
    r = setup.oiio(["oiiotool", source] + list(extra) + ["-o", out], preload=True, check=False)
    return r, out, (r.stdout + r.stderr).decode(errors="replace")


def pvalue_colour(setup, picture):
    """Radiance's decoded value of the picture's first pixel."""
    import numpy as np
    values = np.frombuffer(setup.radiance(["pvalue", "-h", "-H", "-df", picture]), dtype="<f4")
    return [float(v) for v in values[:3]]


def close_to_colour(values, colour=COLOUR):
    # RGBE keeps 8 bits of mantissa; Radiance decodes to the middle of the step.
    return all(abs(v - c) <= c / 64 for v, c in zip(values, colour))


def main():
    s.require_numpy()
    setup = s.Setup(__doc__)
    checks = s.Checks()

    # Colour channels kept, the others named.
    cases = [
        ("rgba.exr", COLOUR + [0.5], ["R", "G", "B", "A"], ["A"]),
        ("rgbaz.exr", COLOUR + [0.5, 3], ["R", "G", "B", "A", "Z"], ["A", "Z"]),
        ("five.exr", COLOUR + [4, 5], None, ["A", "channel4"]),  # oiiotool names them so
        ("twenty.exr", COLOUR + [0.5] + [7] * 16, None,
         ["A"] + ["channel%d" % i for i in range(4, 20)]),
        ("zfirst.exr", [3] + COLOUR, ["Z", "R", "G", "B"], ["Z"]),
    ]
    for name, values, channel_names, dropped in cases:
        source = make_exr(setup, name, values, channel_names)
        r, out, text = write_hdr(setup, source, name.replace(".exr", ".hdr"))
        checks.expect(r.returncode == 0, "%s: oiiotool failed: %s" % (name, text))
        if r.returncode != 0:
            continue
        checks.expect("saving only R, G, B" in text, "%s: no 'saving only' warning: %r"
                      % (name, text))
        for channel in dropped:
            checks.expect(channel in text.split("left out", 1)[-1],
                          "%s: the warning does not name %s: %r" % (name, channel, text))
        got = pvalue_colour(setup, out)
        checks.expect(close_to_colour(got), "%s: Radiance reads %r, not %r" % (name, got, COLOUR))

    # An RGB image: no warning at all.
    source = make_exr(setup, "rgb.exr", COLOUR)
    r, out, text = write_hdr(setup, source, "rgb.hdr")
    checks.expect(r.returncode == 0 and "warning" not in text.lower(),
                  "rgb.exr: %d %r" % (r.returncode, text))

    # Too few channels: refused, with the way out, and no file.
    for name, values, names in (("one.exr", [2], ["Z"]), ("two.exr", [1, 0.5], ["R", "G"])):
        source = make_exr(setup, name, values, names)
        r, out, text = write_hdr(setup, source, name.replace(".exr", ".hdr"))
        checks.expect(r.returncode != 0, "%s: written although it has %d channels"
                      % (name, len(values)))
        checks.expect("needs three colour channels" in text and "--ch" in text,
                      "%s: message without the way out: %r" % (name, text))
        checks.expect(not os.path.exists(out), "%s: a file was left behind" % name)
        # The way out the message gives works.
        way_out = "Z,Z,Z" if len(values) == 1 else "R,G,B=0"
        r, out, text = write_hdr(setup, source, "fixed_" + name.replace(".exr", ".hdr"),
                                 ["--ch", way_out])
        checks.expect(r.returncode == 0, "%s: --ch %s failed: %s" % (name, way_out, text))

    # A multipart EXR whose second part is depth.
    beauty = make_exr(setup, "beauty.exr", COLOUR + [1], ["R", "G", "B", "A"])
    depth = make_exr(setup, "depth.exr", [3], ["Z"])
    multipart = setup.path("multipart.exr")
    setup.oiio(["oiiotool", beauty, "--attrib", "oiio:subimagename", "beauty", depth, "--attrib",
                "oiio:subimagename", "depth", "--siappend", "-o", multipart])
    r, out, text = write_hdr(setup, multipart, "multipart.hdr")
    checks.expect(r.returncode != 0, "multipart.exr: written with its depth part")
    checks.expect('subimage 1 (part "depth") has 1 channel (Z)' in text,
                  "multipart.exr: the message does not name the part: %r" % text)
    checks.expect("--subimage" in text, "multipart.exr: no --subimage in %r" % text)
    checks.expect(not os.path.exists(out), "multipart.exr: a file was left behind")
    r, out, text = write_hdr(setup, multipart, "beauty_only.hdr", ["--subimage", "0"])
    checks.expect(r.returncode == 0 and close_to_colour(pvalue_colour(setup, out)),
                  "multipart.exr --subimage 0: %s" % text)

    # A spectral picture keeps every band through oiiotool, without a warning.
    spectral = setup.corpus("real-world", "m_spfish.hsr")
    if s.optional_reference(spectral, "the real-world corpus"):
        mid = setup.path("spectral.exr")
        back = setup.path("spectral_back.hsr")
        setup.oiio(["oiiotool", spectral, "-o", mid], preload=True)
        r, _, text = write_hdr(setup, mid, "spectral_back.hsr")
        checks.expect(r.returncode == 0 and "warning" not in text.lower(),
                      "m_spfish.hsr: %d %r" % (r.returncode, text))
        before = setup.header_variables(spectral).get("NCOMP")
        after = setup.header_variables(back).get("NCOMP")
        checks.expect(before == after, "m_spfish.hsr: NCOMP %r became %r" % (before, after))
        diff = s.same_bits(setup.radiance_floats(back, 18), setup.radiance_floats(spectral, 18))
        checks.expect(diff is None, "m_spfish.hsr: bands after the round trip: %s" % diff)
    checks.finish()


main()
