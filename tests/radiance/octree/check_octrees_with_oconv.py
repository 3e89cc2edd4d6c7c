# SPDX-License-Identifier: Apache-2.0
"""Octrees oconv makes at test time (normal, -f, from stdin, -i, -n/-r/-b variations, empty scenes,
an inline command, instances, a mesh) read correctly: the cube as `getinfo -d` prints it, the
object count and (frozen) the counts by type as the scene text has them. Our copies - plain,
frozen and pruned - are byte-identical to oconv's where oconv makes the same thing, `oconv -i`
accepts them, and `rpict` renders them to exactly the floats of oconv's own octree."""
import json
import os
import subprocess

from octree_scenes import (EXTRA, MAIN, PART, TRICKY_TYPES, Workspace, body, header_lines, rt,
                           type_counts)


class Checker:
    def __init__(self, args, rad, ws):
        self.cli, self.rad, self.ws = os.path.abspath(args.radiance_io), rad, ws
        self.failures = []

    def check(self, ok, what):
        if not ok:
            self.failures.append(what)
            print("FAIL: " + what)

    def io(self, args, check=True):
        r = subprocess.run([self.cli] + [str(a) for a in args], cwd=self.ws.dir, env=self.rad.env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if check and r.returncode != 0:
            rt.fail("radiance-io %s: %s" % (" ".join(map(str, args)), r.stderr.decode().strip()))
        return r

    def info(self, octree):
        return json.loads(self.io(["info", octree, "--json"]).stdout)

    def check_reading(self, name, octree, objects, frozen, files, types=None):
        info = self.info(octree)
        printed = self.rad.run(["getinfo", "-d", octree]).decode().split(":", 1)[1].split()
        self.check(info["cube_text"] == printed, "%s: cube %s, getinfo -d %s" %
                   (name, info["cube_text"], printed))
        self.check(info["cube"] == [float(v) for v in printed], "%s: cube values" % name)
        self.check(info["objects"] == objects, "%s: %d objects, the scene has %d" %
                   (name, info["objects"], objects))
        self.check(info["frozen"] == frozen, "%s: frozen %s" % (name, info["frozen"]))
        self.check(info["files"] == files, "%s: files %s" % (name, info["files"]))
        self.check(info["nodes"] == 1 + 8 * info["tree_nodes"], "%s: node counts" % name)
        self.check(info["nodes"] == info["tree_nodes"] + info["leaves"] + info["empty"],
                   "%s: nodes = interior + leaves + empty" % name)
        self.check(sum(int(k) * v for k, v in info["set_sizes"].items()) == info["set_members"],
                   "%s: set-size histogram" % name)
        if types is not None:
            self.check(info["types"] == types, "%s: types %s, expected %s" %
                       (name, info["types"], types))
        return info

    def copy(self, source, out, *options):
        self.io(["octree-copy", source, out] + list(options))
        return self.ws.path(out)

    def accepted_by_oconv(self, name, octree):
        r = subprocess.run([os.path.join(self.rad.bin, "oconv"), "-i", octree], cwd=self.ws.dir,
                           env=self.rad.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.check(r.returncode == 0 and len(r.stdout) > 0, "%s: oconv -i refused it: %s" %
                   (name, r.stderr.decode().strip()))

    def same_render(self, name, ours, reference):
        self.check(self.ws.render(ours) == self.ws.render(reference),
                   "%s: rpict renders differ from oconv's octree" % name)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def main():
    args = rt.arguments(__doc__)
    rad = rt.Radiance()
    with rt.workdir() as folder:
        ws = Workspace(rad, folder)
        c = Checker(args, rad, ws)
        main_types = type_counts(MAIN)
        n_main = len(MAIN)

        # ---- reading what oconv wrote ----
        normal = ws.oconv("normal.oct", ["main.rad"])
        frozen = ws.oconv("frozen.oct", ["-f", "main.rad"])
        stdin = ws.oconv("stdin.oct", ["-"], stdin=read(ws.path("main.rad")))
        incremental = ws.oconv("incr.oct", ["-i", "normal.oct", "extra.rad"])
        c.check_reading("normal", normal, n_main, False, ["main.rad"])
        c.check_reading("frozen", frozen, n_main, True, [], main_types)
        c.check_reading("stdin", stdin, n_main, True, [], main_types)
        c.check_reading("incremental", incremental, n_main + len(EXTRA), False,
                        ["main.rad", "extra.rad"])
        c.check(header_lines(read(incremental))[1:] ==
                ["oconv main.rad", "oconv -i normal.oct extra.rad", "FORMAT=Radiance_octree"],
                "incremental: header history")
        variations = {"n1r64": ["-n", 1, "-r", 64], "n3r1024": ["-n", 3, "-r", 1024],
                      "bounds": ["-b", -4, -4, -4, 8], "n2": ["-n", 2]}
        for tag, options in variations.items():
            v = ws.oconv(tag + ".oct", options + ["main.rad"])
            vf = ws.oconv(tag + "_f.oct", ["-f"] + options + ["main.rad"])
            c.check_reading(tag, v, n_main, False, ["main.rad"])
            c.check_reading(tag + " -f", vf, n_main, True, [], main_types)
            # freezing our way gives oconv -f's bytes
            ours = c.copy(v, tag + "_ours_f.oct", "--frozen")
            c.check(body(read(ours)) == body(read(vf)), "%s: --frozen differs from oconv -f" % tag)
        deep = c.info(ws.path("n1r64.oct"))
        c.check(deep["depth"] >= 2 and deep["tree_nodes"] > 1, "n1r64: expected a deeper tree")

        empty_stdin = ws.oconv("empty_stdin.oct", ["-"], stdin=b"")
        empty_file = ws.oconv("empty_file.oct", ["empty.rad"])
        c.check_reading("empty (stdin)", empty_stdin, 0, True, [], {})
        c.check_reading("empty (file)", empty_file, 0, False, ["empty.rad"])

        inline = ws.oconv("inline.oct", ["inline.rad"])
        inline_f = ws.oconv("inline_f.oct", ["-f", "inline.rad"])
        c.check_reading("inline command", inline, n_main + len(PART), False, ["inline.rad"])
        c.check_reading("inline command -f", inline_f, n_main + len(PART), True, [],
                        type_counts(MAIN + PART))
        ours = c.copy(inline, "inline_ours_f.oct", "--frozen")
        c.check(body(read(ours)) == body(read(inline_f)), "inline: --frozen differs from oconv -f")

        tricky = ws.oconv("tricky.oct", ["tricky.rad"])
        tricky_f = ws.oconv("tricky_f.oct", ["-f", "tricky.rad"])
        n_tricky = sum(TRICKY_TYPES.values())
        c.check_reading("tricky text", tricky, n_tricky, False, ["tricky.rad"])
        c.check_reading("tricky text -f", tricky_f, n_tricky, True, [], TRICKY_TYPES)
        ours = c.copy(tricky, "tricky_ours_f.oct", "--frozen")
        c.check(body(read(ours)) == body(read(tricky_f)), "tricky: --frozen differs from oconv -f")

        instance = ws.oconv("inst.oct", ["main.rad", "inst.rad"])
        instance_f = ws.oconv("inst_f.oct", ["-f", "main.rad", "inst.rad"])
        inst_types = dict(main_types, instance=1)
        c.check_reading("instance", instance, n_main + 1, False, ["main.rad", "inst.rad"])
        c.check_reading("instance -f", instance_f, n_main + 1, True, [], inst_types)
        scenes = [("normal", normal, frozen), ("instance", instance, instance_f),
                  ("inline", inline, inline_f)]

        if rt.optional_reference(os.path.join(rad.bin, "obj2mesh"), "Radiance's obj2mesh"):
            rad.run(["obj2mesh", "cube.obj", "cube.rtm"], cwd=folder)
            ws.write("mesh.rad", "red mesh box\n5 cube.rtm -t 1 -1 0\n0\n0\n")
            mesh = ws.oconv("mesh.oct", ["main.rad", "mesh.rad"])
            mesh_f = ws.oconv("mesh_f.oct", ["-f", "main.rad", "mesh.rad"])
            c.check_reading("mesh", mesh, n_main + 1, False, ["main.rad", "mesh.rad"])
            c.check_reading("mesh -f", mesh_f, n_main + 1, True, [], dict(main_types, mesh=1))
            scenes.append(("mesh", mesh, mesh_f))

        # ---- plain copies are byte-identical, with our command line added to the header ----
        for name, source in [("normal", normal), ("frozen", frozen), ("stdin", stdin),
                             ("incremental", incremental), ("n1r64", ws.path("n1r64.oct")),
                             ("empty (file)", empty_file)]:
            out = c.copy(source, "copy.oct")
            c.check(body(read(out)) == body(read(source)), "%s: copy differs" % name)
            c.check(header_lines(read(out))[:-1] == header_lines(read(source))[:-1] +
                    ["radiance-io octree-copy %s copy.oct" % source],
                    "%s: copy's header" % name)
            c.accepted_by_oconv(name + " copy", out)
        # oconv -i of a frozen octree writes it frozen, scene data included, even when empty
        out = c.copy(empty_stdin, "copy.oct")
        c.check(body(read(out)) == body(rad.run(["oconv", "-i", empty_stdin], cwd=folder)),
                "empty (stdin): copy differs from oconv -i")

        # ---- frozen and pruned copies render like oconv's octrees ----
        for name, source, reference_f in scenes:
            copy = c.copy(source, name + "_copy.oct")
            frozen_copy = c.copy(source, name + "_frozen.oct", "--frozen")
            pruned = c.copy(source, name + "_pruned.oct", "--frozen", "--prune")
            c.check(body(read(frozen_copy)) == body(read(reference_f)),
                    "%s: --frozen differs from oconv -f" % name)
            expected_removed = sum(1 for p in MAIN if not p.used)
            info = c.info(pruned)
            c.check(info["objects"] == c.info(reference_f)["objects"] - expected_removed,
                    "%s: pruned to %d objects" % (name, info["objects"]))
            pruned_again = c.copy(frozen_copy, name + "_pruned2.oct", "--prune")
            c.check(body(read(pruned_again)) == body(read(pruned)),
                    "%s: pruning a frozen copy differs from pruning while freezing" % name)
            for tag, octree in [("copy", copy), ("frozen copy", frozen_copy),
                                ("pruned copy", pruned)]:
                c.accepted_by_oconv("%s %s" % (name, tag), octree)
                c.same_render("%s %s" % (name, tag), octree, source)

        if c.failures:
            rt.fail("%d octree checks failed" % len(c.failures))
        print("ok: octrees read, copied, frozen and pruned like oconv's")


if __name__ == "__main__":
    main()
