# SPDX-License-Identifier: Apache-2.0
"""Pictures rendered at test time by Radiance decode bit for bit like `pvalue -h -H -df`.

rpict renders small scenes at widths below, at and above the RLE limits (1, 8, 16, 17, 100,
32767, 32768, 33000); the eight orientations come from pflip/protate (and their -c variants);
XYZE from `rpict -pXYZ` and `ra_xyze` (flat, and RLE with -c); flat/RLE RGBE from `ra_rgbe`;
pfilt/pcomb outputs carry cumulative header variables (checked against `pvalue -o`); spectral
pictures come from `vwrays | rtrace -cs N` and are compared against `rmtxop -ff` and the spec's
formula; of two concatenated frames the first is read, as pvalue does. For the orientation
variants the true image, rebuilt with the spec's pix2loc from the stored raster and the reported
flags, must equal the original's. Every picture from Radiance's scanline writer (rpict, pflip,
protate, pfilt, pcomb, ra_rgbe -r, ra_xyze -c: RLE for widths 17..32767, flat otherwise) is also
re-encoded from its decoded floats by `radiance-io encode` with the same orientation: the
scanline bytes must equal Radiance's."""
import os

import radiance_tools as rt
from check_corpus_decode import check_originals

SCENES = {
    "spheres": """
void plastic red 0 0 5 .7 .1 .1 0 0
void metal gold 0 0 5 .8 .6 .2 .9 .05
void glow softglow 0 0 4 2 3 9 0
void light lamp 0 0 3 300 280 250
void plastic floor 0 0 5 .4 .4 .4 0 0
red sphere ball 0 0 4 0 0 0 1
gold sphere ball2 0 0 4 1.5 1 .2 .6
softglow sphere orb 0 0 4 -1.6 .5 .4 .4
lamp sphere sun 0 0 4 2 -2 5 .5
floor polygon ground 0 0 12 -9 -9 -1  9 -9 -1  9 9 -1  -9 9 -1
""",
    "emitters": """
void light bright 0 0 3 100 50 10
void light dim 0 0 3 .001 .002 .0005
void light hot 0 0 3 1e30 1e29 1e28
bright sphere a 0 0 4 0 0 0 1
dim sphere b 0 0 4 2 0 0 .8
hot sphere c 0 0 4 -2 0 0 .8
""",
}
VIEW = ["-vp", 0, -6, 1, "-vd", 0, 1, -0.1, "-vh", 60, "-vv", 45]
SIZES = [(1, 1), (8, 6), (16, 12), (17, 5), (100, 75), (32767, 2), (32768, 1), (33000, 2)]


def pix2loc_true_image(stored, flags, xres, yres):
    """The top-down true image (yres x xres x 3) from the stored raster, per spec A.3."""
    import numpy as np
    ymajor = flags & 4
    scanlen, nscans = (xres, yres) if ymajor else (yres, xres)
    s_idx, p_idx = np.meshgrid(np.arange(nscans), np.arange(scanlen), indexing="ij")
    xp, yp = (p_idx, s_idx) if ymajor else (s_idx, p_idx)
    x = xres - 1 - xp if flags & 1 else xp
    y = yres - 1 - yp if flags & 2 else yp
    image = np.zeros((yres, xres, 3), dtype=np.float32)
    image[yres - 1 - y, x] = stored.reshape(nscans, scanlen, 3)
    return image


class Checker:
    def __init__(self, rad, io, work):
        self.rad, self.io, self.work = rad, io, work
        self.problems = []
        self.pictures = 0
        self.samples = 0
        self.flags_seen = set()
        self.models = {"rgb": 0, "xyz": 0, "spectral": 0}
        self.reencoded = 0
        self.originals = 0

    def reencode_matches(self, path, info, floats, what):
        """Radiance's RLE writer and ours give the same bytes for the same pixels."""
        raw = self.path("reencode.f")
        out = self.path("reencode.hdr")
        with open(raw, "wb") as f:
            f.write(floats)
        res = info["resolution"].split()
        opts = ["--resolution", "%s %s" % (res[0], res[2])]
        if info["model"] == "xyz":
            opts.append("--xyze")
        self.io.encode(raw, info["width"], info["height"], out, opts)
        with open(out, "rb") as f:
            mine = rt.split_picture(f.read())[2]
        with open(path, "rb") as f:
            theirs = rt.split_picture(f.read())[2]
        if mine != theirs:
            self.problems.append("%s (%s): re-encoded scanline bytes differ from Radiance's"
                                 % (path, what))
        self.reencoded += 1

    def compare_with_pvalue(self, path, what, rle_by_radiance=True):
        info = self.io.info(path)
        ours = self.io.decode(path)
        if rle_by_radiance:
            self.reencode_matches(path, info, ours, what)
        diff = rt.first_difference(ours, self.rad.pvalue_floats(path))
        if diff:
            self.problems.append("%s (%s): decode differs from pvalue: %s" % (path, what, diff))
        self.pictures += 1
        self.samples += len(ours) // 4
        self.models[info["model"]] += 1
        self.flags_seen.add(info["flags"])
        return info, ours

    def compare_spectral(self, path, what):
        info = self.io.info(path)
        if info["model"] != "spectral":
            self.problems.append("%s (%s): model %s, not spectral" % (path, what, info["model"]))
            return
        ours = self.io.decode(path)
        for reference, diff in rt.spectral_decode_differences(self.rad, path, ours,
                                                               info["channels"]):
            self.problems.append("%s (%s): decode differs from %s: %s"
                                 % (path, what, reference, diff))
        self.pictures += 1
        self.samples += len(ours) // 4
        self.models["spectral"] += 1

    def path(self, name):
        return os.path.join(self.work, name)


def main():
    args = rt.arguments(__doc__)
    rt.require_numpy()
    import numpy as np
    rad = rt.Radiance()
    io = rt.RadianceIo(args.radiance_io)
    with rt.workdir() as work:
        c = Checker(rad, io, work)
        for scene, text in SCENES.items():
            with open(c.path(scene + ".rad"), "w") as f:
                f.write(text)
            rad.run_to_file(["oconv", scene + ".rad"], c.path(scene + ".oct"), cwd=work)
        # Plain renders at every size, RGB and XYZ.
        for scene in SCENES:
            for (w, h) in SIZES:
                for extra, tag in (([], "rgb"), (["-pXYZ"], "xyz")):
                    out = c.path("%s_%dx%d_%s.hdr" % (scene, w, h, tag))
                    rad.run_to_file(["rpict"] + VIEW + ["-x", w, "-y", h, "-pa", 0, "-ab", 0]
                                    + extra + [scene + ".oct"], out, cwd=work)
                    info, _ = c.compare_with_pvalue(out, "rpict %s" % tag)
                    if (info["width"], info["height"]) != (w, h):
                        c.problems.append("%s: size %dx%d" % (out, info["width"], info["height"]))
        # Orientations, re-encodings and XYZE conversions of two renders.
        expected_flags = {"pflip -h": 7, "pflip -v": 4, "pflip -h -v": 5, "protate": 0,
                          "protate -r": 3, "protate+pflip -h": 2, "protate+pflip -v": 1}
        for base_name in ("spheres_17x5_rgb.hdr", "spheres_100x75_rgb.hdr",
                          "emitters_16x12_rgb.hdr"):
            base = c.path(base_name)
            base_info = io.info(base)
            true_base = pix2loc_true_image(np.frombuffer(io.decode(base), "<f4"), base_info["flags"],
                                           base_info["width"], base_info["height"])
            rotated = c.path("rot_" + base_name)
            rad.run_to_file(["protate", base], rotated)
            variants = {
                "pflip -h": ["pflip", "-h", base], "pflip -v": ["pflip", "-v", base],
                "pflip -h -v": ["pflip", "-h", "-v", base], "protate": ["protate", base],
                "protate -r": ["protate", "-r", base],
                "protate+pflip -h": ["pflip", "-h", rotated],
                "protate+pflip -v": ["pflip", "-v", rotated],
                "pflip -c -h": ["pflip", "-c", "-h", base], "pflip -c -v": ["pflip", "-c", "-v", base],
                "protate -c": ["protate", "-c", base], "protate -c -r": ["protate", "-c", "-r", base],
                "ra_rgbe (flat)": ["ra_rgbe", base], "ra_rgbe -r": ["ra_rgbe", "-r", base],
                "ra_xyze (flat)": ["ra_xyze", base], "ra_xyze -c": ["ra_xyze", "-c", base],
            }
            for i, (what, cmd) in enumerate(variants.items()):
                out = c.path("v%d_%s" % (i, base_name))
                rad.run_to_file(cmd, out)
                info, stored = c.compare_with_pvalue(out, what, "(flat)" not in what)
                if what in expected_flags:
                    if info["flags"] != expected_flags[what]:
                        c.problems.append("%s: flags %d, expected %d" % (what, info["flags"],
                                                                          expected_flags[what]))
                    true = pix2loc_true_image(np.frombuffer(stored, "<f4"), info["flags"],
                                              info["width"], info["height"])
                    if not np.array_equal(true.view("<u4"), true_base.view("<u4")):
                        c.problems.append("%s of %s: true image differs from the original"
                                          % (what, base_name))
        # Header variables from Radiance's filters: pfilt twice (EXPOSURE and COLORCORR multiply,
        # the input FORMAT left mid-header), pcomb (tab-indented file history); pvalue -o must
        # agree with the cumulative values radiance-io reports.
        for base_name in ("spheres_100x75_rgb.hdr", "spheres_100x75_xyz.hdr"):
            base = c.path(base_name)
            once = rad.run_to_file(["pfilt", "-1", "-e", 2, base], c.path("pf1_" + base_name))
            twice = rad.run_to_file(["pfilt", "-1", "-er", 2, "-eb", 0.5, "-e", 0.7, once],
                                    c.path("pf2_" + base_name))
            combined = rad.run_to_file(["pcomb", "-s", 0.5, twice], c.path("pc_" + base_name))
            for out, what in ((once, "pfilt"), (twice, "pfilt twice"), (combined, "pcomb")):
                info, _ = c.compare_with_pvalue(out, what)
                check_originals(rad, io, info, out, c.problems)
                c.originals += 1
        # Two frames in one file: like pvalue, decode reads the first.
        frames = c.path("frames.hdr")
        with open(frames, "wb") as f:
            for name in ("spheres_17x5_rgb.hdr", "emitters_100x75_rgb.hdr"):
                with open(c.path(name), "rb") as part:
                    f.write(part.read())
        c.compare_with_pvalue(frames, "two concatenated frames", rle_by_radiance=False)
        if c.flags_seen != set(range(8)):
            c.problems.append("orientations covered: %s, not all 8" % sorted(c.flags_seen))
        # Spectral renders.
        for n in (4, 6, 9, 24):
            for (w, h) in ((5, 3), (17, 4), (40, 2)):
                out = c.path("spectral%d_%dx%d.hsr" % (n, w, h))
                rays = rad.run(["vwrays", "-ff", "-pa", 0] + VIEW + ["-x", w, "-y", h])
                rad.run_to_file(["rtrace", "-ffc", "-co+", "-cs", n, "-x", w, "-y", h, "-ab", 0,
                                 "emitters.oct"], out, stdin=rays, cwd=work)
                c.compare_spectral(out, "rtrace -cs %d" % n)
        print("rendered decode: %d pictures (%d RGB, %d XYZ, %d spectral), %d float samples, "
              "orientations %s; %d pictures from Radiance's scanline writer re-encoded to "
              "identical bytes; EXPOSURE/COLORCORR of %d pfilt/pcomb outputs agree with pvalue -o"
              % (c.pictures, c.models["rgb"], c.models["xyz"], c.models["spectral"], c.samples,
                 sorted(c.flags_seen), c.reencoded, c.originals))
        if c.problems:
            rt.fail("\n".join(c.problems))
    print("PASS")


if __name__ == "__main__":
    main()
