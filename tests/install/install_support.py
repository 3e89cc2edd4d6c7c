# SPDX-License-Identifier: Apache-2.0
"""What the checks of an installed tree share: a picture and an octree written by Radiance 6.0a's
own programs, and what Radiance's programs say they contain, to compare a consumer's output with;
a scrubbed environment, so a check sees only the installed tree."""
import os
import re
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_support import Radiance, fail, missing, sanitizer_preloads  # noqa: E402,F401

WIDTH, HEIGHT = 16, 5
SCENE = """void plastic red
0
0
5 .8 .2 .2 0 0

red sphere ball
0
0
4 1 2 3 1.5
"""
SCENE_OBJECTS = [("plastic", "red"), ("sphere", "ball")]


def project_version(source_dir):
    """The version in the top CMakeLists.txt's project() line, read here independently."""
    text = open(os.path.join(source_dir, "CMakeLists.txt")).read()
    m = re.search(r"project\(\s*radiance_oiio\s+VERSION\s+(\d+\.\d+\.\d+)", text)
    if not m:
        fail("no project(radiance_oiio VERSION x.y.z) in the top CMakeLists.txt")
    return m.group(1)


def make_inputs(work):
    """Writes picture.hdr (pvalue -r: RGBE, new RLE, values spanning a wide range) and scene.oct
    (oconv -f: frozen, with a cube given by -b) into `work`; returns their paths."""
    radiance = Radiance()
    values = []
    for y in range(HEIGHT):
        for x in range(WIDTH):
            values += [0.01 * (x + 1) * (y + 1), 3.5 if x < 8 else 0.25, 100.0 / (x + y + 1)]
    raw = struct.pack("<%df" % len(values), *values)
    picture = os.path.join(work, "picture.hdr")
    radiance.run_to_file(["pvalue", "-r", "-h", "-df", "-H", "-y", HEIGHT, "+x", WIDTH], picture,
                         stdin=raw)
    with open(os.path.join(work, "scene.rad"), "w") as f:
        f.write(SCENE)
    octree = os.path.join(work, "scene.oct")
    radiance.run_to_file(["oconv", "-f", "-b", "-1", "-2", "-3", "10", "scene.rad"], octree,
                         cwd=work)
    return picture, octree


def radiance_pixels(picture):
    """The picture's pixels as pvalue decodes them: a list of (r, g, b) float32 triples."""
    data = Radiance().pvalue_floats(picture)
    floats = struct.unpack("<%df" % (len(data) // 4), data)
    return [tuple(floats[i:i + 3]) for i in range(0, len(floats), 3)]


def radiance_cube(octree):
    """The octree's cube (x, y, z, size) as getinfo -d prints it."""
    words = Radiance().run(["getinfo", "-d", octree]).decode().split()
    return tuple(float(w) for w in words[-4:])


def float32(text):
    return struct.unpack("<f", struct.pack("<f", float(text)))[0]


def check_consumer_output(out, picture, octree, version):
    """`out` is what tests/install/consumer/read_files printed for `picture` and `octree`."""
    lines = out.splitlines()
    if not lines or lines[0] != "version %s %s" % (version, version):
        fail("consumer's header and library versions: %r, expected %s" % (lines[:1], version))
    if lines[1] != "picture %d %d 3" % (WIDTH, HEIGHT):
        fail("consumer read the picture as %r, expected %dx%d RGB" % (lines[1], WIDTH, HEIGHT))
    expected = radiance_pixels(picture)
    got = [tuple(float32(v) for v in l.split()) for l in lines[2:2 + len(expected)]]
    for i, (g, e) in enumerate(zip(got, expected)):
        if g != e:
            fail("pixel %d: consumer read %r, pvalue %r" % (i, g, e))
    if len(got) != len(expected):
        fail("consumer printed %d pixels, pvalue %d" % (len(got), len(expected)))
    words = lines[2 + len(expected)].split()
    cube = tuple(float(w) for w in words[3:7])
    if words[:3] != ["octree", str(len(SCENE_OBJECTS)), "frozen"] or cube != radiance_cube(octree):
        fail("consumer read the octree as %r; getinfo -d gives the cube %r, the scene has %d "
             "objects" % (words, radiance_cube(octree), len(SCENE_OBJECTS)))
    objects = [tuple(l.split()[1:]) for l in lines[3 + len(expected):]]
    if objects != SCENE_OBJECTS:
        fail("consumer read the scene objects %r, expected %r" % (objects, SCENE_OBJECTS))


def listed_plugin_version(oiiotool, env):
    """What OIIO's library_list attribute says of the "radiance" format, as `oiiotool` (with
    `env`) sees it: the plugin's radiance_imageio_library_version(), or None when OIIO did not
    load it. OIIO 2.4's --help prints the list too, 3.x's does not: the attribute works on all."""
    out = run([oiiotool, "--echo", "{getattribute(library_list)}"], env=env)
    for entry in out.strip().split(";"):
        if entry.startswith("radiance:"):
            return entry[len("radiance:"):]
    return None


def expect_plugin_version(oiiotool, env, version, where):
    listed = listed_plugin_version(oiiotool, env)
    if not listed or not listed.startswith("radiance-oiio %s" % version) or \
            listed[len("radiance-oiio %s" % version):][:1] not in ("", " "):
        fail("OIIO with %s lists the radiance plugin as %r, expected radiance-oiio %s" %
             (where, listed, version))


def clean_env(**extra):
    """The environment without anything that could point a program at the build tree."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("LD_LIBRARY_PATH", "LD_PRELOAD", "OIIO_LIBRARY_PATH",
                        "OPENIMAGEIO_PLUGIN_PATH", "PKG_CONFIG_PATH", "CMAKE_PREFIX_PATH",
                        "OPENIMAGEIO_OPTIONS")}
    env.update(extra)
    return env


def run(cmd, env=None, cwd=None, timeout=600):
    """Runs cmd and returns its standard output; a failure fails the check with its output."""
    r = subprocess.run([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       env=env, cwd=cwd, timeout=timeout)
    if r.returncode != 0:
        fail("%s exited %d:\n%s%s" % (" ".join(str(c) for c in cmd), r.returncode,
                                      r.stdout.decode(errors="replace"),
                                      r.stderr.decode(errors="replace")))
    return r.stdout.decode(errors="replace")
