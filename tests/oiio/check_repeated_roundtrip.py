# SPDX-License-Identifier: Apache-2.0
"""Repeated round trips do not drift: a render and a picture of random floats over a wide range
go .hdr -> .exr -> .hdr through oiiotool and the plugin five times over. Every trip must give back
exactly the original's pixel bytes (Radiance's decode, re-encoded by exact truncation, lands in
the same bins), so the values read by pvalue never move."""
import oiio_support as support

TRIPS = 5


def pixel_bytes(path):
    """Everything after the header's empty line and the resolution line."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"\n\n") + 2
    return data[data.index(b"\n", end) + 1:]


def main():
    s = support.Setup(__doc__)
    checks = support.Checks()
    support.require_numpy()
    import numpy as np

    rng = np.random.default_rng(3)
    randoms = np.exp(rng.normal(0, 6, size=(12, 40, 3))).astype(np.float32)
    raw = s.path("random.f32")
    randoms.tofile(raw)
    pictures = {
        "render": s.render(),
        "random": s.radiance_to(["pvalue", "-r", "-h", "-H", "-df", "-y", 12, "+x", 40, raw],
                                s.path("random.hdr")),
    }
    for name, original in pictures.items():
        expected = pixel_bytes(original)
        current = original
        for trip in range(1, TRIPS + 1):
            exr = s.path("%s-%d.exr" % (name, trip))
            back = s.path("%s-%d.hdr" % (name, trip))
            s.oiio(["oiiotool", current, "-o", exr], preload=True)
            s.oiio(["oiiotool", exr, "-o:fileformatname=radiance", back], preload=True)
            checks.expect(pixel_bytes(back) == expected,
                          "%s: round trip %d changed the pixel bytes" % (name, trip))
            checks.expect(np.array_equal(s.radiance_floats(back, 3), s.radiance_floats(original, 3)),
                          "%s: round trip %d changed the values pvalue reads" % (name, trip))
            current = back
        print("%s: %d round trips, pixel bytes and values unchanged" % (name, TRIPS))
    checks.finish()


if __name__ == "__main__":
    main()
