# SPDX-License-Identifier: Apache-2.0
"""Every place a user sees the version shows the one in the top CMakeLists.txt: `radiance-io
--version`, the plugin's library version as OIIO lists it (its library_list attribute, which
`oiiotool --help` shows in 2.4), and a CHANGELOG.md section."""
import argparse
import os
import re
import subprocess

from install_support import expect_plugin_version, fail, project_version, sanitizer_preloads
import oiio_versions  # noqa: E402 (tests/ is on the path through install_support)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--radiance-io", required=True)
    ap.add_argument("--plugin-dir")
    a = ap.parse_args()
    version = project_version(a.source_dir)

    out = subprocess.run([a.radiance_io, "--version"], stdout=subprocess.PIPE, check=True,
                         timeout=60).stdout.decode()
    if out != "radiance-io %s\n" % version:
        fail("radiance-io --version printed %r, expected 'radiance-io %s'" % (out, version))

    if a.plugin_dir:
        env = dict(os.environ, OIIO_LIBRARY_PATH=a.plugin_dir)
        preload = sanitizer_preloads(env)
        if preload:
            env["LD_PRELOAD"] = ":".join(preload)
        expect_plugin_version(oiio_versions.require_tool("oiiotool"), env, version,
                              "OIIO_LIBRARY_PATH=" + a.plugin_dir)

    changelog = open(os.path.join(a.source_dir, "CHANGELOG.md")).read()
    if not re.search(r"^## %s\b" % re.escape(version), changelog, re.M):
        fail("CHANGELOG.md has no '## %s' section" % version)
    print("version %s everywhere" % version)


if __name__ == "__main__":
    main()
