# SPDX-License-Identifier: Apache-2.0
"""OpenImageIO's own size limits, as the plugin follows them on each OIIO version.

From OIIO 2.5 on, the plugin takes limits:imagesize_MB (and, from 3.2, limits:resolution) from
OIIO and check_open applies limits:channels: set low with oiiotool --oiioattrib, each refuses a
picture over it, with a message naming the limit and how to set it. OIIO 2.4 applies none of
them in any reader, and neither does the plugin there: the same pictures read.
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import oiio_support as s  # noqa: E402


def main():
    setup = s.Setup(__doc__, need_shared=True)
    checks = s.Checks()
    rgb = setup.render()  # 32 x 24: 9 KiB of floats
    big = setup.path("big.hdr")
    setup.radiance_to(["pfilt", "-x", "600", "-y", "450", "-1", rgb], big)  # 3.1 MiB of floats
    spectral = setup.path("spectral.hdr")
    shutil.copy(setup.corpus("radiance-tools", "spectral6.hdr"), spectral)
    version = setup.oiio_version[:2]

    def info(limit, value, picture):
        r = setup.oiio(["oiiotool", "--oiioattrib", limit, value, "--info", picture],
                       preload=True, check=False)
        return r.returncode, (r.stdout + r.stderr).decode(errors="replace")

    cases = [("limits:imagesize_MB", "1", big, version >= (2, 5), "limits:imagesize_MB"),
             ("limits:resolution", "16", rgb, version >= (3, 2), "limits:resolution"),
             ("limits:channels", "4", spectral, version >= (2, 5), "limits:channels")]
    for limit, value, picture, applies, named in cases:
        code, text = info(limit, value, picture)
        if applies:
            checks.expect(code != 0 and named in text,
                          "%s %s on OIIO %s: %s" % (limit, value, setup.oiio_version, text))
        else:
            checks.expect(code == 0 and "radiance" in text,
                          "%s %s on OIIO %s, which has no such limit: %s"
                          % (limit, value, setup.oiio_version, text))
        code, text = info(limit, "0" if limit != "limits:channels" else "1024", picture)
        checks.expect(code == 0, "%s lifted on OIIO %s: %s" % (limit, setup.oiio_version, text))
    checks.finish()


main()
