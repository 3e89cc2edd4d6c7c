# SPDX-License-Identifier: Apache-2.0
"""Eight host threads read over 300 pictures through one ImageCache far smaller than they are.

The pictures are made here by Radiance's programs: RGBE from `pvalue -r` (1 pixel to 4K, noise,
gradients, runs, black, a huge dynamic range), XYZE from `ra_xyze` (flat and, with -c, RLE),
renders from `rpict` (RGB and -pXYZ), spectral pictures from `rtrace -cs N`. The reference for
each is Radiance's own decode of the file: `pvalue -h -H -df` (RGBE, XYZE), `rmtxop -ff`
(spectral) over the width of the wavelength range, the spectral radiance plugin/README.md says a
spectral picture reads as (a float32 product with 1 / (l0 - l3), as that rule is applied to float
pixels). The imagecache_load helper reads every picture on each thread, in its own order, in strips and windows of random size, through the plugin, and compares every value with the
reference; the cache (a few tens of MiB, with fewer files open than there are) must keep the
process's memory bounded: its peak RSS may grow by no more than the cache, the helper's buffers
and a fixed allowance, a small fraction of the pictures' decoded size."""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_support import Radiance, fail, require_numpy  # noqa: E402

import oiio_support as support  # noqa: E402

THREADS = 8
CACHE_MB = 32
OPEN_FILES = 40
# Growth of the peak RSS allowed beyond the cache: per thread, the helper's two strip buffers (up
# to 64 x 4096 x 3 floats each, 6 MiB) and what OIIO and malloc keep per thread; and once, OIIO's
# per-file and per-tile bookkeeping and the readers' scanline buffers (a few hundred KiB per open
# file). Measured: 161 MiB with 8 threads, 55 MiB with 1.
ALLOWANCE_MB = 64 + 16 * THREADS

SIZES = [(1, 1), (1, 9), (9, 1), (2, 3), (7, 7), (8, 8), (16, 16), (17, 5), (31, 33), (64, 64),
         (100, 75), (128, 1), (1, 128), (257, 31), (300, 200), (512, 384), (640, 480),
         (800, 600), (1024, 768), (1500, 40)]
CONTENTS = ["noise", "gradient", "runs", "black", "range", "stripes", "steps", "speckle",
            "noise2", "gradient2"]


def raster(np, content, width, height, seed):
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:height, 0:width].astype(np.float32)
    if content.startswith("noise"):
        v = 10.0 ** rng.uniform(-3, 3, size=(height, width, 3))
    elif content.startswith("gradient"):
        v = np.stack([x / max(width, 1), y / max(height, 1), (x + y) / (width + height)], -1)
    elif content == "runs":
        v = np.repeat(rng.uniform(0, 5, size=(height, (width + 15) // 16, 3)), 16, axis=1)
        v = v[:, :width]
    elif content == "black":
        v = np.zeros((height, width, 3))
    elif content == "range":
        v = 10.0 ** rng.uniform(-30, 30, size=(height, width, 3))
    elif content == "stripes":
        v = np.stack([(x % 7 < 3) * 4.0, (y % 5 < 2) * 0.01, np.full_like(x, 0.5)], -1)
    elif content == "steps":
        v = np.stack([np.floor(x / 37) * 0.3, np.floor(y / 11) * 0.2, np.ones_like(x)], -1)
    else:  # speckle: mostly one value, a few bright pixels
        v = np.full((height, width, 3), 0.2)
        mask = rng.uniform(size=(height, width)) < 0.01
        v[mask] = 1000.0
    return np.ascontiguousarray(v, dtype="<f4")


def spectral_range_nm(picture):
    """l0 - l3 of the picture's WAVELENGTH_SPLITS line, or of Radiance's default 780 .. 380. The
    pictures are rtrace's, without EXPOSURE: rmtxop's decode is then the stored value itself."""
    with open(picture, "rb") as f:
        header = f.read(4096).split(b"\n\n", 1)[0].decode("latin-1")
    lines = header.splitlines()
    if any(line.startswith("EXPOSURE=") for line in lines):
        fail("%s: has EXPOSURE, which this reference does not apply" % picture)
    for line in lines:
        if line.startswith("WAVELENGTH_SPLITS="):
            splits = [float(w) for w in line.split("=", 1)[1].split()]
            return abs(splits[0] - splits[3])
    return 780.0 - 380.0


class Maker:
    def __init__(self, rad, np, work):
        self.rad, self.np, self.work = rad, np, work
        self.entries = []  # (picture, reference, width, height, channels)

    def path(self, name):
        return os.path.join(self.work, name)

    def add(self, picture, width, height, channels=3):
        reference = picture + ".ref.f32"
        if channels == 3:
            self.rad.run_to_file(["pvalue", "-h", "-H", "-df", picture], reference)
        else:
            decoded = self.rad.run(["getinfo", "-"], stdin=self.rad.run(["rmtxop", "-ff", picture]))
            np = self.np
            per_nm = np.frombuffer(decoded, dtype="<f4") * np.float32(1 / spectral_range_nm(picture))
            per_nm.astype("<f4").tofile(reference)
        want = width * height * channels * 4
        if os.path.getsize(reference) != want:
            fail("%s: Radiance's decode has %d bytes, not %d" % (picture,
                                                                 os.path.getsize(reference), want))
        self.entries.append((picture, reference, width, height, channels))

    def encoded(self, np, name, values):
        height, width, _ = values.shape
        raw = self.path(name + ".f32")
        values.tofile(raw)
        picture = self.rad.run_to_file(["pvalue", "-r", "-h", "-H", "-df", "-y", height, "+x",
                                        width, raw], self.path(name))
        os.remove(raw)
        self.add(picture, width, height)
        return picture

    def manifest(self):
        path = self.path("manifest.txt")
        with open(path, "w") as f:
            for e in self.entries:
                f.write("%s %s %d %d %d\n" % e)
        return path


def make_pictures(rad, np, work):
    m = Maker(rad, np, work)
    rgbe = []
    seed = 0
    for (w, h) in SIZES:
        for content in CONTENTS:
            seed += 1
            rgbe.append(m.encoded(np, "rgbe_%s_%dx%d.hdr" % (content, w, h),
                                  raster(np, content, w, h, seed)))
    # 4K.
    m.encoded(np, "rgbe_4k_noise.hdr", raster(np, "noise", 3840, 2160, 1001))
    big = m.encoded(np, "rgbe_4k_gradient.hdr", raster(np, "gradient", 4096, 2048, 1002))
    # XYZE: flat (ra_xyze's default) and RLE (-c), from every third RGBE picture and a 4K one.
    for i, source in enumerate(rgbe[::5] + [big]):
        for flag in ([], ["-c"]):
            out = m.path("xyze%s_%d.hdr" % ("_rle" if flag else "", i))
            rad.run_to_file(["ra_xyze"] + flag + [source], out)
            w, h = [e for e in m.entries if e[0] == source][0][2:4]
            m.add(out, w, h)
            if source == big:
                break
    # Renders.
    with open(m.path("scene.rad"), "w") as f:
        f.write(support.SCENE)
    octree = rad.run_to_file(["oconv", "scene.rad"], m.path("scene.oct"), cwd=work)
    for (w, h) in ((1, 1), (40, 30), (160, 120), (640, 480)):
        for extra, tag in (([], "rgb"), (["-pXYZ"], "xyz")):
            out = m.path("render_%s_%dx%d.hdr" % (tag, w, h))
            rad.run_to_file(["rpict"] + support.VIEW + ["-x", w, "-y", h, "-pa", 0, "-ab", 0] +
                            extra + [octree], out, cwd=work)
            m.add(out, w, h)
    # Spectral.
    for n in (4, 6, 9, 24):
        for (w, h) in ((1, 1), (5, 3), (17, 4), (64, 48), (200, 150)):
            out = m.path("spectral%d_%dx%d.hsr" % (n, w, h))
            rays = rad.run(["vwrays", "-ff", "-pa", 0] + support.VIEW + ["-x", w, "-y", h])
            rad.run_to_file(["rtrace", "-ffc", "-co+", "-cs", n, "-x", w, "-y", h, "-ab", 0,
                             octree], out, stdin=rays, cwd=work)
            m.add(out, w, h, n)
    return m


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--plugin-dir", required=True, help="directory of radiance.imageio.so")
    p.add_argument("--loader", required=True, help="the imagecache_load helper")
    args = p.parse_args()
    require_numpy()
    import numpy as np
    rad = Radiance()
    with tempfile.TemporaryDirectory(prefix="radiance-imagecache-") as work:
        m = make_pictures(rad, np, work)
        decoded_mb = sum(e[2] * e[3] * e[4] * 4 for e in m.entries) / 2 ** 20
        counts = {}
        for e in m.entries:
            kind = "spectral" if e[4] != 3 else ("xyze" if "xyz" in os.path.basename(e[0])
                                                 else "rgbe")
            counts[kind] = counts.get(kind, 0) + 1
        print("%d pictures (%s), %.0f MiB decoded; cache %d MiB, %d files open at most"
              % (len(m.entries), ", ".join("%d %s" % (n, k) for k, n in sorted(counts.items())),
                 decoded_mb, CACHE_MB, OPEN_FILES))
        env = dict(os.environ, OIIO_LIBRARY_PATH=args.plugin_dir)
        r = subprocess.run([args.loader, m.manifest(), str(THREADS), str(CACHE_MB),
                            str(OPEN_FILES)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           env=env, timeout=1800)
        out = r.stdout.decode()
        print(out.strip())
        if r.returncode != 0:
            fail("imagecache_load exited %d: %s" % (r.returncode, r.stderr.decode().strip()))
        stats = dict(kv.split("=") for kv in out.split("\n")[0].split())
        if int(stats["values"]) == 0:
            fail("nothing was read")
        if stats["sanitized"] == "1":
            print("sanitizer build: memory not checked (AddressSanitizer keeps freed memory)")
            print("PASS")
            return
        growth = float(stats["peak_rss_mib"]) - float(stats["rss_before_mib"])
        bound = CACHE_MB + ALLOWANCE_MB
        print("peak RSS grew by %.0f MiB (bound %d MiB; the pictures decode to %.0f MiB)"
              % (growth, bound, decoded_mb))
        if growth > bound:
            fail("memory not bounded by the cache: peak RSS grew by %.0f MiB" % growth)
    print("PASS")


if __name__ == "__main__":
    main()
