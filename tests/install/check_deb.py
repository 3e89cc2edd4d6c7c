# SPDX-License-Identifier: Apache-2.0
"""`cpack -G DEB` makes radiance-oiio_<version>_<arch>.deb; its Depends name the package of every
library its binaries link directly (what dpkg-shlibdeps should have found); unpacked with dpkg -x
into a scratch root, its radiance-io runs and stock OIIO (oiiotool, Python) reads and writes
through its plugin;
and lintian reports nothing beyond the findings listed (with the reason each stays) in ACCEPTED."""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess

from check_installed_plugin import check_plugin
from install_support import clean_env, fail, make_inputs, missing, run

# lintian tags the package keeps, and why.
ACCEPTED = {
    # One package carries the runtime files and the development files (headers, .so links, CMake
    # and pkg-config packages) by design; Debian itself would split it into lib*N and -dev ones.
    "package-name-doesnt-match-sonames": "one package, not one per soname",
    "link-to-shared-library-in-wrong-package": "the .so links live beside their libraries",
    # CPack's maintainer scripts call ldconfig on top of the ldconfig trigger the package
    # declares; an own empty postinst/postrm would only trade this for maintainer-script-empty.
    "maintscript-calls-ldconfig": "CPack's postinst/postrm, harmless next to the trigger",
    # C++ libraries: their symbols files would list mangled names per release; the shlibs file
    # (soname = major version) is there.
    "no-symbols-control-file": "shlibs file instead",
    # Hardening flags are the distribution's choice: a build with dpkg-buildflags' CXXFLAGS and
    # LDFLAGS has them.
    "hardening-no-bindnow": "dpkg-buildflags' LDFLAGS add -z now",
    "hardening-no-fortify-functions": "dpkg-buildflags' CXXFLAGS add _FORTIFY_SOURCE",
    # A build configured for /usr (-DCMAKE_INSTALL_PREFIX=/usr, as distributions build) installs
    # libraries and radiance.pc in /usr/lib/<multiarch>; one configured for /usr/local, as the
    # tests' build is, has plain lib/.
    "pkg-config-unavailable-for-cross-compilation": "multiarch libdir only for a /usr build",
}


def dynamic_needed(path):
    out = subprocess.run(["readelf", "-d", path], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL).stdout.decode()
    return re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", out)


def owning_package(path):
    """The Debian package that installed `path` (also under merged /usr)."""
    candidates = [path, os.path.realpath(path)]
    for p in list(candidates):
        if p.startswith("/usr/lib/"):
            candidates.append(p[len("/usr"):])
        elif p.startswith("/lib/"):
            candidates.append("/usr" + p)
    for p in candidates:
        r = subprocess.run(["dpkg", "-S", p], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        if r.returncode == 0:
            return r.stdout.decode().split(":")[0].strip()
    fail("no Debian package owns %s" % path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--cpack", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--version", required=True)
    ap.add_argument("--plugin-dir", required=True, help="relative to /usr, or absolute")
    a = ap.parse_args()
    for tool in ("dpkg", "dpkg-deb", "dpkg-shlibdeps", "lintian", "readelf", "ldd"):
        if not shutil.which(tool):
            missing("%s is not installed (scripts/setup.sh installs it)" % tool)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    run([a.cpack, "--config", os.path.join(a.build_dir, "CPackConfig.cmake"), "-G", "DEB",
         "-B", a.work])
    arch = run(["dpkg", "--print-architecture"]).strip()
    deb = os.path.join(a.work, "radiance-oiio_%s_%s.deb" % (a.version, arch))
    if not os.path.isfile(deb):
        fail("cpack made %s, not %s" % (glob.glob(os.path.join(a.work, "*.deb")), deb))

    root = os.path.join(a.work, "root")
    run(["dpkg", "-x", deb, root])
    depends = run(["dpkg-deb", "-f", deb, "Depends"])
    depended = {d.strip().split()[0] for d in depends.split(",") if d.strip()}
    own = {os.path.basename(p) for p in glob.glob(os.path.join(root, "usr", "**", "*.so*"),
                                                  recursive=True)}
    needed = {}
    for dirpath, _, names in os.walk(root):
        for n in names:
            path = os.path.join(dirpath, n)
            if os.path.islink(path):
                continue
            libs = dynamic_needed(path)
            if not libs:
                continue
            # Where the loader finds each library, from ldd (the package's own ones in the root).
            ldd = run(["ldd", path], env=clean_env(LD_LIBRARY_PATH=os.pathsep.join(
                {os.path.dirname(p) for p in glob.glob(os.path.join(root, "usr", "lib", "**",
                                                                    "*.so*"), recursive=True)})))
            found = dict(re.findall(r"^\s*(\S+) => (/\S+)", ldd, re.M))
            found.update((os.path.basename(p), p) for p in re.findall(r"^\s*(/\S+) \(", ldd, re.M))
            for lib in libs:
                if lib in own:
                    continue
                if lib not in found:
                    fail("%s needs %s, which the loader does not find" % (path, lib))
                needed.setdefault(owning_package(found[lib]), set()).add(lib)
    missing = sorted(p for p in needed if p not in depended)
    if missing:
        fail("Depends (%s) lacks %s, which the binaries link: %s" %
             (depends.strip(), missing, {p: sorted(needed[p]) for p in missing}))

    # Run what was unpacked, with nothing from the build tree.
    radiance_io = os.path.join(root, "usr", "bin", "radiance-io")
    got = run([radiance_io, "--version"], env=clean_env()).strip()
    if got != "radiance-io %s" % a.version:
        fail("the packaged radiance-io --version says %r" % got)
    os.makedirs(os.path.join(a.work, "files"))
    picture, _ = make_inputs(os.path.join(a.work, "files"))
    info = json.loads(run([radiance_io, "info", picture, "--json"], env=clean_env()))
    if (info.get("width"), info.get("height")) != (16, 5):
        fail("the packaged radiance-io info says %r" % info)
    plugin_dir = os.path.join(root, "usr", a.plugin_dir) if not os.path.isabs(a.plugin_dir) \
        else root + a.plugin_dir
    check_plugin(plugin_dir, os.path.join(a.work, "oiiotool"), a.version)

    # lintian: every finding is one of ACCEPTED.
    r = subprocess.run(["lintian", "--display-info", "--pedantic", "--no-tag-display-limit", deb],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=900)
    out = r.stdout.decode(errors="replace")
    tags = re.findall(r"^[EWIPX]: radiance-oiio(?: \w+)?: (\S+)", out, re.M)
    unexpected = sorted(set(t for t in tags if t not in ACCEPTED))
    if unexpected or r.returncode not in (0, 1, 2):
        fail("lintian (exit %d) finds %s:\n%s" % (r.returncode, unexpected,
                                                  "\n".join(l for l in out.splitlines()
                                                            if not l.startswith("N:"))))
    print("%s: Depends %s; radiance-io and the plugin work from dpkg -x; lintian: %s" %
          (os.path.basename(deb), sorted(depended), ", ".join(sorted(set(tags))) or "clean"))


if __name__ == "__main__":
    main()
