# SPDX-License-Identifier: Apache-2.0
"""radiance-io ocio-config --base extends the ACES CG config of ../shared/ocio with Radiance's
spaces: ociocheck passes, conversions agree with numpy within 1e-5, and scene-to-display
conversions keep the config's default view transform (lost by OCIO 2.1.2's createEditableCopy)."""

import os

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

TOLERANCE = 1e-5


def main():
    radiance_io = ct.require_env("RADIANCE_IO")
    shared = ct.require_env("RADIANCE_SHARED_DIR")
    base = os.path.join(shared, "ocio", "cg-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio")
    if not os.path.exists(base):
        ct.missing(f"{base} is absent")
    ct.require_tool("oiiotool")
    ct.require_tool("ociocheck")
    tmp = ct.workdir()
    extended = os.path.join(tmp, "aces-radiance.ocio")
    primaries = ["0.68", "0.32", "0.265", "0.69", "0.15", "0.06", "0.3127", "0.329"]
    ct.run([radiance_io, "ocio-config", "--base", base, "--add-primaries", *primaries,
            "-o", extended])

    report = ct.run(["ociocheck", "--iconfig", extended]).decode()
    if "ERROR" in report or "passed" not in report:
        raise AssertionError(f"ociocheck does not pass the extended config:\n{report}")
    for space in ("Radiance RGB", "Radiance XYZ", "CIE XYZ-D65 - Scene-referred",
                  "radiance_rgb_0.68_0.32_0.265_0.69_0.15_0.06_0.3127_0.329"):
        if f"\n{space}\n" not in report:
            raise AssertionError(f"{space} missing from the extended config")
    print("ok: ociocheck passes and lists the added spaces")

    rng = np.random.default_rng(3)
    pixels = np.vstack([np.eye(3), rng.uniform(0.01, 4.0, (30, 3))])

    def check(source, target, matrix):
        ct.expect_close(ct.oiiotool_convert(extended, pixels, source, target, tmp),
                        pixels @ matrix.T, TOLERANCE, f"{source} -> {target} (ACES config)")

    check("Radiance RGB", "ACEScg", ct.np_rgb_to_rgb(ct.RADIANCE, ct.AP1))
    check("Radiance RGB", "Linear Rec.709 (sRGB)", ct.np_rgb_to_rgb(ct.RADIANCE, ct.REC709))
    check("Radiance XYZ", "ACES2065-1", ct.np_rgb_to_rgb(ct.XYZ_E, ct.AP0))
    check("radiance_rgb_0.68_0.32_0.265_0.69_0.15_0.06_0.3127_0.329", "lin_rec709",
          ct.np_rgb_to_rgb(((0.68, 0.32), (0.265, 0.69), (0.15, 0.06), ct.WHITE_D65), ct.REC709))
    # "linear", the plugin's tag for Rec.709 pictures, is made an alias of the config's linear
    # Rec.709 (the unextended config does not resolve it, and OIIO 2.4 then converts nothing).
    check("linear", "ACEScg", ct.np_rgb_to_rgb(ct.REC709, ct.AP1))

    # Scene-referred to the display-referred CIE-XYZ-D65 goes through the default view transform,
    # Un-tone-mapped: white must come out as D65, not tone-mapped (0.593, 0.624, 0.680).
    white = ct.oiiotool_convert(extended, np.ones((1, 3)), "lin_rec709", "CIE-XYZ-D65", tmp)
    ct.expect_close(white, ct.xyz_of_white(ct.WHITE_D65)[None, :], TOLERANCE,
                    "lin_rec709 white -> CIE-XYZ-D65 keeps the default view transform")


if __name__ == "__main__":
    main()
