# SPDX-License-Identifier: Apache-2.0
"""Damaged octrees get a clear error naming the file and the byte offset, from `radiance-io info`
and `radiance-io octree-copy`: the damaged samples in shared/corpus/radiance-tools/edge (whose
Radiance messages the format spec lists, B.8), and truncated and mutated variants of octrees oconv
writes at test time. Radiance's own reader is asked too, so the corpus samples are known to be
ones it refuses."""
import os
import random
import subprocess

from octree_scenes import Workspace, rt

EDGE = {"trunc.oct": "truncated octree", "badmagic.oct": "",  # object size 5: fails later
        "badmagic2.oct": "incompatible octree format", "damaged.oct": "damaged octree",
        "notoct.oct": "not an octree"}
# notoct.oct's header says it is a picture, so `info` reports it as a damaged picture.
PICTURE_TO_INFO = {"notoct.oct"}


def run(cmd, cwd, env=None):
    return subprocess.run([str(a) for a in cmd], cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE)


def main():
    args = rt.arguments(__doc__, need_shared=True)
    cli = os.path.abspath(args.radiance_io)
    rad = rt.Radiance()
    failures = []

    def expect_error(label, path, cwd, contains=""):
        picture = os.path.basename(path) in PICTURE_TO_INFO
        for cmd in (["info", path], ["info", path, "--json"], ["octree-copy", path, "out.oct"]):
            r = run([cli] + cmd, cwd)
            wanted = "" if picture and cmd[0] == "info" else contains
            message = r.stderr.decode(errors="replace")
            if r.returncode != 1 or os.path.basename(path) not in message or \
                    "byte " not in message or wanted not in message:
                failures.append("%s: %s gave exit %d, %r" % (label, cmd[0], r.returncode,
                                                             message.strip()))
                print("FAIL: " + failures[-1])

    edge = os.path.join(args.shared, "corpus", "radiance-tools", "edge")
    for name, contains in EDGE.items():
        path = os.path.join(edge, name)
        if not os.path.exists(path):
            rt.missing("corpus file %s not found" % path)
        with rt.workdir() as folder:
            if run([os.path.join(rad.bin, "oconv"), "-i", path], folder, rad.env).returncode == 0:
                failures.append("%s: Radiance's oconv -i accepts it" % name)
            expect_error(name, path, folder, contains)

    with rt.workdir() as folder:
        ws = Workspace(rad, folder)
        random_bytes = random.Random(20261214)
        for octree in [ws.oconv("frozen.oct", ["-f", "-n", 1, "-r", 64, "main.rad"]),
                       ws.oconv("normal.oct", ["-n", 1, "-r", 64, "main.rad"])]:
            with open(octree, "rb") as f:
                data = f.read()
            base = os.path.basename(octree)
            start = data.index(b"\n\n") + 2
            # every truncation from the magic on, except a frozen octree missing only its final
            # terminator, which Radiance reads as complete
            last = len(data) - 1 if base.startswith("frozen") else len(data)
            step = max(1, (last - start) // 60)
            for length in list(range(start, last, step)) + [last - 1]:
                cut = ws.path("cut_" + base)
                with open(cut, "wb") as f:
                    f.write(data[:length])
                expect_error("%s cut at %d" % (base, length), cut, folder)
            # mutations: any outcome but a crash; failures must say where
            for trial in range(300):
                mutated = bytearray(data)
                for _ in range(random_bytes.randint(1, 4)):
                    mutated[random_bytes.randrange(start, len(data))] = random_bytes.randrange(256)
                path = ws.path("mut_" + base)
                with open(path, "wb") as f:
                    f.write(mutated)
                r = run([cli, "info", path, "--json"], folder)
                message = r.stderr.decode(errors="replace")
                if r.returncode not in (0, 1) or (r.returncode == 1 and "byte " not in message):
                    failures.append("%s mutation %d: exit %d, %r" % (base, trial, r.returncode,
                                                                      message.strip()))
                    print("FAIL: " + failures[-1])
    if failures:
        rt.fail("%d damaged-octree checks failed" % len(failures))
    print("ok: damaged, truncated and mutated octrees give located errors")


if __name__ == "__main__":
    main()
