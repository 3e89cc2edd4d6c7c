# SPDX-License-Identifier: Apache-2.0
"""Each installed public header compiles on its own, with nothing but the installed include
folder: a user can include any of them first."""
import argparse
import concurrent.futures
import glob
import os
import subprocess

from install_support import fail


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--prefix", required=True)
    a = ap.parse_args()
    include = os.path.join(a.prefix, "include")
    headers = sorted(glob.glob(os.path.join(include, "radiance", "*.hpp")))
    if not headers:
        fail("no headers in %s/radiance" % include)

    def compile_alone(header):
        source = '#include "%s"\n' % os.path.relpath(header, include)
        r = subprocess.run([a.cxx, "-std=c++17", "-fsyntax-only", "-Wall", "-Wextra", "-I",
                            include, "-x", "c++", "-"], input=source.encode(),
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        return header, r.returncode, r.stdout.decode(errors="replace")

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        for header, rc, out in pool.map(compile_alone, headers):
            if rc != 0 or out.strip():
                fail("the installed %s does not compile cleanly on its own:\n%s" %
                     (os.path.relpath(header, include), out))
    print("%d installed headers compile on their own" % len(headers))


if __name__ == "__main__":
    main()
