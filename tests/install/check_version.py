# SPDX-License-Identifier: Apache-2.0
"""Every place a user sees the version shows the one in the top CMakeLists.txt: `radiance-io
--version`, the plugin's library version as `oiiotool --help` lists it, and a CHANGELOG.md section."""
import argparse
import os
import re
import subprocess

from install_support import fail, project_version, sanitizer_preloads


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
        out = subprocess.run(["oiiotool", "--help"], stdout=subprocess.PIPE, env=env,
                             timeout=60).stdout.decode()
        libraries = [l for l in out.splitlines() if l.startswith("Dependent libraries:")]
        if not libraries or ("radiance-oiio %s" % version) not in libraries[0]:
            fail("oiiotool --help does not list 'radiance-oiio %s': %r" % (version, libraries))

    changelog = open(os.path.join(a.source_dir, "CHANGELOG.md")).read()
    if not re.search(r"^## %s\b" % re.escape(version), changelog, re.M):
        fail("CHANGELOG.md has no '## %s' section" % version)
    print("version %s everywhere" % version)


if __name__ == "__main__":
    main()
