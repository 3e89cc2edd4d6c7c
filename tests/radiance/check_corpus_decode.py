# SPDX-License-Identifier: Apache-2.0
"""Every picture of the shared corpus (real files and the radiance-tools samples, edge/ included)
decodes bit for bit like Radiance: RGB/XYZ against `pvalue -h -H -df` (with one thread and with
three), spectral pictures against `rmtxop -ff` (which keeps all N samples; pvalue would average
them into RGB) and against the spec's formula applied to the flat bytes. The header and
resolution radiance-io reports are checked against `getinfo` and `getinfo -d`; the accumulated
view against the VIEW= line `rpict -vf` writes after reading the picture's header; the cumulative
EXPOSURE and COLORCORR against `pvalue -o`, which divides them out."""
import os

import radiance_tools as rt

PICTURE_EXTENSIONS = (".hdr", ".pic", ".hsr")


def corpus_pictures(shared):
    found = []
    for sub in ("corpus/real", "corpus/radiance-tools", "corpus/radiance-tools/edge"):
        d = os.path.join(shared, sub)
        if rt.optional_reference(d, "corpus folder"):
            found += sorted(os.path.join(d, f) for f in os.listdir(d)
                            if f.endswith(PICTURE_EXTENSIONS))
    return found


def check_header(rad, info, path, problems):
    printed = rad.run(["getinfo", path]).decode("latin-1").split("\n")
    # getinfo prints "path:" then every header line with a tab in front, then an empty line.
    lines = [l[1:] for l in printed[1:] if l.startswith("\t")]
    lines = [l.rstrip("\r") for l in lines if l.strip("\r")]
    expected = [l for l in lines if not l.startswith("#?") and not l.startswith("FORMAT=")]
    ours = [l.rstrip("\r") for l in info["lines"]]
    if ours != expected:
        problems.append("%s: header lines differ from getinfo:\n  ours   %r\n  getinfo %r"
                        % (path, ours, expected))
    res = rad.run(["getinfo", "-d", path]).decode("latin-1").split(": ", 1)[1].rstrip("\n")
    if info["resolution"].rstrip("\r").strip() != res.rstrip("\r").strip():
        problems.append("%s: resolution %r, getinfo -d says %r" % (path, info["resolution"], res))


def check_originals(rad, io, info, path, problems):
    """pvalue -o divides by the product of EXPOSURE lines and of COLORCORR lines."""
    import numpy as np
    ours = np.frombuffer(io.decode(path), "<f4").reshape(-1, 3).astype(np.float64)
    theirs = np.frombuffer(rad.run(["pvalue", "-o", "-h", "-H", "-df", path]), "<f4").reshape(-1, 3)
    want = ours / info["exposure"] / np.array(info["colorcorr"])
    err = np.abs(theirs - want) / np.maximum(np.abs(want), 1e-30)
    if err.max() > 1e-6:
        problems.append("%s: exposure %r colorcorr %r disagree with pvalue -o (relative error %g)"
                        % (path, info["exposure"], info["colorcorr"], err.max()))


def check_spectral(rad, io, info, path, problems):
    ours = io.decode(path)
    # rmtxop -ff writes the N samples of every pixel as float32 after a header.
    for what, diff in rt.spectral_decode_differences(rad, path, ours, info["channels"]):
        problems.append("%s: decode differs from %s: %s" % (path, what, diff))
    return len(ours) // 4


def main():
    args = rt.arguments(__doc__, need_shared=True)
    rt.require_numpy()
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    pictures = corpus_pictures(args.shared)
    if not pictures:
        rt.missing("no pictures in the shared corpus")
    problems = []
    counts = {"rgb": 0, "xyz": 0, "spectral": 0}
    samples = views = originals = 0
    with rt.workdir() as work:
        for path in pictures:
            info = io.info(path)
            counts[info["model"]] += 1
            check_header(rad, info, path, problems)
            theirs_view = rt.view_by_rpict(rad, work, path)
            if info["view"] != theirs_view:
                problems.append("%s: view %r, rpict -vf accumulates %r"
                                % (path, info["view"], theirs_view))
            views += theirs_view is not None
            scaled = info["exposure"] != 1 or info["colorcorr"] != [1, 1, 1]
            if info["model"] != "spectral" and scaled:
                check_originals(rad, io, info, path, problems)
                originals += 1
            if info["model"] == "spectral":
                samples += check_spectral(rad, io, info, path, problems)
                continue
            ours = io.decode(path)
            theirs = rad.pvalue_floats(path)
            diff = rt.first_difference(ours, theirs)
            if diff:
                problems.append("%s: decode differs from pvalue -h -H -df: %s" % (path, diff))
            diff = rt.first_difference(io.decode(path, ["--threads", "3"]), theirs)
            if diff:
                problems.append("%s: decode --threads 3 differs from pvalue: %s" % (path, diff))
            expected = info["scanline_length"] * info["scanline_count"] * 3 * 4
            if len(ours) != expected:
                problems.append("%s: %d bytes decoded, %d expected" % (path, len(ours), expected))
            samples += len(ours) // 4
    print("corpus decode: %d pictures (%d RGB, %d XYZ, %d spectral), %d float samples compared; "
          "views agree with rpict -vf on all (%d with a view); EXPOSURE/COLORCORR agree with "
          "pvalue -o on %d" % (len(pictures), counts["rgb"], counts["xyz"], counts["spectral"],
                              samples, views, originals))
    if problems:
        rt.fail("\n".join(problems))
    print("PASS")


if __name__ == "__main__":
    main()
