# SPDX-License-Identifier: Apache-2.0
"""The benchmark's input pictures, made at run time in the work directory (never committed).

Every input is an RGBE picture plus, where one exists, its *exact values*: the float32 RGB raster
that was encoded to make it. Errors are measured against those. The pictures made here are encoded
by Radiance's own encoder (`pvalue -r -df`), so each file is exactly what Radiance writes for its
exact values:

- render:    rpict renders of tests/bench/scene, decoded with Radiance's +0.5 decode and scaled by
             pi/4, which moves every value off the RGBE grid (a render's own output is on the grid,
             where a decoder without the offset would look exact for no good reason).
- noise:     independent log-uniform channels over 1e-2..1e2: no runs, so RLE cannot compress it.
- composite: two 4K renders side by side (8K x 4K).
- photo:     the OpenEXR photos, negative and non-finite values set to 0.
- real:      files from shared/corpus/real as they are. Their true values are unknown; the
             reference is Radiance's decode of the file (pvalue), so errors there are differences
             from Radiance, not from the truth.
"""

import hashlib
import json
import math
import os
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

SCENE_DIR = Path(__file__).resolve().parent / "scene"
VIEWS = {"a": "-vp 0 -4 1.3 -vd 0 1 -0.15 -vh 60 -vv 60",
         "b": "-vp 3.6 -2.8 2.2 -vd -1 0.75 -0.5 -vh 55 -vv 55"}
RENDER_OPTIONS = "-ab 0 -av .05 .05 .05"
OFF_GRID_SCALE = math.pi / 4


def scene_fingerprint():
    """What a render depends on, so a changed scene or option remakes the renders."""
    text = (SCENE_DIR / "scene.rad").read_text() + (SCENE_DIR / "textures.cal").read_text()
    return hashlib.sha256((text + RENDER_OPTIONS + str(OFF_GRID_SCALE)).encode()).hexdigest()


@dataclass
class Input:
    name: str
    kind: str
    picture: Path          # the RGBE file every decoder reads
    width: int             # scanline length
    height: int            # scanline count
    exact: Path            # float32 RGB raster the errors are measured against
    exact_is_radiance_decode: bool  # True for real files: reference = Radiance's decode
    description: str
    openexr_references: bool = False  # also time OpenEXR half/float on this input
    openexr_files: dict = field(default_factory=dict)  # variant -> path, filled by the driver

    @property
    def file_bytes(self):
        return self.picture.stat().st_size


class Radiance:
    """Radiance's programs from the pyradiance package of this Python."""

    def __init__(self):
        import pyradiance  # noqa: F401  (ImportError means: skip the benchmark)
        root = Path(pyradiance.__file__).resolve().parent
        self.bin = root / "bin"
        self.env = dict(os.environ, RAYPATH=f".{os.pathsep}{root / 'lib'}")

    def tool(self, name):
        return str(self.bin / name)

    def run(self, args, stdout, cwd=None):
        with open(stdout, "wb") as out:
            subprocess.run([self.tool(args[0])] + [str(a) for a in args[1:]], stdout=out,
                           cwd=cwd, env=self.env, check=True)

    def version(self):
        r = subprocess.run([self.tool("rpict"), "-version"], capture_output=True, text=True)
        return r.stdout.strip()


class InputMaker:
    def __init__(self, radiance, bench_exe, work):
        self.rad = radiance
        self.bench = bench_exe
        self.dir = (Path(work) / "inputs").resolve()
        self.dir.mkdir(parents=True, exist_ok=True)

    # ---- caching: an input is remade only when its recipe changes ----

    def _cached(self, name, recipe, paths):
        stamp = self.dir / f"{name}.recipe.json"
        if all(p.exists() for p in paths) and stamp.exists():
            return json.loads(stamp.read_text()) == recipe
        return False

    def _stamp(self, name, recipe):
        (self.dir / f"{name}.recipe.json").write_text(json.dumps(recipe))

    def _encode_exact(self, raster, picture):
        """Write raster (H x W x 3 float32) as the exact values and encode it with pvalue -r."""
        height, width, _ = raster.shape
        exact = picture.with_suffix(".exact.f32")
        np.ascontiguousarray(raster, dtype="<f4").tofile(exact)
        self.rad.run(["pvalue", "-r", "-h", "-H", "-df", "-y", height, "+x", width, exact], picture)
        return exact

    def _radiance_decode(self, picture, width, height):
        raw = picture.with_suffix(".radiance.f32")
        self.rad.run(["pvalue", "-h", "-H", "-df", picture], raw)
        return np.fromfile(raw, dtype="<f4").reshape(height, width, 3), raw

    # ---- the kinds ----

    def _render_raster(self, view, size):
        """An rpict render at size x size, off the RGBE grid; cached (and shared) as a raster."""
        name = f"view_{view}_{size}"
        raw = self.dir / f"{name}.raster.f32"
        recipe = {"view": VIEWS[view], "size": size, "scene": scene_fingerprint()}
        if not self._cached(f"{name}.raster", recipe, [raw]):
            octree = self.dir / "scene.oct"
            shutil.copy(SCENE_DIR / "textures.cal", self.dir / "textures.cal")
            self.rad.run(["oconv", SCENE_DIR / "scene.rad"], octree, cwd=self.dir)
            rendered = self.dir / f"{name}.rpict.hdr"
            self.rad.run(["rpict"] + VIEWS[view].split() + ["-x", size, "-y", size] +
                         RENDER_OPTIONS.split() + [octree], rendered, cwd=self.dir)
            values, decoded = self._radiance_decode(rendered, size, size)
            (values * np.float32(OFF_GRID_SCALE)).astype("<f4").tofile(raw)
            decoded.unlink()
            rendered.unlink()
            self._stamp(f"{name}.raster", recipe)
        return np.fromfile(raw, dtype="<f4").reshape(size, size, 3)

    def _from_raster(self, name, kind, recipe, make_raster, description, exr_refs):
        picture = self.dir / f"{name}.hdr"
        exact = picture.with_suffix(".exact.f32")
        if not self._cached(name, recipe, [picture, exact]):
            raster = make_raster()
            self._encode_exact(raster, picture)
            self._stamp(name, recipe)
        width, height = recipe["width"], recipe["height"]
        return Input(name, kind, picture, width, height, exact, False, description, exr_refs)

    def render(self, name, size, exr_refs=False, view="a"):
        recipe = {"kind": "render", "view": VIEWS[view], "width": size, "height": size,
                  "scene": scene_fingerprint()}
        return self._from_raster(
            name, "render", recipe, lambda: self._render_raster(view, size),
            f"rpict render {size}x{size}, values x pi/4", exr_refs)

    def composite(self, name, half_size, exr_refs=False):
        recipe = {"kind": "composite", "width": 2 * half_size, "height": half_size,
                  "scene": scene_fingerprint()}

        def make():
            left = self._render_raster("a", half_size)
            right = self._render_raster("b", half_size)
            return np.concatenate([left, right], axis=1)

        return self._from_raster(name, "composite", recipe, make,
                                 f"two {half_size}x{half_size} renders side by side", exr_refs)

    def noise(self, name, width, height, exr_refs=False, seed=4):
        recipe = {"kind": "noise", "width": width, "height": height, "seed": seed}

        def make():
            rng = np.random.default_rng(seed)
            return (10.0 ** rng.uniform(-2, 2, size=(height, width, 3))).astype("<f4")

        return self._from_raster(name, "noise", recipe, make,
                                 "independent log-uniform channels, 1e-2..1e2", exr_refs)

    def photo(self, name, exr_path, exr_refs=False):
        picture = self.dir / f"{name}.hdr"
        exact = picture.with_suffix(".exact.f32")
        recipe = {"kind": "photo", "source": str(exr_path), "bytes": exr_path.stat().st_size}
        if not self._cached(name, recipe, [picture, exact]):
            r = subprocess.run([self.bench, "exr-to-raw", "--input", exr_path, "--output", exact],
                               capture_output=True, text=True, check=True)
            info = json.loads(r.stdout)
            recipe.update(width=info["width"], height=info["height"])
            raster = np.fromfile(exact, dtype="<f4").reshape(info["height"], info["width"], 3)
            self._encode_exact(raster, picture)
            self._stamp(name, recipe)
        recipe = json.loads((self.dir / f"{name}.recipe.json").read_text())
        return Input(name, "photo", picture, recipe["width"], recipe["height"], exact, False,
                     f"{exr_path.name} (OpenEXR photo)", exr_refs)

    def real(self, path):
        name = "real_" + path.stem
        r = subprocess.run([self.rad.tool("getinfo"), "-d", path], capture_output=True, text=True,
                           check=True)
        fields = r.stdout.split(":", 1)[1].split()
        height, width = int(fields[1]), int(fields[3])  # scanline count, then scanline length
        _, raw = self._radiance_decode(path, width, height)
        exact = self.dir / f"{name}.exact.f32"
        raw.replace(exact)
        return Input(name, "real", path, width, height, exact, True, f"corpus/real/{path.name}")


def make_inputs(radiance, bench_exe, work, shared, quick):
    maker = InputMaker(radiance, bench_exe, work)
    inputs = []
    if quick:
        inputs.append(maker.render("render_128", 128, exr_refs=True))
        inputs.append(maker.noise("noise_96x64", 96, 64))
    else:
        inputs.append(maker.render("render_1k", 1024))
        inputs.append(maker.render("render_4k", 4096, exr_refs=True))
        inputs.append(maker.noise("noise_4k", 4096, 4096, exr_refs=True))
        inputs.append(maker.composite("composite_8kx4k", 4096))
    corpus = Path(shared) if shared else None
    photos = sorted((corpus / "corpus" / "openexr").glob("ScanLines_*.exr")) if corpus else []
    for exr in photos[:1] if quick else photos:
        inputs.append(maker.photo("photo_" + exr.stem.split("_", 1)[1], exr, exr_refs=not quick))
    real = sorted((corpus / "corpus" / "real").glob("*")) if corpus else []
    real = [p for p in real if p.suffix in (".hdr", ".pic")]
    for path in real[:1] if quick else real:
        inputs.append(maker.real(path))
    return inputs
