# SPDX-License-Identifier: Apache-2.0
"""Scanline encodings no current Radiance writer produces, built here byte by byte from random
pixels, decode identically in `pvalue -h -H -df`, in `radiance-io decode` and in the pixels they
were built from (decoded with the spec's formula):

* old RLE (spec A.4): repeat markers (1,1,1,n) with multi-byte little-endian counts (up to four
  markers), n = 0 markers, counts running past the end of the scanline (the rest is dropped), a marker straight
  after the first pixel, and first pixels that look like markers;
* new RLE streams in unusual but legal shapes: code 0, runs of 1..3 (code 129..131), literal
  chunks of every size, runs split anywhere;
* scanlines of the three kinds mixed within one picture."""
import os
import random

import radiance_tools as rt


def random_pixel(rng, marker_like=False):
    if marker_like:
        return bytes([1, 1, 1, rng.randrange(256)])
    return bytes([rng.randrange(128, 256), rng.randrange(256), rng.randrange(256),
                  rng.randrange(1, 256)])


def old_rle_scanline(rng, length):
    """(record bytes, the pixel bytes it decodes to)."""
    first = random_pixel(rng, marker_like=rng.random() < 0.1)
    record, pixels = bytearray(first), bytearray(first)
    previous = first
    after_marker = False
    while len(pixels) < 4 * length:
        # Consecutive markers form one count, so a new group only follows a literal pixel; the
        # longest group here has 4 markers (shift 24): a shift of 32 is undefined in Radiance.
        if not after_marker and rng.random() < 0.5:
            count = rng.choice([1, 2, 3, 255, 256, 257, 300, 65536, 70000])
            parts = []
            while count:
                parts.append(count & 255)
                count >>= 8
            if rng.random() < 0.2:
                parts = [0] + parts  # a zero marker first: it adds nothing but shifts the rest
            for shift, part in enumerate(parts):
                record += bytes([1, 1, 1, part])
                room = length - len(pixels) // 4
                # Repeats past the end are dropped, and the reader stops at the marker that
                # fills the scanline: later markers of the group start the next scanline.
                pixels += previous * min(part << (8 * shift), room)
                if len(pixels) == 4 * length:
                    break
            after_marker = True
        else:
            after_marker = False
            px = random_pixel(rng)
            record += px
            pixels += px
            previous = px
    return bytes(record), bytes(pixels)


def new_rle_stream(rng, values):
    out = bytearray()
    i = 0
    while i < len(values):
        if rng.random() < 0.05:
            out.append(0)  # an empty literal chunk
            continue
        j = i + 1
        while j < len(values) and values[j] == values[i] and j - i < 127:
            j += 1
        if j - i >= 1 and rng.random() < 0.6:
            n = rng.randint(1, j - i)  # a run of any legal length, 129 included
            out += bytes([128 + n, values[i]])
            i += n
        else:
            n = rng.randint(1, min(128, len(values) - i))
            out.append(n)
            out += bytes(values[i:i + n])
            i += n
    return bytes(out)


def new_rle_scanline(rng, length):
    pixels = bytearray()
    while len(pixels) < 4 * length:
        px = random_pixel(rng)
        pixels += px * min(rng.choice([1, 1, 2, 5, 40, 200]), length - len(pixels) // 4)
    record = bytearray([2, 2, length >> 8, length & 255])
    for c in range(4):
        record += new_rle_stream(rng, pixels[c::4])
    return bytes(record), bytes(pixels)


def flat_scanline(rng, length):
    pixels = b"".join(random_pixel(rng) for _ in range(length))
    return pixels, pixels


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    import numpy as np
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    rng = random.Random(1991)
    problems = []
    kinds = {"old RLE": 0, "new RLE": 0, "flat": 0}
    samples = 0
    with rt.workdir() as work:
        for trial in range(40):
            width = rng.choice([17, 20, 64, 300, 1000, 32767]) if trial % 2 else rng.randint(1, 400)
            height = rng.randint(1, 6)
            records, pixels = bytearray(), bytearray()
            for _ in range(height):
                choices = [old_rle_scanline, flat_scanline]
                if 8 <= width <= 32767:
                    choices.append(new_rle_scanline)
                make = rng.choice(choices)
                rec, px = make(rng, width)
                kinds[{old_rle_scanline: "old RLE", new_rle_scanline: "new RLE",
                       flat_scanline: "flat"}[make]] += 1
                records += rec
                pixels += px
            path = os.path.join(work, "handmade%d.hdr" % trial)
            with open(path, "wb") as f:
                f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width)
                        + bytes(records))
            px = np.frombuffer(bytes(pixels), dtype=np.uint8).reshape(-1, 4)
            want = rt.rgbe_reference.decode(px[:, :3], px[:, 3]).astype("<f4").tobytes()
            theirs = rad.pvalue_floats(path)
            ours = io.decode(path)
            for label, got, expected in (("pvalue vs the built pixels", theirs, want),
                                         ("radiance-io vs pvalue", ours, theirs)):
                diff = rt.first_difference(got, expected)
                if diff:
                    problems.append("%s (%dx%d): %s: %s" % (path, width, height, label, diff))
            samples += len(want) // 4
    print("hand-made scanlines: %d old RLE, %d new RLE, %d flat in 40 pictures; %d float samples "
          "identical in pvalue, radiance-io and the built pixels"
          % (kinds["old RLE"], kinds["new RLE"], kinds["flat"], samples))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
