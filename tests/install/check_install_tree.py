# SPDX-License-Identifier: Apache-2.0
"""`cmake --install BUILD --prefix PREFIX` into a fresh PREFIX gives the documented tree, and
nothing in it refers back to the build or source tree: no file (binaries included) contains
either path, every RUNPATH is relative to the file ($ORIGIN), and the installed OCIO config is the one the
installed radiance-io (and the plugin, which builds the same config in memory) uses."""
import argparse
import glob
import os
import re
import shutil
import subprocess

from install_support import clean_env, fail, project_version, run


def elf_dynamic(path):
    r = subprocess.run(["readelf", "-d", path], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    return r.stdout.decode() if r.returncode == 0 else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cmake", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--libdir", required=True)
    ap.add_argument("--plugin-dir", default="")
    ap.add_argument("--rooms", required=True, help="comma-separated")
    ap.add_argument("--ocio", action="store_true", help="OpenColorIO was found")
    ap.add_argument("--manual", help="the manual page, when help2man made one")
    a = ap.parse_args()
    version = project_version(a.source_dir)
    major = version.split(".")[0]
    prefix = a.prefix
    shutil.rmtree(prefix, ignore_errors=True)
    run([a.cmake, "--install", a.build_dir, "--prefix", prefix])

    headers = sorted(os.path.basename(h) for h in
                     glob.glob(os.path.join(a.source_dir, "lib", "include", "radiance", "*.hpp")))
    expected = ["bin/radiance-io", "include/radiance/version.hpp",
                "%s/cmake/radiance/radianceConfig.cmake" % a.libdir,
                "%s/cmake/radiance/radianceConfigVersion.cmake" % a.libdir,
                "%s/cmake/radiance/radianceTargets.cmake" % a.libdir,
                "%s/pkgconfig/radiance.pc" % a.libdir,
                "share/doc/radiance-oiio/LICENSE", "share/doc/radiance-oiio/CHANGELOG.md"]
    expected += ["include/radiance/" + h for h in headers]
    for room in a.rooms.split(","):
        expected += ["%s/libradiance_%s.a" % (a.libdir, room),
                     "%s/libradiance_%s.so.%s" % (a.libdir, room, version)]
    if a.ocio:
        expected.append("share/radiance-oiio/ocio/radiance.ocio")
    if a.manual:
        expected.append(a.manual)
    if a.plugin_dir:
        expected += [os.path.join(a.plugin_dir, f) for f in
                     ("radiance.imageio.so", "libradiance_oiio.so", "libradiance_oiio_preload.so",
                      "python/radiance_oiio/__init__.py", "python/radiance_oiio/_build.py")]
        expected.append("include/radiance_oiio/register_format.hpp")
    missing = [f for f in expected if not os.path.isfile(os.path.join(prefix, f))]
    if missing:
        fail("not installed: " + ", ".join(missing))

    # Shared libraries: the soname carries the major version.
    for room in a.rooms.split(","):
        lib = os.path.join(prefix, a.libdir, "libradiance_%s.so.%s" % (room, version))
        soname = "libradiance_%s.so.%s" % (room, major)
        if "Library soname: [%s]" % soname not in elf_dynamic(lib):
            fail("%s has no soname %s" % (lib, soname))
        link = os.path.join(prefix, a.libdir, soname)
        if os.path.realpath(link) != os.path.realpath(lib):
            fail("%s does not lead to %s" % (link, lib))

    # Nothing points back: neither path in any file, RUNPATHs only relative to $ORIGIN.
    roots = sorted({os.path.realpath(p) for p in (a.build_dir, a.source_dir)} |
                   {os.path.abspath(p) for p in (a.build_dir, a.source_dir)})
    files = []
    for dirpath, _, names in os.walk(prefix):
        files += [os.path.join(dirpath, n) for n in names]
    for path in files:
        if os.path.islink(path):
            target = os.readlink(path)
            if os.path.isabs(target):
                fail("%s is an absolute link to %s" % (path, target))
            continue
        data = open(path, "rb").read()
        for root in roots:
            if root.encode() in data:
                fail("%s contains the path %s" % (path, root))
        dynamic = elf_dynamic(path)
        for entry in re.findall(r"\((?:RUNPATH|RPATH)\)\s+Library r(?:un)?path: \[(.*)\]",
                                dynamic or ""):
            for d in entry.split(":"):
                if not d.startswith("$ORIGIN"):
                    fail("%s has the library search path %s" % (path, d))

    if a.ocio:
        shipped = open(os.path.join(prefix, "share/radiance-oiio/ocio/radiance.ocio")).read()
        generated = run([os.path.join(prefix, "bin", "radiance-io"), "ocio-config"],
                        env=clean_env())
        if shipped != generated:
            fail("the installed radiance.ocio differs from what the installed radiance-io "
                 "ocio-config writes")
    print("installed %d files into %s" % (len(files), prefix))


if __name__ == "__main__":
    main()
