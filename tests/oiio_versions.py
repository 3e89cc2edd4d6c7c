# SPDX-License-Identifier: Apache-2.0
"""The OpenImageIO a check runs against, and the tools and Python module that version ships.

Every build of the project is for one OIIO (Debian's 2.4.7, or a 3.x SDK chosen with
-DOpenImageIO_DIR), and ctest gives each test of that build (tests/CMakeLists.txt):
  RADIANCE_OIIO_VERSION    "2.4.7.1", "3.0.21.0", "3.2.2.0"
  RADIANCE_OIIO_BIN        the folder of that OIIO's oiiotool and idiff ("" for PATH)
  RADIANCE_OIIO_PYTHON     the folder holding its Python module `OpenImageIO`
  RADIANCE_PLUGIN_DIR      radiance.imageio.so, the preload library, python/radiance_oiio
A check written against these runs unchanged on every version (tests/README.md says how).

The 3.x wheels have no iinfo or iconvert: command() turns `iinfo [-a] -v FILE` into
`oiiotool [-a] --info -v FILE` and `iconvert IN OUT` into `oiiotool IN -o OUT`, and info_lines()
drops the "Reading FILE" line oiiotool prints first, so the text reads the same either way.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_support import missing  # noqa: E402


def version():
    """(major, minor, patch) of the OIIO this build is for."""
    text = os.environ.get("RADIANCE_OIIO_VERSION", "")
    if not text:
        out = subprocess.run([tool("oiiotool"), "--version"], stdout=subprocess.PIPE).stdout
        text = out.decode().split()[-1]
    return tuple(int(p) for p in text.split(".")[:3])


def tool(name):
    """The path of this OIIO's tool `name`, or None when this version does not ship it."""
    folder = os.environ.get("RADIANCE_OIIO_BIN", "")
    if folder:
        path = os.path.join(folder, name)
        return path if os.access(path, os.X_OK) else None
    return shutil.which(name)


def require_tool(name):
    path = tool(name)
    if not path:
        missing("OpenImageIO %s's %s is not installed" % (".".join(map(str, version())), name))
    return path


def command(args):
    """args with its OIIO tool resolved for this version (iinfo and iconvert through oiiotool
    where they are not shipped); other programs are left as they are."""
    name, rest = str(args[0]), [str(a) for a in args[1:]]
    if name == "iinfo" and not tool("iinfo"):
        flags = ["-a"] if "-a" in rest else []
        rest = [a for a in rest if a != "-a"]
        verbose = ["-v"] if "-v" in rest else []
        return [require_tool("oiiotool")] + flags + ["--info"] + verbose + \
            [a for a in rest if a != "-v"]
    if name == "iconvert" and not tool("iconvert"):
        return [require_tool("oiiotool"), rest[0], "-o", rest[1]]
    if name in ("iinfo", "iconvert", "oiiotool", "idiff", "maketx"):
        return [require_tool(name)] + rest
    return [name] + rest


def info_lines(text):
    """iinfo's (or oiiotool --info's) output as iinfo 2.4 prints it: without oiiotool's "Reading
    FILE" lines, and with the line breaks inside a quoted value written as \\n (OIIO 3.x prints
    them as they are, so a value may span lines)."""
    lines, open_value = [], False
    for line in text.split("\n"):
        if open_value:
            lines[-1] += "\\n" + line
        elif line.startswith("Reading "):
            continue
        else:
            lines.append(line)
        quotes = line.replace('\\\\', "").replace('\\"', "").count('"')
        open_value = open_value != (quotes % 2 == 1)
    return "\n".join(lines)


def linear_rec709():
    """What this version calls scene-linear Rec.709 (the plugin's tag for Rec.709 PRIMARIES)."""
    v = version()[:2]
    if v >= (3, 1):
        return "lin_rec709_scene"
    if v >= (3, 0):
        return "lin_rec709"
    if v >= (2, 5):
        return "lin_srgb"
    return "linear"


def python_path():
    """The folder of this OIIO's Python module, or missing() when there is none."""
    folder = os.environ.get("RADIANCE_OIIO_PYTHON", "")
    if not folder or not os.path.isdir(folder) or not any(
            n == "OpenImageIO" or n.startswith("OpenImageIO.") for n in os.listdir(folder)):
        missing("no Python module for OpenImageIO %s (RADIANCE_OIIO_PYTHON='%s')"
                % (".".join(map(str, version())), folder))
    return folder


def plugin_dir():
    folder = os.environ.get("RADIANCE_PLUGIN_DIR", "")
    if not os.path.exists(os.path.join(folder, "radiance.imageio.so")):
        missing("radiance.imageio.so not found (RADIANCE_PLUGIN_DIR='%s')" % folder)
    return folder
