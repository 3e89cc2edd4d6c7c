# SPDX-License-Identifier: Apache-2.0
"""A project outside the tree (tests/install/consumer) builds against radiance the ways a user
can, then reads a picture written by Radiance's pvalue and an octree written by oconv, and prints
what it read; the pixels must equal pvalue's decode, the cube getinfo's, the objects the scene's.
  --kind cmake-static   find_package(radiance CONFIG) on the install prefix, radiance::picture
  --kind cmake-shared   the same with radiance::picture_shared (libradiance_*.so.<major>)
  --kind pkg-config     the compiler with `pkg-config --cflags --libs radiance`
  --kind subproject     FetchContent from the source tree, as a parent project would"""
import argparse
import os
import re
import shutil
import subprocess

from install_support import (check_consumer_output, clean_env, fail, make_inputs,
                             project_version, run)

HERE = os.path.dirname(os.path.abspath(__file__))


def needed(binary):
    out = subprocess.run(["readelf", "-d", binary], stdout=subprocess.PIPE).stdout.decode()
    return re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kind", required=True,
                    choices=["cmake-static", "cmake-shared", "pkg-config", "subproject"])
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--libdir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--cmake", required=True)
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--generator", required=True)
    ap.add_argument("--cxx-flags", default="", help="e.g. the sanitizer flags of this build")
    ap.add_argument("--launcher", default="", help="compiler launcher (ccache) for subproject")
    a = ap.parse_args()
    version = project_version(a.source_dir)
    major = version.split(".")[0]
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    picture, octree = make_inputs(a.work)
    env = clean_env()
    build = os.path.join(a.work, "build")

    if a.kind == "pkg-config":
        env["PKG_CONFIG_PATH"] = os.path.join(a.prefix, a.libdir, "pkgconfig")
        got = run(["pkg-config", "--modversion", "radiance"], env=env).strip()
        if got != version:
            fail("pkg-config --modversion radiance says %r, expected %s" % (got, version))
        flags = run(["pkg-config", "--cflags", "--libs", "radiance"], env=env).split()
        os.makedirs(build)
        binary = os.path.join(build, "read_files")
        run([a.cxx, "-std=c++17"] + a.cxx_flags.split() +
            [os.path.join(HERE, "consumer", "read_files.cpp"), "-o", binary] + flags +
            ["-Wl,-rpath," + os.path.join(a.prefix, a.libdir)], env=env)
    else:
        args = [a.cmake, "-S", os.path.join(HERE, "consumer"), "-B", build, "-G", a.generator,
                "-DCMAKE_CXX_COMPILER=" + a.cxx, "-DCMAKE_CXX_FLAGS=" + a.cxx_flags]
        if a.kind == "subproject":
            # A Debug build compiles fastest. The consumer's CMakeLists.txt fails if tests,
            # plugin, CLI or install rules are on, and the whole build must make only the rooms
            # read_files links.
            args += ["-DRADIANCE_FROM=subproject", "-DRADIANCE_SOURCE_DIR=" + a.source_dir,
                     "-DCMAKE_BUILD_TYPE=Debug"]
            if a.launcher:
                args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=" + a.launcher)
        else:
            args += ["-DCMAKE_PREFIX_PATH=" + a.prefix,
                     "-DRADIANCE_VARIANT=" + ("_shared" if a.kind == "cmake-shared" else "")]
        out = run(args, env=env)
        if a.kind != "subproject":
            found = re.search(r"radiance (\S+) from (.*)", out)
            where = os.path.join(os.path.realpath(a.prefix), a.libdir, "cmake", "radiance")
            if not found or found.group(1) != version or \
                    os.path.realpath(found.group(2)) != where:
                fail("find_package(radiance) did not find %s in %s: %r" %
                     (version, where, found and found.group(0)))
        run([a.cmake, "--build", build, "-j", "2"], env=env)
        binary = os.path.join(build, "read_files")
        if a.kind == "subproject":
            made = {n for _, _, names in os.walk(build) for n in names}
            extra = sorted(made & {"radiance-io", "radiance.imageio.so", "libradiance_colour.a",
                                   "libradiance_core.so", "libradiance_picture.so"})
            if extra or "libradiance_picture.a" not in made:
                fail("a parent project's build made %s: only the static rooms it links (core, "
                     "picture, octree) should be built" % (extra or "no libradiance_picture.a"))
    libs = [n for n in needed(binary) if n.startswith("libradiance")]
    if a.kind in ("cmake-shared", "pkg-config"):
        want = {"libradiance_picture.so." + major, "libradiance_octree.so." + major}
        if not want <= set(libs):
            fail("%s links %s, expected the shared %s" % (binary, libs, sorted(want)))
    elif libs:
        fail("%s links %s, expected the static libraries" % (binary, libs))

    out = run([binary, picture, octree], env=env)
    check_consumer_output(out, picture, octree, version)
    print("%s consumer read both files as Radiance's tools do" % a.kind)


if __name__ == "__main__":
    main()
