# SPDX-License-Identifier: Apache-2.0
"""oiiotool's RGB -> XYZ through the shipped config against Radiance's ra_xyze, within 1e-5.

ra_xyze writes XYZE, whose 8-bit mantissas hide anything finer than about 0.4%, so the values
cannot be compared directly. Instead every output pixel gives an interval: Radiance encodes by
truncation, so the exact X, Y or Z lies in [m, m + 1) * 2^(e - 136). The matrix oiiotool applies
must put every one of many random pixels inside its intervals, and the test also shows that this
pins the matrix down: adding 1e-5 (of the row's size) to any one element puts some pixel outside.
ra_xyze adapts whites other than E with its own von Kries transform, so the pictures here have
white E, where no adaptation applies. With Radiance's default primaries the two must agree
exactly. A header can only write E as 0.333333: ra_xyze takes that as E without adaptation, the
generator as a white 1e-6 away from E that it adapts to E, so there the matrices differ by about
3e-6, and that picture is checked within the 1e-5 relative this check promises (the sensitivity
check then uses 1e-4)."""

import os

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

WIDTH, HEIGHT = 512, 256
# ra_xyze and the decoding compute in float32: allow a few ulps of the pixel's largest value.
FLOAT_SLACK = 5e-7


def quantisation_bounds(xyze, tolerance):
    """[low, high] of the exact values behind decoded XYZE pixels ((m + 0.5) * q each)."""
    largest = xyze.max(axis=1, keepdims=True)
    step = 2.0 ** (np.floor(np.log2(largest)) - 7)  # the largest mantissa is 128..255
    mantissa = xyze / step - 0.5
    if np.abs(mantissa - np.round(mantissa)).max() > 1e-3:
        raise AssertionError("decoded XYZE values are not mantissa centres")
    mantissa = np.round(mantissa)
    slack = (FLOAT_SLACK + tolerance) * largest
    return mantissa * step - slack, (mantissa + 1) * step + slack


def consistent_fraction(matrix, rgb, low, high):
    xyz = rgb @ matrix.T
    return np.mean((xyz >= low) & (xyz <= high))


def check_picture(rb, config, space, rgb_picture, tmp, tolerance=0.0, sensitivity=1e-5):
    xyze_picture = os.path.join(tmp, "xyze.hdr")
    ct.run([os.path.join(rb, "ra_xyze"), rgb_picture, xyze_picture])
    rgb = ct.radiance_decode(rb, rgb_picture)  # exactly what ra_xyze converted
    low, high = quantisation_bounds(ct.radiance_decode(rb, xyze_picture), tolerance)

    matrix = ct.oiiotool_matrix(config, space, "Radiance XYZ", tmp)
    fraction = consistent_fraction(matrix, rgb, low, high)
    if fraction != 1.0:
        raise AssertionError(f"{space}: {(1 - fraction) * rgb.shape[0]:.0f} pixels disagree "
                             f"with ra_xyze\nmatrix\n{matrix}")
    print(f"ok: {space} -> Radiance XYZ agrees with ra_xyze on {rgb.shape[0]} pixels "
          f"(tolerance {tolerance:g})")
    for row in range(3):
        delta = sensitivity * np.abs(matrix[row]).sum()
        for col in range(3):
            for sign in (1, -1):
                perturbed = matrix.copy()
                perturbed[row, col] += sign * delta
                if consistent_fraction(perturbed, rgb, low, high) == 1.0:
                    raise AssertionError(f"{space}: ra_xyze cannot tell element {row},{col} "
                                         f"off by {sign * delta:.3g}; the check is too weak")
    print(f"ok: a {sensitivity:g} change of any element contradicts ra_xyze")


def check_names(rb, radiance_io, tmp):
    """radiance-io colourspace names pictures made by Radiance's tools as the plugin tags them."""
    flat = os.path.join(tmp, "flat.hdr")
    ct.make_rgbe(rb, flat, np.full((4, 3), 0.5), 2, 2)
    cases = [([], "Radiance RGB"),
             (["PRIMARIES= 0.6400 0.3300 0.2900 0.6000 0.1500 0.0600 0.3333 0.3333"],
              "Radiance RGB"),
             (["PRIMARIES= 0.6400 0.3300 0.3000 0.6000 0.1500 0.0600 0.3127 0.3290"], "linear"),
             (["PRIMARIES= 0.7130 0.2930 0.1650 0.8300 0.1280 0.0440 0.3217 0.3377"], "ACEScg")]
    for lines, expected in cases:
        picture = os.path.join(tmp, "named.hdr")
        ct.make_rgbe(rb, picture, np.full((4, 3), 0.5), 2, 2, lines)
        got = ct.run([radiance_io, "colourspace", picture]).decode().splitlines()[0]
        assert got == f"colourspace: {expected}", (lines, got)
    xyze = os.path.join(tmp, "named-xyze.hdr")
    ct.run([os.path.join(rb, "ra_xyze"), flat, xyze])
    got = ct.run([radiance_io, "colourspace", xyze]).decode().splitlines()[0]
    assert got == "colourspace: Radiance XYZ", got
    print("ok: pictures from pvalue and ra_xyze get the expected colour space names")


def main():
    config = ct.require_env("RADIANCE_SHIPPED_OCIO")
    radiance_io = ct.require_env("RADIANCE_IO")
    ct.require_tool("oiiotool")
    rb = ct.radiance_bin()
    tmp = ct.workdir()
    check_names(rb, radiance_io, tmp)
    rng = np.random.default_rng(11)
    pixels = rng.uniform(0.02, 1.0, (WIDTH * HEIGHT, 3)) * 2.0 ** rng.integers(-3, 4,
                                                                               (WIDTH * HEIGHT, 1))

    default_picture = os.path.join(tmp, "default.hdr")
    ct.make_rgbe(rb, default_picture, pixels, WIDTH, HEIGHT)
    check_picture(rb, config, "Radiance RGB", default_picture, tmp)

    # Other primaries (white E, written with six decimals): the generated space of the picture,
    # added to a config by radiance-io ocio-config --add-picture.
    other_picture = os.path.join(tmp, "other.hdr")
    ct.make_rgbe(rb, other_picture, pixels, WIDTH, HEIGHT,
                 ["PRIMARIES= 0.7 0.28 0.21 0.71 0.14 0.05 0.333333 0.333333"])
    name = ct.run([radiance_io, "colourspace", other_picture]).decode().splitlines()[0]
    space = name.split(": ", 1)[1]
    assert space == "radiance_rgb_0.7_0.28_0.21_0.71_0.14_0.05_0.333333_0.333333", space
    extended = os.path.join(tmp, "other.ocio")
    ct.run([radiance_io, "ocio-config", "--add-picture", other_picture, "-o", extended])
    check_picture(rb, extended, space, other_picture, tmp, tolerance=1e-5, sensitivity=1e-4)


if __name__ == "__main__":
    main()
