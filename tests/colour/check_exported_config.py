# SPDX-License-Identifier: Apache-2.0
"""radiance-io ocio-config --base with OpenColorIO's built-in configs. radiance-io links the
OpenColorIO the library builds with (Debian's 2.1), which has no built-in configs and reads config
files of profile 2.1 at most:

- --base ocio://default and --base ocio://studio-config-latest are refused with a message naming
  that OCIO's version and the one-line export of the built-in config of profile 2.1 (the v1.0.0
  cg or studio config) with a newer OCIO.
- That command, run as the message gives it with PyPI's opencolorio, makes a file that --base
  accepts; PyPI's OpenColorIO then converts Radiance RGB to the base's own ACEScg and linear
  Rec.709 in the extended config as numpy's matrices from the published primaries do.
- A file exported from today's ocio://default (profile 2.5) is refused with a message naming the
  profile and the OCIO version.
"""

import os
import re
import subprocess
import sys

import colour_tools as ct  # first: it skips when numpy is missing
import numpy as np

TOLERANCE = 2e-5


def refusal(radiance_io, base, tmp):
    result = subprocess.run([radiance_io, "ocio-config", "--base", base, "-o",
                             os.path.join(tmp, "refused.ocio")], capture_output=True)
    message = (result.stdout + result.stderr).decode(errors="replace")
    if result.returncode == 0:
        raise AssertionError(f"--base {base} was accepted")
    return message


def main():
    radiance_io = ct.require_env("RADIANCE_IO")
    ocio = ct.require_pyopencolorio()
    tmp = ct.workdir()
    rng = np.random.default_rng(5)
    pixels = rng.uniform(0.01, 3.0, (64, 3))

    for uri, kind in (("ocio://default", "cg"), ("ocio://studio-config-latest", "studio")):
        message = refusal(radiance_io, uri, tmp)
        loadable = f"{kind}-config-v1.0.0_aces-v1.3_ocio-v2.1"
        command = re.search(r'python3 -c "([^"]+)"', message)
        if not re.search(r"OpenColorIO 2\.\d+\.\d+", message) or loadable not in message or \
                not command:
            raise AssertionError(f"--base {uri}: the refusal does not show the way: {message!r}")
        print(f"ok: --base {uri} is refused: {message.strip()}")
        subprocess.run([sys.executable, "-c", command.group(1)], cwd=tmp, check=True)
        exported = os.path.join(tmp, loadable + ".ocio")
        extended = os.path.join(tmp, kind + "-radiance.ocio")
        ct.run([radiance_io, "ocio-config", "--base", exported, "-o", extended])
        config = ocio.Config.CreateFromFile(extended)
        for target, primaries in (("ACEScg", ct.AP1), ("Linear Rec.709 (sRGB)", ct.REC709)):
            values = np.ascontiguousarray(pixels, dtype=np.float32)
            processor = config.getProcessor("Radiance RGB", target).getDefaultCPUProcessor()
            processor.applyRGB(values)
            ct.expect_close(values, pixels @ ct.np_rgb_to_rgb(ct.RADIANCE, primaries).T,
                            TOLERANCE, f"the exported {loadable} extended: Radiance RGB -> "
                            f"{target}, by PyPI's OpenColorIO {ocio.GetVersion()}")

    latest = os.path.join(tmp, "default-latest.ocio")
    ocio.Config.CreateFromFile("ocio://default").serialize(latest)
    message = refusal(radiance_io, latest, tmp)
    if latest not in message or not re.search(r"version 2\.\d+", message) or \
            not re.search(r"OpenColorIO library \(2\.\d+\.\d+\)", message):
        raise AssertionError(f"a profile 2.5 config file: {message!r}")
    print("ok: an exported ocio://default (profile "
          f"{ocio.Config.CreateFromFile('ocio://default').getMajorVersion()}."
          f"{ocio.Config.CreateFromFile('ocio://default').getMinorVersion()}) is refused: "
          + message.strip().splitlines()[0])


if __name__ == "__main__":
    main()
