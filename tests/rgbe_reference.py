# SPDX-License-Identifier: Apache-2.0
"""The Python checks' one reference for Radiance's shared-exponent pixels (format spec A.5), in
numpy, written from the spec alone: nothing here runs the project's code or Radiance's.

Both directions are exact in float64: a float32 has a 24-bit significand and an exponent in
[-149, 127], so scaling it by 2^(8 - e) (e in [-105, 128]) is a power-of-two scaling that float64
holds without rounding, and a mantissa and exponent byte decode to a value of nine significant bits
that float64 holds exactly before the one rounding to float32.

encode: NaN, negatives and -0 count as 0; d is a pixel's largest component, all bytes 0 when
d <= 1e-32 (Radiance's black threshold); d = f * 2^e with f in [0.5, 1); mantissa = trunc(c * 2^(8
- e)), exponent byte e + 128. From d >= 2^127 (or +Inf) on, the exponent byte is 255 and mantissas
saturate at 255: the project's definition where Radiance's byte would wrap to black.
decode: exponent byte 0 is black; otherwise (m + 0.5) * 2^(E - 136), or m * 2^(E - 136) without
the offset, rounded once to float32.

numpy is imported by each function, so that a check can import this module before it has called
check_support.require_numpy().
"""


def encode(pixels):
    """The bytes (N mantissas, then the exponent) that encoding must give, as uint8 of shape
    (count, N + 1), for float32 pixels of shape (count, N)."""
    import numpy as np
    px = np.asarray(pixels, dtype=np.float32)
    c = np.where(np.isnan(px) | (px <= 0), 0.0, px.astype(np.float64))
    d = c.max(axis=1)
    _, e = np.frexp(np.where(np.isinf(d), 1.0, d))
    e = np.where(d >= 2.0 ** 127, 127, e)  # +Inf included
    finite = np.where(np.isinf(c), 0.0, c)
    scaled = np.where(np.isinf(c), 255.0, np.trunc(np.ldexp(finite, (8 - e)[:, None])))
    m = np.minimum(scaled, 255).astype(np.uint8)
    out = np.concatenate([m, (e + 128).astype(np.uint8)[:, None]], axis=1)
    out[d <= 1e-32] = 0
    return out


def decode(mantissas, exponents, offset=True):
    """The float32 values mantissas (shape (..., N)) with exponent bytes (shape (...)) must decode
    to: (m + 0.5) * 2^(E - 136), or m * 2^(E - 136) when offset is False; 0 where E = 0."""
    import numpy as np
    m = np.asarray(mantissas).astype(np.float64) + (0.5 if offset else 0.0)
    exponents = np.asarray(exponents)
    v = np.ldexp(m, exponents.astype(np.int32)[..., None] - 136).astype(np.float32)
    v[exponents == 0] = 0.0
    return v
