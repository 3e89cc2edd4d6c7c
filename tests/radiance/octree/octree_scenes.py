# SPDX-License-Identifier: Apache-2.0
"""Scenes for the octree cross-checks, written out with what they contain, so the expected object
counts and type counts come from the scene text we wrote, not from the code under test.

The main scene is built to exercise pruning: it has materials, patterns and aliases that nothing
uses (directly, through chains, or through names in string arguments) next to ones that are used in
each of those ways. Rendering with rpict -ab 0 sees all of its geometry."""
import collections
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import radiance_tools as rt  # noqa: E402

# (modifier, type, name, string args, real args, used by the geometry?)
Prim = collections.namedtuple("Prim", "mod type name sargs rargs used")

MAIN = [
    Prim("void", "plastic", "unused_a", [], [.2, .2, .2, 0, 0], False),
    Prim("void", "plastic", "red", [], [.7, .1, .1, 0, 0], True),
    Prim("void", "light", "bright", [], [100, 100, 100], True),
    Prim("void", "plastic", "green", [], [.1, .7, .1, 0, 0], True),
    Prim("void", "plastic", "blue", [], [.1, .1, .7, 0, 0], True),
    Prim("void", "brightfunc", "unused_pat", ["stripe", "mix.cal"], [], False),
    Prim("unused_pat", "plastic", "unused_mat", [], [.5, .5, .5, 0, 0], False),
    Prim("void", "brightfunc", "stripes", ["stripe", "mix.cal"], [], True),
    Prim("stripes", "plastic", "striped", [], [.6, .6, .6, 0, 0], True),
    # named only in the mixfunc's string arguments
    Prim("void", "mixfunc", "mix", ["green", "blue", "mixval", "mix.cal"], [], True),
    Prim("void", "alias", "red2", ["red"], [], True),       # pass-through alias (void == red's)
    Prim("stripes", "alias", "red3", ["red"], [], True),    # named alias with its own modifier
    Prim("void", "alias", "unused_alias", ["green"], [], False),
    Prim("bright", "polygon", "lamp", [], [-1, -1, 3, -1, 1, 3, 1, 1, 3, 1, -1, 3], True),
    Prim("red", "sphere", "ball", [], [0, 0, .5, .5], True),
    Prim("red2", "sphere", "ball2", [], [-1.2, .5, .5, .4], True),
    Prim("red3", "sphere", "ball3", [], [1.2, .5, .5, .4], True),
    Prim("mix", "polygon", "floor", [], [-3, -3, 0, 3, -3, 0, 3, 3, 0, -3, 3, 0], True),
    Prim("striped", "ring", "disc", [], [0, 2, .01, 0, 0, 1, 0, .8], True),
    Prim("void", "metal", "unused_b", [], [.5, .5, .5, .9, 0], False),
]
MIX_CAL = "mixval = .3;\nstripe = if(sin(Px*8), 1, .3);\n"
PART = [
    Prim("void", "plastic", "pm", [], [.5, .5, .5, 0, 0], True),
    Prim("pm", "sphere", "ps", [], [0, 0, 0, .3], True),
]
EXTRA = [Prim("green", "cylinder", "post", [], [2, -1, 0, 2, -1, 1.5, .1], True)]
CUBE_OBJ = ("v -.3 -.3 0\nv .3 -.3 0\nv .3 .3 0\nv -.3 .3 0\n"
            "v -.3 -.3 .6\nv .3 -.3 .6\nv .3 .3 .6\nv -.3 .3 .6\n"
            "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n")
# Scene text at its edges: CRLF and tab white space, comments after a primitive, quoted words
# with spaces (as a modifier name too), number spellings, an inherit alias, -0 and 1e-10.
TRICKY = ("# tricky\r\nvoid plastic \"a b\" 0 0 5 1e-1 .5 5. +.25e+1 1E2\r\n"
          "\t\"a b\" sphere s1 0 0 4 0 0 0 1 # trailing comment\n"
          "void brightfunc pat 4 \"quoted word\" 'single q' x.cal -s 0 1 3.5\n#comment\n"
          "  pat alias al \"a b\"\ninherit alias al2 al\nal2 sphere s2 0 0 4 1 1 1 .5\n"
          "void light l 0 0 3 1e10 1e-10 -0\nl sphere s3 0 0 4 2 2 2 .1\n")
TRICKY_TYPES = {"plastic": 1, "sphere": 3, "brightfunc": 1, "alias": 2, "light": 1}
VIEW = ["-vp", 0, -5, 2, "-vd", 0, 1, -.35, "-vh", 50, "-vv", 50]


def scene_text(prims, comment="cross-check scene"):
    out = ["# " + comment]
    for p in prims:
        if p.type == "alias":
            out.append("%s alias %s %s" % (p.mod, p.name, p.sargs[0]))
        else:
            out.append("%s %s %s\n%d %s\n0\n%d %s" % (
                p.mod, p.type, p.name, len(p.sargs), " ".join(p.sargs), len(p.rargs),
                " ".join(repr(float(v)) for v in p.rargs)))
    return "\n".join(out) + "\n"


def type_counts(prims):
    return dict(collections.Counter(p.type for p in prims))


class Workspace:
    """The scene files in a temporary folder, with the octrees oconv makes from them."""

    def __init__(self, rad, folder):
        self.rad, self.dir = rad, folder
        self.write("main.rad", scene_text(MAIN))
        self.write("mix.cal", MIX_CAL)
        self.write("part.rad", scene_text(PART, "instanced part"))
        self.write("extra.rad", scene_text(EXTRA, "added with oconv -i"))
        self.write("empty.rad", "# nothing here\n")
        self.write("tricky.rad", TRICKY)
        self.write("cube.obj", CUBE_OBJ)
        self.write("inline.rad", "!cat main.rad\n!xform -t 0 -1 1.5 part.rad\n")
        self.oconv("part.oct", ["part.rad"])
        self.write("inst.rad", "void instance inst\n5 part.oct -t 0 -1 .3\n0\n0\n")

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)

    def oconv(self, out, args, stdin=None):
        self.rad.run_to_file(["oconv"] + list(args), self.path(out), stdin=stdin, cwd=self.dir)
        return self.path(out)

    def render(self, octree):
        """pvalue -h -H -df of a tiny rpict render: the picture's floats."""
        picture = octree + ".hdr"
        self.rad.run_to_file(["rpict"] + VIEW + ["-x", 16, "-y", 16, "-ab", 0, "-ps", 1,
                                                 octree], picture, cwd=self.dir)
        return self.rad.pvalue_floats(picture)


def body(data):
    """The bytes after the information header."""
    return data[data.index(b"\n\n") + 2:]


def header_lines(data):
    return data[:data.index(b"\n\n")].decode("latin-1").split("\n")
