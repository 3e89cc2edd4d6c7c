# SPDX-License-Identifier: Apache-2.0
"""Damaged pictures: radiance-io and pvalue agree on which are readable. Every RGB/XYZ picture of
the shared corpus is cut at several points and has single bytes of its scanline data or header
changed; where `pvalue -h -H -df` reads the whole result, `radiance-io decode` must give the same
floats; where pvalue reports an error, radiance-io must fail with exit status 1 and a message
naming the file and a byte offset (never a crash). Decoding with three threads must give the
same floats or the same error."""
import os
import random

import radiance_tools as rt
from check_corpus_decode import corpus_pictures


def main():
    args = rt.arguments(__doc__, need_shared=True)
    rt.require_numpy()
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    rng = random.Random(77)
    problems = []
    tried = readable = rejected = 0
    with rt.workdir() as work:
        for path in corpus_pictures(args.shared):
            if io.info(path)["model"] == "spectral":
                continue
            with open(path, "rb") as f:
                original = f.read()
            head, res, data = rt.split_picture(original)
            start = len(head) + len(res)
            variants = []
            for cut in sorted({start, start + 1, start + 3, start + len(data) // 2,
                               len(original) - 1}):
                if start <= cut < len(original):
                    variants.append(("cut at %d" % cut, original[:cut]))
            for _ in range(12):
                k = rng.randrange(start, len(original))
                b = bytearray(original)
                b[k] = rng.choice([0, 1, 2, 0x7f, 0x80, 0xff, b[k] ^ 0x40])
                variants.append(("byte %d = %d" % (k, b[k]), bytes(b)))
            # Header bytes (not the resolution line, which radiance-io parses more strictly
            # than Radiance's atoi-based reader, by design): line breaks, tabs, spaces, '=',
            # '#' and non-ASCII in random places.
            for _ in range(8):
                k = rng.randrange(0, len(head))
                b = bytearray(original)
                b[k] = rng.choice([9, 10, 13, 32, ord("="), ord("#"), ord("F"), 0xff])
                variants.append(("header byte %d = %d" % (k, b[k]), bytes(b)))
            for what, content in variants:
                damaged = os.path.join(work, "damaged" + os.path.splitext(path)[1])
                with open(damaged, "wb") as f:
                    f.write(content)
                theirs = rad.run(["pvalue", "-h", "-H", "-df", damaged], check=False)
                pvalue_ok = rad.last_returncode == 0
                r = io.run(["decode", damaged, "-"], check=False)
                label = "%s (%s)" % (os.path.basename(path), what)
                tried += 1
                # Parallel decoding must reach the same verdict, floats and error.
                r3 = io.run(["decode", damaged, "-", "--threads", "3"], check=False)
                if (r3.returncode, r3.stdout if r3.returncode == 0 else b"") != \
                        (r.returncode, r.stdout if r.returncode == 0 else b""):
                    problems.append("%s: --threads 3 exits %d, one thread %d (or floats differ)"
                                    % (label, r3.returncode, r.returncode))
                elif r.returncode == 1 and r3.stderr != r.stderr:
                    problems.append("%s: --threads 3 reports %r, one thread %r"
                                    % (label, r3.stderr.decode("latin-1").strip(),
                                       r.stderr.decode("latin-1").strip()))
                sanitizer = b"Sanitizer" in r.stderr or b"runtime error" in r.stderr
                if r.returncode not in (0, 1) or sanitizer:
                    problems.append("%s: radiance-io exited %d: %s" % (label, r.returncode,
                                                                     r.stderr.decode("latin-1")[-300:]))
                    continue
                if pvalue_ok:
                    readable += 1
                    if r.returncode != 0:
                        problems.append("%s: pvalue reads it, radiance-io says %s"
                                        % (label, r.stderr.decode("latin-1").strip()))
                    else:
                        diff = rt.first_difference(r.stdout, theirs)
                        if diff:
                            problems.append("%s: both read it, decodes differ: %s" % (label, diff))
                else:
                    rejected += 1
                    message = r.stderr.decode("latin-1")
                    if r.returncode != 1:
                        problems.append("%s: pvalue fails, radiance-io decodes it" % label)
                    elif damaged not in message or "byte" not in message:
                        problems.append("%s: error does not name the file and offset: %s"
                                        % (label, message.strip()))
    print("damaged pictures: %d variants (%d read by pvalue and identical, %d rejected by both)"
          % (tried, readable, rejected))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
