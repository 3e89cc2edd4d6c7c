# SPDX-License-Identifier: Apache-2.0
"""pvalue's side of "bit-identical for all 2^32 RGBE patterns". Channels decode independently
(each sample depends only on its own mantissa and the shared exponent), so a picture holding every
(mantissa, exponent) pair in every channel position covers each per-channel value of all 2^32
patterns. The picture is written here byte by byte (flat scanlines, 256 pixels each, the other
two mantissas fixed at values that cannot form an RLE or repeat marker) and decoded by
`pvalue -h -H -df`, by `radiance-io decode`, and by the spec's formula; all three must agree bit
for bit. `radiance-io decode --no-offset` is checked against m * 2^(E-136)."""
import os

import radiance_tools as rt


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    import numpy as np
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    fixed = (200, 77)
    px = np.zeros((3, 256, 256, 4), dtype=np.uint8)  # position, exponent, mantissa, bytes
    m = np.arange(256, dtype=np.uint8)
    for pos in range(3):
        others = [c for c in range(3) if c != pos]
        for e in range(256):
            px[pos, e, :, pos] = m
            px[pos, e, :, others[0]] = fixed[0]
            px[pos, e, :, others[1]] = fixed[1]
            px[pos, e, :, 3] = e
    rows = 3 * 256
    picture = (b"#?RADIANCE\nall mantissa/exponent pairs\nFORMAT=32-bit_rle_rgbe\n\n"
               + ("-Y %d +X 256\n" % rows).encode() + px.tobytes())
    flat = px.reshape(-1, 4)
    want = rt.rgbe_reference.decode(flat[:, :3], flat[:, 3]).astype("<f4").tobytes()
    want_no_offset = rt.rgbe_reference.decode(flat[:, :3], flat[:, 3], offset=False).astype(
        "<f4").tobytes()
    problems = []
    with rt.workdir() as work:
        path = os.path.join(work, "all_pairs.hdr")
        with open(path, "wb") as f:
            f.write(picture)
        theirs = rad.pvalue_floats(path)
        ours = io.decode(path)
        for label, got, expected in (("pvalue vs formula", theirs, want),
                                     ("radiance-io vs pvalue", ours, theirs),
                                     ("radiance-io --no-offset vs m*2^(E-136)",
                                      io.decode(path, ["--no-offset"]), want_no_offset)):
            diff = rt.first_difference(got, expected)
            if diff:
                problems.append("%s: %s" % (label, diff))
    print("all patterns: %d (mantissa, exponent) pairs x 3 channel positions = %d samples, "
          "pvalue, radiance-io and the formula identical" % (256 * 256, len(want) // 4))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
