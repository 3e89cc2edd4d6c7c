# SPDX-License-Identifier: Apache-2.0
"""plugin/ocio/radiance.ocio is exactly what radiance-io ocio-config generates (so the committed
file cannot drift from the generator), and ociocheck accepts it."""

import colour_tools as ct


def main():
    shipped = ct.require_env("RADIANCE_SHIPPED_OCIO")
    radiance_io = ct.require_env("RADIANCE_IO")
    generated = ct.run([radiance_io, "ocio-config"])
    with open(shipped, "rb") as f:
        committed = f.read()
    if generated != committed:
        raise AssertionError(f"{shipped} differs from `radiance-io ocio-config`; regenerate it "
                             f"with: radiance-io ocio-config -o {shipped}")
    print("ok: the shipped config is the generator's output")

    ct.require_tool("ociocheck")
    report = ct.run(["ociocheck", "--iconfig", shipped]).decode()
    if "ERROR" in report or "passed" not in report:
        raise AssertionError(f"ociocheck does not pass {shipped}:\n{report}")
    print("ok: ociocheck passes")


if __name__ == "__main__":
    main()
