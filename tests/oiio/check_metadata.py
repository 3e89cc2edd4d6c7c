# SPDX-License-Identifier: Apache-2.0
"""`iinfo -v` shows a Radiance picture's metadata under the names plugin/README.md lists.

rpict renders (RGB, XYZ, a pixel aspect, pfilt's EXPOSURE) with LATLONG, FRAME, CAPDATE and GMT
lines added by getinfo -a, and the corpus's COLORCORR and spectral pictures, read with the preload
library. Every expected value is derived here from getinfo's header text: chromaticities from
PRIMARIES (Radiance's defaults when absent, the XYZ set for XYZE), whiteLuminance 179/EXPOSURE
(1/EXPOSURE for XYZ), PixelAspectRatio 1/PIXASPECT, utcOffset GMT - CAPDATE, the world-to-camera
matrix from the VIEW vectors, spectral channel names from WAVELENGTH_SPLITS.
"""
import datetime
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402

STANDARD_PRIMARIES = [0.640, 0.330, 0.290, 0.600, 0.150, 0.060, 1 / 3, 1 / 3]
XYZ_PRIMARIES = [1, 0, 0, 1, 0, 0, 1 / 3, 1 / 3]


def numbers(text):
    return [float(x) for x in re.split(r"[,\s]+", text.strip().strip('"')) if x]


def unquote(text):
    return text[1:-1] if text.startswith('"') and text.endswith('"') else text


def close(a, b, tol=1e-5):
    return len(a) == len(b) and all(math.isclose(x, y, rel_tol=tol, abs_tol=tol)
                                    for x, y in zip(a, b))


def product(values):
    p = 1.0
    for v in values:
        p *= numbers(v)[0]
    return p


def view_vectors(view):
    words = view.split()
    def after(option, n):
        i = words.index(option)
        return [float(w) for w in words[i + 1:i + 1 + n]]
    return after("-vp", 3), after("-vd", 3), after("-vu", 3)


def world_to_camera(view):
    """OpenEXR's worldToCamera for a Radiance view: rows are the world axes in camera space
    (x right = dir x up, y up, z along dir), the last row the translation (row vectors)."""
    vp, vd, vu = view_vectors(view)
    def norm(v):
        n = math.sqrt(sum(c * c for c in v))
        return [c / n for c in v]
    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    f = norm(vd)
    r = norm(cross(f, vu))
    u = cross(r, f)
    m = []
    for i in range(3):
        m += [r[i], u[i], f[i], 0]
    m += [-sum(a * b for a, b in zip(vp, axis)) for axis in (r, u, f)] + [1]
    return m


def seconds(stamp):
    return datetime.datetime.strptime(stamp, "%Y:%m:%d %H:%M:%S")


def main():
    setup = s.Setup(__doc__)
    checks = s.Checks()
    extra = ["LATLONG= 37.896408 -122.259972", "FRAME=3", "CAPDATE= 2026:06:01 14:00:00",
             "GMT= 2026:06:01 21:00:00"]
    pictures = []
    for name, options in (("rgb.hdr", []), ("xyz.hdr", ["-pXYZ"]), ("aspect.hdr", ["-pa", 0])):
        plain = setup.render("plain_" + name, options)
        args = ["getinfo"]
        for line in extra:
            args += ["-a", line]
        pictures.append(setup.radiance_to(args, setup.path(name), stdin=open(plain, "rb").read()))
    pictures.append(setup.radiance_to(["pfilt", "-e", "2", "-1", pictures[0]],
                                      setup.path("exposed.hdr")))
    for corpus_file in ("pfilt_colorcorr.hdr", "spectral6.hdr"):
        if s.optional_reference(setup.corpus("radiance-tools", corpus_file), "corpus picture"):
            pictures.append(setup.corpus("radiance-tools", corpus_file))

    for picture in pictures:
        name = os.path.basename(picture)
        text = setup.iinfo(picture, preload=True)
        attrs = s.iinfo_attributes(text)
        header = setup.header_variables(picture)
        fmt = header.get("FORMAT", ["32-bit_rle_rgbe"])[-1]
        checks.expect(s.iinfo_format(text) == "radiance", "%s read by %s" % (name,
                                                                           s.iinfo_format(text)))
        checks.expect(unquote(attrs.get("rad:Format", "")) == fmt, "%s: rad:Format" % name)
        checks.expect(attrs.get("Orientation", "").startswith("1"), "%s: Orientation %s"
                      % (name, attrs.get("Orientation")))
        exposure = product(header.get("EXPOSURE", []))
        if "EXPOSURE" in header:
            checks.expect(close(numbers(attrs.get("rad:EXPOSURE", "nan")), [exposure]),
                          "%s: rad:EXPOSURE %s, header product %g"
                          % (name, attrs.get("rad:EXPOSURE"), exposure))
        if fmt == "Radiance_spectra":
            splits = numbers(header["WAVELENGTH_SPLITS"][-1])
            n = int(header["NCOMP"][-1])
            step = (splits[3] - splits[0]) / n
            # OpenEXR's spectral layout: S0.<centre in nm, six decimals, comma>nm.
            names = ["S0.%snm" % ("%.6f" % (splits[0] + (i + 0.5) * step)).replace(".", ",")
                     for i in range(n)]
            checks.expect(attrs.get("channel list") == ", ".join(names),
                          "%s: channels %s, expected %s" % (name, attrs.get("channel list"), names))
            checks.expect(close(numbers(attrs.get("rad:WavelengthSplits", "")), splits),
                          "%s: rad:WavelengthSplits" % name)
            continue
        xyz = fmt == "32-bit_rle_xyze"
        checks.expect(attrs.get("channel list") == ("X, Y, Z" if xyz else "R, G, B"),
                      "%s: channel list %s" % (name, attrs.get("channel list")))
        primaries = XYZ_PRIMARIES if xyz else numbers(header.get("PRIMARIES", [""])[-1]) \
            or STANDARD_PRIMARIES
        checks.expect(close(numbers(attrs.get("chromaticities", "")), primaries, 1e-4),
                      "%s: chromaticities %s, expected %s"
                      % (name, attrs.get("chromaticities"), primaries))
        checks.expect(unquote(attrs.get("oiio:ColorSpace", "")) ==
                      ("Radiance XYZ" if xyz else "Radiance RGB"),
                      "%s: oiio:ColorSpace %s" % (name, attrs.get("oiio:ColorSpace")))
        white = (1 if xyz else 179) / exposure
        checks.expect(close(numbers(attrs.get("whiteLuminance", "nan")), [white]),
                      "%s: whiteLuminance %s, expected %g" % (name, attrs.get("whiteLuminance"),
                                                              white))
        if "PIXASPECT" in header:
            ratio = 1 / product(header["PIXASPECT"])
            checks.expect(close(numbers(attrs.get("PixelAspectRatio", "nan")), [ratio]),
                          "%s: PixelAspectRatio %s, expected %g"
                          % (name, attrs.get("PixelAspectRatio"), ratio))
        if "COLORCORR" in header:
            cc = [1.0, 1.0, 1.0]
            for line in header["COLORCORR"]:
                cc = [a * b for a, b in zip(cc, numbers(line))]
            checks.expect(close(numbers(attrs.get("rad:COLORCORR", "")), cc),
                          "%s: rad:COLORCORR %s, expected %s" % (name, attrs.get("rad:COLORCORR"),
                                                                 cc))
        if "SOFTWARE" in header:
            checks.expect(unquote(attrs.get("Software", "")) == header["SOFTWARE"][-1],
                          "%s: Software %s" % (name, attrs.get("Software")))
        if "CAPDATE" in header:
            checks.expect(unquote(attrs.get("DateTime", "")) == header["CAPDATE"][-1],
                          "%s: DateTime %s, CAPDATE %s" % (name, attrs.get("DateTime"),
                                                           header["CAPDATE"][-1]))
            if "GMT" in header:
                offset = (seconds(header["GMT"][-1]) - seconds(header["CAPDATE"][-1]))
                checks.expect(close(numbers(attrs.get("utcOffset", "nan")),
                                    [offset.total_seconds()]),
                              "%s: utcOffset %s" % (name, attrs.get("utcOffset")))
        if "LATLONG" in header:
            checks.expect(close(numbers(attrs.get("latitude", "nan")) +
                                numbers(attrs.get("longitude", "nan")),
                                numbers(header["LATLONG"][-1])),
                          "%s: latitude/longitude %s %s" % (name, attrs.get("latitude"),
                                                            attrs.get("longitude")))
        if "FRAME" in header:
            checks.expect(attrs.get("rad:FRAME") == header["FRAME"][-1],
                          "%s: rad:FRAME %s" % (name, attrs.get("rad:FRAME")))
        if "VIEW" in header:
            view = header["VIEW"][-1]
            checks.expect(unquote(attrs.get("rad:VIEW", "")) == view,
                          "%s: rad:VIEW %s, VIEW %s" % (name, attrs.get("rad:VIEW"), view))
            checks.expect(close(numbers(attrs.get("worldtocamera", "")), world_to_camera(view)),
                          "%s: worldtocamera %s" % (name, attrs.get("worldtocamera")))
            vh = re.search(r"-vh (\S+)", view).group(1)
            vv = re.search(r"-vv (\S+)", view).group(1)
            checks.expect(close(numbers(attrs.get("rad:FieldOfView", "")),
                                [float(vh), float(vv)]),
                          "%s: rad:FieldOfView %s" % (name, attrs.get("rad:FieldOfView")))
            checks.expect(unquote(attrs.get("rad:ViewProjection", "")) == "perspective",
                          "%s: rad:ViewProjection" % name)
        history = [l for l in setup.getinfo(picture) if not re.match(r"^[A-Za-z_]+=", l)
                   and not l.startswith("#?")]
        checks.expect(unquote(attrs.get("rad:History", "")).replace("\\n", "\n")
                      == "\n".join(history),
                      "%s: rad:History %s, expected %r" % (name, attrs.get("rad:History"),
                                                           history))
    checks.finish()


main()
