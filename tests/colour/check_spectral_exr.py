# SPDX-License-Identifier: Apache-2.0
"""Spectral pictures and OpenEXR's spectral layout, judged by an outside reader: colour-science.

Radiance renders spectral pictures here (rtrace -co+ -cs N: 4, 9 and 24 bands over the default
780..380 nm, 12 bands over -cw 360 830, and the 9-band one again with an EXPOSURE line). oiiotool
with the plugin writes each as an EXR, and colour-science's read_spectral_image_Fichet2021
(through OpenImageIO's Python module) must find
- wavelengths that are Radiance's band centres, computed here from the header's WAVELENGTH_SPLITS;
- values that are Radiance's own decode, rmtxop -ff, divided by the width of the wavelength range
  (the unit rule of plugin/README.md), within float rounding;
- spectralLayoutVersion 1.0, emissiveUnits W.m^-2.sr^-1 and EV = log2 of the EXPOSURE product.
That EXR written back through the plugin must give the picture's scanline bytes exactly. With the
read hint radiance:spectral_preview the EXR also has R, G, B channels, which must be pvalue's RGB
of the picture (pvalue -h -H -df, the same bits), tagged with Radiance's primaries, and colour-
science must still see only the bands; 6 bands put a centre exactly on the 480 nm split.

Then EXRs from elsewhere go through the plugin to .hsr files that Radiance decodes: one written by
colour-science's write_spectral_image_Fichet2021 from a known spectrum (with its preview R, G, B),
and ones written here with OpenImageIO under names other writers use (pbrt-v4's three decimals,
micrometres, terahertz, this plugin's older S747nm), in shuffled channel order, with an EV. Each
.hsr must have NCOMP and WAVELENGTH_SPLITS whose centres are the file's wavelengths and an
rmtxop -ff decode equal to the file's values times the range width (the older names: the values
as they are), within what RGBE's shared exponent keeps. Unequally spaced bands must be refused
with the wavelengths named.
"""
import math
import os
import subprocess
import sys

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import oiio_versions  # noqa: E402
from check_support import fail, missing  # noqa: E402

SCENE = """
void spectrum ramp 0 0 7 380 780 0.2 1.5 0.7 2.4 0.3
ramp light lamp 0 0 3 20 20 20
void light warm 0 0 3 100 50 10
lamp sphere s1 0 0 4 -1 0 0 0.9
warm sphere s2 0 0 4 1 0 0 0.9
void plastic grey 0 0 5 0.5 0.5 0.5 0 0
grey polygon floor 0 0 12 -6 -6 -1 6 -6 -1 6 8 -1 -6 8 -1
"""
VIEW = ["-vp", "0", "-6", "0.3", "-vd", "0", "1", "0", "-vu", "0", "0", "1", "-vh", "40",
        "-vv", "30", "-x", "8", "-y", "6"]

failures = []
passes = 0


def expect(ok, message):
    global passes
    if ok:
        passes += 1
    else:
        failures.append(message)
        print("FAIL: " + message)
    return ok


def header_of(path):
    data = open(path, "rb").read()
    end = data.index(b"\n\n")
    return data[:end].decode(errors="replace").split("\n"), data[end + 2:]


def variables(path):
    found = {}
    for line in header_of(path)[0]:
        name, sep, value = line.partition("=")
        if sep and name.strip() and " " not in name.strip():
            found.setdefault(name.strip(), []).append(value.strip())
    return found


def picture_splits(path):
    lines = variables(path).get("WAVELENGTH_SPLITS", ["780 588 480 380"])
    return [float(v) for v in lines[-1].split()]


def exposure_of(path):
    return math.prod(float(v) for v in variables(path).get("EXPOSURE", []))


def centres(splits, n):
    step = (splits[3] - splits[0]) / n
    return np.array([splits[0] + (i + 0.5) * step for i in range(n)])


def rmtxop(rad, path):
    """Radiance's decode of a spectral picture, EXPOSURE divided out: scanlines x pixels x
    bands, in file order (the plugin's stored raster)."""
    out = rad.run(["rmtxop", "-ff", path])
    n = int(variables(path)["NCOMP"][-1])
    resolution = header_of(path)[1].split(b"\n", 1)[0].split()
    scanlines = int(resolution[1])  # the first axis of the resolution line is the scanlines'
    values = np.frombuffer(out[out.index(b"\n\n") + 2:], dtype="<f4").astype(np.float64)
    return values.reshape(scanlines, -1, n)


def render(rad, tmp, octree, name, bands, extra=(), exposure=None):
    rays = rad.run(["vwrays", "-ff"] + VIEW)
    size = rad.run(["vwrays", "-d"] + VIEW).decode().split()
    path = os.path.join(tmp, name)
    picture = rad.run(["rtrace", "-ffc", "-co+", "-cs", bands] + list(extra) + size +
                      ["-ab", "1", "-ad", "64", "-aa", "0", octree], stdin=rays)
    if exposure is not None:  # as pfilt would add it; Radiance's decoders divide it out
        at = picture.index(b"FORMAT=")
        picture = picture[:at] + b"EXPOSURE=%g\n" % exposure + picture[at:]
    with open(path, "wb") as f:
        f.write(picture)
    return path


def oiiotool(env, args, check=True):
    cmd = [oiio_versions.require_tool("oiiotool")] + [str(a) for a in args]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, timeout=300)
    if check and r.returncode != 0:
        fail("%s exited %d: %s%s" % (" ".join(cmd), r.returncode, r.stdout.decode(errors="replace"),
                                     r.stderr.decode(errors="replace")))
    return r


def check_our_exr(rad, env, oiio, colour, path):
    name = os.path.basename(path)
    exr = path + ".exr"
    oiiotool(env, [path, "-o", exr])
    components, specification = colour.io.read_spectral_image_Fichet2021(exr, additional_data=True)
    n = int(variables(path)["NCOMP"][-1])
    splits = picture_splits(path)
    expect(list(components) == ["S0"] and specification.is_emissive and
           not specification.is_polarised, "%s: components %s" % (name, list(components)))
    wavelengths, values = components["S0"]
    want = centres(splits, n)
    # colour-science orders the bands by wavelength, shortest first; Radiance longest first.
    expect(len(wavelengths) == n and np.allclose(wavelengths[::-1], want, rtol=0, atol=1e-5),
           "%s: wavelengths %s, Radiance's centres %s" % (name, wavelengths, want))
    decoded = rmtxop(rad, path) / abs(splits[0] - splits[3])
    got = np.asarray(values, dtype=np.float64)[..., ::-1]
    if expect(got.shape == decoded.shape, "%s: shape %s vs %s" % (name, got.shape, decoded.shape)):
        err = np.abs(got - decoded) - np.abs(decoded) * 2.0 ** -21
        expect(err.max() <= 0 and decoded.max() > 0,
               "%s: colour-science's values differ from rmtxop -ff / %g by up to %g"
               % (name, abs(splits[0] - splits[3]), np.abs(got - decoded).max()))
    attributes = {a.name: a.value for a in specification.attributes}
    expect(attributes.get("spectralLayoutVersion") == "1.0" and
           attributes.get("emissiveUnits") == "W.m^-2.sr^-1",
           "%s: layout attributes %s" % (name, attributes))
    ev = attributes.get("EV")
    expect(ev is not None and abs(ev - math.log2(exposure_of(path))) < 1e-6,
           "%s: EV %s, EXPOSURE product %g" % (name, ev, exposure_of(path)))

    back = path + ".back.hsr"
    oiiotool(env, [exr, "-o:fileformatname=radiance", back])
    expect(header_of(back)[1] == header_of(path)[1],
           "%s -> EXR -> .hsr: the scanlines changed" % name)
    for variable in ("NCOMP", "WAVELENGTH_SPLITS", "EXPOSURE"):
        expect(variables(back).get(variable) == variables(path).get(variable),
               "%s -> EXR -> .hsr: %s %s, was %s" % (name, variable, variables(back).get(variable),
                                                      variables(path).get(variable)))


def check_preview(rad, env, oiio, colour, path):
    name = os.path.basename(path) + " with the preview"
    exr = path + ".preview.exr"
    oiiotool(env, ["--iconfig", "radiance:spectral_preview", "1", path, "-o", exr])
    image = oiio.ImageInput.open(exr)
    if not expect(image is not None, "%s: cannot open %s" % (name, exr)):
        return
    spec = image.spec()
    pixels = image.read_image("float")
    image.close()
    names = list(spec.channelnames)
    if not expect(all(c in names for c in "RGB"), "%s: channels %s" % (name, names)):
        return
    rgb = np.stack([pixels[..., names.index(c)] for c in "RGB"], axis=-1).astype("<f4")
    reference = np.frombuffer(rad.run(["pvalue", "-h", "-H", "-df", path]),
                              dtype="<f4").reshape(rgb.shape)
    differ = np.nonzero(rgb.view("<u4") != reference.view("<u4"))
    expect(differ[0].size == 0, "%s: R,G,B differ from pvalue -df at %d samples, first %s vs %s"
           % (name, differ[0].size, rgb[differ][:1], reference[differ][:1]))
    chromaticities = spec.getattribute("chromaticities")
    expect(chromaticities is not None and np.allclose(
        chromaticities, [0.640, 0.330, 0.290, 0.600, 0.150, 0.060, 1 / 3, 1 / 3], atol=1e-6),
        "%s: chromaticities %s, Radiance's defaults expected" % (name, chromaticities))
    components = colour.io.read_spectral_image_Fichet2021(exr)
    expect(list(components) == ["S0"] and
           len(components["S0"][0]) == int(variables(path)["NCOMP"][-1]),
           "%s: colour-science finds %s" % (name, {k: len(v[0]) for k, v in components.items()}))
    back = exr + ".hsr"
    oiiotool(env, [exr, "-o:fileformatname=radiance", back])
    expect(header_of(back)[1] == header_of(path)[1],
           "%s -> EXR -> .hsr: the scanlines changed" % name)


def expect_picture(rad, name, hsr, wavelengths, values, to_radiance):
    """`hsr`, written by the plugin from an EXR with these bands (any order), must hold them:
    centres, NCOMP and Radiance's decode of values * to_radiance, within RGBE's precision."""
    order = np.argsort(-np.asarray(wavelengths))
    wavelengths = np.asarray(wavelengths)[order]
    expected = np.asarray(values, dtype=np.float64)[..., order] * to_radiance
    n = len(wavelengths)
    v = variables(hsr)
    expect(v.get("NCOMP") == [str(n)] and v.get("FORMAT") == ["Radiance_spectra"],
           "%s: NCOMP %s FORMAT %s" % (name, v.get("NCOMP"), v.get("FORMAT")))
    got_centres = centres(picture_splits(hsr), n)
    expect(np.allclose(got_centres, wavelengths, rtol=0, atol=2e-3),
           "%s: WAVELENGTH_SPLITS %s give centres %s, the file's are %s"
           % (name, v.get("WAVELENGTH_SPLITS"), got_centres, wavelengths))
    decoded = rmtxop(rad, hsr)
    if not expect(decoded.shape == expected.shape,
                  "%s: decoded %s, expected %s" % (name, decoded.shape, expected.shape)):
        return
    # The shared exponent keeps each band to 1/256 of the pixel's largest (plus float rounding).
    bound = expected.max(axis=-1, keepdims=True) / 256 * (1 + 1e-5)
    worst = (np.abs(decoded - expected) - bound).max()
    expect(worst <= 0, "%s: Radiance decodes %s, expected %s"
           % (name, decoded.reshape(-1, n)[0], expected.reshape(-1, n)[0]))


def write_exr(oiio, path, names, values, attributes=()):
    h, w, n = values.shape
    spec = oiio.ImageSpec(w, h, n, "float")
    spec.channelnames = tuple(names)
    for key, value in attributes:
        spec.attribute(key, value)
    buf = oiio.ImageBuf(spec)
    buf.set_pixels(oiio.ROI(0, w, 0, h, 0, 1, 0, n), values.astype(np.float32))
    if not buf.write(path):
        fail("writing %s: %s" % (path, buf.geterror()))


def known_spectra(rows, columns, n):
    """Smooth, distinct spectra per pixel, none of them flat."""
    y, x, i = np.meshgrid(np.arange(rows), np.arange(columns), np.arange(n), indexing="ij")
    return (0.002 + 0.001 * (1 + x + columns * y) * (1.5 + np.sin(0.7 * i + x - y))).astype(
        np.float32)


def check_foreign_exrs(rad, env, oiio, colour, tmp):
    # colour-science's own writer: 16 bands from 400 to 700 nm, named "S0.400,0nm" and so on.
    wavelengths = np.arange(400, 701, 20, dtype=np.float64)
    values = known_spectra(2, 3, len(wavelengths))
    exr = os.path.join(tmp, "colour.exr")
    colour.io.write_spectral_image_Fichet2021({"S0": (wavelengths, values)}, exr)
    hsr = exr + ".hsr"
    oiiotool(env, [exr, "-o:fileformatname=radiance", hsr])
    expect_picture(rad, "colour-science's EXR", hsr, wavelengths, values, 16 * 20)

    rng = np.random.default_rng(7)
    cases = []
    # pbrt-v4's SpectralFilm: 16 buckets over 360..830 nm, three decimals.
    pbrt = 360 + (np.arange(16) + 0.5) * (830 - 360) / 16
    cases.append(("pbrt-v4 names", ["S0.%snm" % ("%.3f" % w).replace(".", ",") for w in pbrt],
                  pbrt, 830 - 360, [("EV", 1.0)], 2.0))
    micro = np.array([450, 500, 550, 600, 650], dtype=np.float64)
    cases.append(("micrometre names", ["S0.0,%02dum" % (w // 10) for w in micro], micro,
                  5 * 50, [], 1.0))
    tera = np.array([420, 460, 500, 540, 580, 620, 660], dtype=np.float64)
    names = ["S0.%sTHz" % ("%.6f" % (299792458 / (w * 1e-9) / 1e12)).replace(".", ",")
             for w in tera]
    cases.append(("terahertz names", names, tera, 7 * 40, [], 1.0))
    for title, names, nm, width, attributes, exposure in cases:
        values = known_spectra(3, 2, len(nm))
        order = rng.permutation(len(nm))  # any channel order, with preview channels among them
        names = [names[i] for i in order] + ["R", "G", "B"]
        data = np.concatenate([values[..., order], values[..., :3]], axis=-1)
        exr = os.path.join(tmp, title.replace(" ", "_") + ".exr")
        write_exr(oiio, exr, names, data, attributes)
        hsr = exr + ".hsr"
        oiiotool(env, [exr, "-o:fileformatname=radiance", hsr])
        expect(abs(exposure_of(hsr) - exposure) < 1e-6,
               "%s: EXPOSURE product %g, expected %g" % (title, exposure_of(hsr), exposure))
        expect_picture(rad, title, hsr, nm, values, width)

    # The plugin's older names hold Radiance's own values and WAVELENGTH_SPLITS.
    old = np.array([730, 630, 530, 430], dtype=np.float64)
    values = known_spectra(2, 2, 4) * 1000
    exr = os.path.join(tmp, "older_names.exr")
    write_exr(oiio, exr, ["S%dnm" % w for w in old], values,
              [("rad:Format", "Radiance_spectra")])
    hsr = exr + ".hsr"
    oiiotool(env, [exr, "-o:fileformatname=radiance", hsr])
    expect_picture(rad, "older S<nm>nm names", hsr, old, values, 1)

    uneven = [400, 450, 520, 600]
    exr = os.path.join(tmp, "uneven.exr")
    write_exr(oiio, exr, ["S0.%d,0nm" % w for w in uneven], known_spectra(2, 2, 4))
    r = oiiotool(env, [exr, "-o:fileformatname=radiance", exr + ".hsr"], check=False)
    said = r.stdout.decode(errors="replace") + r.stderr.decode(errors="replace")
    expect(r.returncode != 0 and "600, 520, 450, 400 nm" in said and "equally spaced" in said,
           "unequally spaced bands: exit %d, %s" % (r.returncode, said.strip()))


def main():
    sys.path.insert(0, oiio_versions.python_path())
    plugin_dir = oiio_versions.plugin_dir()
    try:
        import OpenImageIO as oiio
    except ImportError as e:
        missing("OpenImageIO's Python module does not import: %s" % e)
    try:
        import colour
    except ImportError:
        missing("colour-science is not installed for " + sys.executable)
    if not hasattr(colour.io, "read_spectral_image_Fichet2021"):
        missing("this colour-science has no read_spectral_image_Fichet2021")
    rad = ct.Radiance()
    env = ct.plugin_env(plugin_dir)
    tmp = ct.workdir()
    scene = os.path.join(tmp, "scene.rad")
    with open(scene, "w") as f:
        f.write(SCENE)
    octree = os.path.join(tmp, "scene.oct")
    with open(octree, "wb") as f:
        f.write(rad.run(["oconv", scene]))

    pictures = [render(rad, tmp, octree, "n4.hsr", 4), render(rad, tmp, octree, "n9.hsr", 9),
                render(rad, tmp, octree, "n24.hsr", 24),
                render(rad, tmp, octree, "n12_360_830.hsr", 12, ["-cw", "360", "830"]),
                render(rad, tmp, octree, "n9_exposed.hsr", 9, exposure=2.5),
                render(rad, tmp, octree, "n6.hsr", 6)]
    expect(variables(pictures[3]).get("WAVELENGTH_SPLITS") == ["830 588 480 360"],
           "rtrace -cw 360 830 wrote WAVELENGTH_SPLITS %s"
           % variables(pictures[3]).get("WAVELENGTH_SPLITS"))
    for path in pictures:
        check_our_exr(rad, env, oiio, colour, path)
    for path in (pictures[4], pictures[5], pictures[3]):
        check_preview(rad, env, oiio, colour, path)
    check_foreign_exrs(rad, env, oiio, colour, tmp)

    if failures:
        print("%d of %d checks failed" % (len(failures), len(failures) + passes))
        sys.exit(1)
    print("%d checks passed" % passes)


main()
