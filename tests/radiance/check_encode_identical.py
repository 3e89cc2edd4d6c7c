# SPDX-License-Identifier: Apache-2.0
"""Floats encoded by `radiance-io encode` and by `pvalue -r -h -H -df` give identical scanline
bytes (and the same resolution line), over random and adversarial values and every width class:
flat below 17, new RLE for 17..32767, flat above. Only inputs in Radiance's domain are compared
(finite, pixel maximum below 2^127); outside it Radiance wraps or is undefined, and radiance-io's
defined results (NaN, negatives -> 0; +Inf, >= 2^127 -> the largest value) are checked against
the spec's rule applied independently (../rgbe_reference.py). Spectral pictures (N = 4..24 samples) are compared
the same way against `rmtxop -fc`, which writes Radiance_spectra from a float matrix."""
import os

import radiance_tools as rt

WIDTHS = [1, 2, 7, 8, 16, 17, 18, 100, 127, 128, 129, 255, 256, 257, 1000, 32767, 32768, 33000]
ORIENTATIONS = [("-Y +X", ["-y", "H", "+x", "W"]), ("-Y -X", ["-y", "H", "-x", "W"]),
                ("+Y +X", ["+y", "H", "+x", "W"]), ("+X -Y", ["+x", "W", "-y", "H"]),
                ("-X +Y", ["-x", "W", "+y", "H"])]


def adversarial_values(np):
    v = [0.0, -0.0, 1e-32, 7.77e-33, 1.00000002e-32, 1e-45, 1.17549435e-38, -1.0, -1e30,
         1.7e38, 1.698e38, 3.4e38 / 2.0000001]
    one_below = lambda x: np.nextafter(np.float32(x), np.float32(0))
    one_above = lambda x: np.nextafter(np.float32(x), np.float32(np.inf))
    for k in range(-149, 127):
        p = np.float32(2.0) ** k
        v += [p, one_below(p), one_above(p), p * 1.5, -p]
    tiny = np.array([np.float32(1e-32).view(np.int32)], dtype=np.int32)
    v += list((tiny + np.arange(-20, 20, dtype=np.int32)).view(np.float32))  # the 1e-32 floor
    top = np.array([np.float32(2.0 ** 127).view(np.int32)], dtype=np.int32)
    v += list((top - np.arange(1, 40, dtype=np.int32)).view(np.float32))  # just below 2^127
    return np.array(v, dtype=np.float32)


def picture_sets(np, rng):
    """(name, width, height, float32 array of height*width*3) in Radiance's domain."""
    adv = adversarial_values(np)
    sets = []
    for w in WIDTHS:
        h = 2 if w > 1000 else 3
        n = w * h * 3
        # Mixed magnitudes: a common scale per pixel with channels a few octaves apart.
        scale = rng.integers(-100, 120, size=(w * h, 1))
        mixed = np.ldexp(rng.random((w * h, 3)), scale - rng.integers(0, 14, size=(w * h, 3)))
        sets.append(("mixed", w, h, mixed.astype(np.float32).ravel()))
        # Adversarial values in every channel position, with runs so RLE sees repeats.
        adv_px = rng.choice(adv, size=n).astype(np.float32)
        runs = np.repeat(adv_px[: max(1, n // 15)], 15)[:n]
        adv_mix = np.where(rng.random(n) < 0.5, adv_px, runs if len(runs) == n else adv_px)
        sets.append(("adversarial", w, h, adv_mix.astype(np.float32)))
        # Random bit patterns that are finite and below 2^127 (any sign, denormals included).
        bits = rng.integers(0, 2 ** 32, size=n, dtype=np.uint64).astype(np.uint32)
        f = bits.view(np.float32)
        f = np.where(np.isfinite(f) & (np.abs(f) < 1.7e38), f, np.float32(0.5))
        sets.append(("bit patterns", w, h, f.astype(np.float32)))
        # Flat runs: long constant stretches with occasional steps (exercises run splitting).
        steps = np.repeat(rng.random(max(1, w * h // 200 + 1)).astype(np.float32), 200)[: w * h]
        sets.append(("runs", w, h, np.repeat(steps, 3).astype(np.float32)))
    return sets


def in_radiance_domain(np, data, channels=3):
    """The floats with every pixel outside Radiance's domain (a NaN, an infinity, or a maximum of
    2^127 or more) replaced by grey; rand.f, for one, holds infinities."""
    px = data.reshape(-1, channels).copy()
    bad = ~np.isfinite(px).all(axis=1) | (np.nanmax(np.where(np.isnan(px), 0, px), axis=1)
                                          >= np.float32(2.0 ** 127))
    px[bad] = np.float32(0.5)
    return px.ravel()


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    import numpy as np
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    rng = np.random.default_rng(20261214)
    problems = []
    pictures = values = 0
    with rt.workdir() as work:
        floats = os.path.join(work, "in.f")
        ours = os.path.join(work, "ours.hdr")
        sets = picture_sets(np, rng)
        # The corpus' own random picture input, when present.
        rand_f = os.path.join(args.shared, "corpus/radiance-tools/edge/rand.f")
        if rt.optional_reference(rand_f, "corpus input"):
            sets.append(("rand.f", 100, 201, np.fromfile(rand_f, dtype="<f4")))
        for i, (name, w, h, data) in enumerate(sets):
            data = in_radiance_domain(np, data)
            data.astype("<f4").tofile(floats)
            res, pv_res = ORIENTATIONS[i % len(ORIENTATIONS)]
            pv_args = [str(h) if a == "H" else str(w) if a == "W" else a for a in pv_res]
            theirs = rad.run(["pvalue", "-r", "-h", "-H", "-df"] + pv_args,
                             stdin=data.astype("<f4").tobytes())
            threads = ["--threads", "3"] if i % 2 else []  # the bytes may not depend on it
            io.encode(floats, w, h, ours, ["--resolution", res] + threads)
            with open(ours, "rb") as f:
                mine = f.read()
            _, my_res, my_data = rt.split_picture(mine)
            _, their_res, their_data = rt.split_picture(theirs)
            if my_res != their_res:
                problems.append("%s %dx%d %s: resolution %r vs pvalue's %r"
                                % (name, w, h, res, my_res, their_res))
            if my_data != their_data:
                at = next((k for k in range(min(len(my_data), len(their_data)))
                           if my_data[k] != their_data[k]), min(len(my_data), len(their_data)))
                problems.append("%s %dx%d %s: scanline bytes differ from pvalue -r at data byte "
                                "%d (%d vs %d bytes)" % (name, w, h, res, at, len(my_data),
                                                         len(their_data)))
            pictures += 1
            values += data.size
        # Spectral: rmtxop -fc encodes a float matrix (NROWS x NCOLS, NCOMP samples) as a picture.
        spectral = spectral_values = 0
        adv = adversarial_values(np)
        for n in (4, 5, 6, 9, 12, 16, 24):
            for (w, h) in ((3, 2), (40, 5), (300, 3)):
                k = w * h * n
                scale = rng.integers(-100, 120, size=(w * h, 1))
                mixed = np.ldexp(rng.random((w * h, n)), scale - rng.integers(0, 14, size=(w * h, n)))
                mixed = mixed.astype(np.float32).ravel()
                mask = rng.random(k) < 0.3
                mixed[mask] = rng.choice(adv, size=int(mask.sum()))
                data = in_radiance_domain(np, mixed, n).astype("<f4")
                matrix = (b"#?RADIANCE\nNROWS=%d\nNCOLS=%d\nNCOMP=%d\nFORMAT=float\n\n"
                          % (h, w, n)) + data.tobytes()
                matrix_path = os.path.join(work, "m.flt")
                with open(matrix_path, "wb") as f:
                    f.write(matrix)
                theirs = rad.run(["rmtxop", "-fc", matrix_path])
                data.tofile(floats)
                io.encode(floats, w, h, ours, ["--spectral", n])
                with open(ours, "rb") as f:
                    _, my_res, my_data = rt.split_picture(f.read())
                _, their_res, their_data = rt.split_picture(theirs)
                if (my_res, my_data) != (their_res, their_data):
                    problems.append("spectral N=%d %dx%d: bytes differ from rmtxop -fc" % (n, w, h))
                spectral += 1
                spectral_values += data.size
        # Outside Radiance's domain: the defined results, in a flat picture (width 9).
        special = np.array([np.nan, -np.nan, np.inf, -np.inf, 2.0 ** 127, 3e38, 3.4028235e38,
                            -0.0, -5.0, 1.0, 0.5, 1e-33], dtype=np.float32)
        px = np.stack(np.meshgrid(special, special, special, indexing="ij"), -1).reshape(-1, 3)
        px = px[: (len(px) // 9) * 9]
        px.astype("<f4").tofile(floats)
        io.encode(floats, 9, len(px) // 9, ours)
        with open(ours, "rb") as f:
            _, _, data = rt.split_picture(f.read())
        want = rt.rgbe_reference.encode(px).tobytes()
        if data != want:
            bad = next(k for k in range(len(want)) if data[k] != want[k]) // 4
            problems.append("special values: pixel %s encoded %s, expected %s"
                            % (px[bad], list(data[4 * bad: 4 * bad + 4]),
                               list(want[4 * bad: 4 * bad + 4])))
        print("encode vs pvalue -r: %d pictures, %d float values in Radiance's domain identical; "
              "spectral vs rmtxop -fc: %d pictures, %d values identical; %d special-value pixels "
              "checked against the defined rule" % (pictures, values, spectral, spectral_values,
                                                    len(px)))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
