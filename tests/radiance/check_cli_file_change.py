# SPDX-License-Identifier: Apache-2.0
"""`radiance-io decode` of a picture that changes while it runs: truncated, rewritten in place,
replaced by another file under its name, or removed, between two of its reads. The command must
exit 0 with exactly Radiance's decode of the picture as it was (pvalue -h -H -df), or exit 1
with a message naming the file and a scanline; never die of a signal (a memory map of a file that
shrinks kills its reader with SIGBUS at the next access).

decode reads a batch of scanlines (8 MiB of floats), writes it, then reads the next: with its
output a pipe nobody drains, it stops in the first write. The check reads one byte (so the first
batch has been read), changes the file, then drains the pipe, so the change always falls between
two reads. One and two threads."""
import os
import subprocess

import radiance_tools as rt

WIDTH, HEIGHT = 1024, 1024  # 12 MiB of floats: two batches


def make_picture(rad, work, name, seed, height=HEIGHT):
    import numpy as np
    rng = np.random.default_rng(seed)
    values = (10.0 ** rng.uniform(-2, 2, size=(height, WIDTH, 3))).astype("<f4")
    values[:, ::3] = 1.5  # some runs
    raw = os.path.join(work, name + ".f32")
    values.tofile(raw)
    return rad.run_to_file(["pvalue", "-r", "-h", "-H", "-df", "-y", height, "+x", WIDTH, raw],
                           os.path.join(work, name))


def change(kind, path, work, other):
    if kind == "truncated to half":
        os.truncate(path, os.path.getsize(path) // 2)
    elif kind == "truncated to nothing":
        os.truncate(path, 0)
    elif kind in ("rewritten", "rewritten larger"):
        with open(other, "rb") as src, open(path, "r+b") as dst:
            dst.truncate(0)
            dst.write(src.read())
    elif kind == "replaced":
        tmp = os.path.join(work, "replacement.hdr")
        with open(other, "rb") as src, open(tmp, "wb") as dst:
            dst.write(src.read())
        os.rename(tmp, path)
    elif kind == "removed":
        os.remove(path)


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    rad = rt.Radiance()
    problems = []
    runs = 0
    with rt.workdir() as work:
        original = make_picture(rad, work, "original.hdr", 1)
        other = make_picture(rad, work, "other.hdr", 2)
        larger = make_picture(rad, work, "larger.hdr", 3, 2 * HEIGHT)
        reference = rad.pvalue_floats(original)
        with open(original, "rb") as f:
            original_bytes = f.read()
        path = os.path.join(work, "picture.hdr")
        for kind in ("truncated to half", "truncated to nothing", "rewritten",
                     "rewritten larger", "replaced", "removed"):
            for threads in (1, 2):
                what = "%s, %d threads" % (kind, threads)
                with open(path, "wb") as f:
                    f.write(original_bytes)
                # Dated an hour ago, so the change gets a modification time of its own.
                old = os.path.getmtime(path) - 3600
                os.utime(path, (old, old))
                p = subprocess.Popen([args.radiance_io, "decode", path, "-", "--threads",
                                      str(threads)], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE)
                first = p.stdout.read(1)
                change(kind, path, work, larger if kind == "rewritten larger" else other)
                out = first + p.stdout.read()
                err = p.stderr.read().decode(errors="replace")
                p.wait()
                runs += 1
                if p.returncode < 0:
                    problems.append("%s: killed by signal %d" % (what, -p.returncode))
                elif p.returncode == 0:
                    if out != reference:
                        problems.append("%s: exit 0 but not the old pixels: %s"
                                        % (what, rt.first_difference(out, reference)))
                elif p.returncode == 1:
                    if path not in err or "scanline" not in err:
                        problems.append("%s: message does not name the file and a scanline: %s"
                                        % (what, err.strip()))
                    if kind in ("replaced", "removed"):
                        problems.append("%s: the file it opened is intact, yet: %s"
                                        % (what, err.strip()))
                else:
                    problems.append("%s: exit %d: %s" % (what, p.returncode, err.strip()))
                if kind.startswith("truncated") and p.returncode == 0:
                    problems.append("%s: succeeded although the second batch's bytes are gone"
                                    % what)
    print("cli file change: %d decodes of a picture changed between two reads" % runs)
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
