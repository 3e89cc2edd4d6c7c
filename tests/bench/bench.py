#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The benchmark: what decoding, encoding, and opening and closing Radiance pictures cost a program
through this library and its OpenImageIO plugin, against OIIO's builtin hdr reader and writer,
Radiance's pvalue and OpenEXR half and float, with the error each leaves, all from one run; and
the same for render layers (depth and normal maps) against Radiance's rcode_depth and rcode_norm.

Makes the inputs in the work directory, runs radiance-bench (every in-process peer in one process,
timed by Google Benchmark) and pvalue, rcode_depth and rcode_norm (whole processes), then writes
results.json, results.md and results.png. scripts/bench.sh builds and calls it. Arguments it does not know go to radiance-bench
(Google Benchmark's --benchmark_... flags, e.g. --benchmark_filter=render_4k). Exit status 1 when
one of ours (library, plugin, OpenEXR, pvalue, rcode, or a threads-1-vs-2 byte comparison) failed.
"""

import argparse
import datetime
import filecmp
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests"))
import check_support  # noqa: E402  (Radiance's programs, as every check runs them)

SCENE = REPO / "tests" / "bench" / "scene"

# ---- What must hold. The one place the report's targets are stated. ----
SMALL_MPX, LARGE_MPX = 0.25, 4.0  # "0.25 Mpixel and more", "from 4 Mpixel"


@dataclass(frozen=True)
class Target:
    op: str         # decode, encode, open, limit
    threads: int
    applies: str    # to which pictures, as the report says it
    when: object    # an input of the report (dict) -> whether the target applies
    at_least: float = None  # minimum ratio against the builtin (its median / ours)
    at_most_ms: float = None  # maximum median time
    at_most_limit: float = None  # maximum ratio to the physical limit (ours / limit)


def mpx(inp):
    return inp["width"] * inp["height"] / 1e6


TARGETS = [
    Target("decode", 1, "RLE, from 0.25 Mpx",
           lambda i: mpx(i) >= SMALL_MPX and i["storage"] != "flat", 6),
    Target("decode", 1, "flat, from 0.25 Mpx",
           lambda i: mpx(i) >= SMALL_MPX and i["storage"] == "flat", 4),
    Target("decode", 2, "from 4 Mpx", lambda i: mpx(i) >= LARGE_MPX, 10),
    Target("encode", 1, "from 4 Mpx", lambda i: mpx(i) >= LARGE_MPX, 6),
    Target("encode", 2, "from 4 Mpx", lambda i: mpx(i) >= LARGE_MPX, 9),
    Target("encode", 1, "0.25 to 4 Mpx", lambda i: SMALL_MPX <= mpx(i) < LARGE_MPX, 5),
    Target("encode", 2, "0.25 to 4 Mpx", lambda i: SMALL_MPX <= mpx(i) < LARGE_MPX, 5),
] + [Target(op, t, "under 0.25 Mpx: never slower", lambda i: mpx(i) < SMALL_MPX, 1)
     for op in ("decode", "encode") for t in (1, 2)] + [
    Target("open", 1, "any size", lambda i: True, at_most_ms=0.15),
    Target("open", 2, "any size", lambda i: True, at_most_ms=0.2),
    Target("limit", 1, "incompressible 4K", lambda i: i["limit"], at_most_limit=1.5),
]

# Peers whose failure is a finding about someone else's code rather than a broken benchmark.
MAY_FAIL = {"builtin"}
PATHS = {"plugin": "plugin via OIIO", "lib": "library"}  # the rows the targets judge

# ---- Inputs ----


@dataclass
class Input:
    name: str
    kind: str        # render, noise, composite, photo, flat, corpus
    picture: Path    # the RGBE file every decoder reads
    exact: Path      # float32 RGB raster: what encoders are given and errors are measured against
    width: int       # scanline length
    height: int      # scanline count
    source: str      # what the report says it is (never a machine path)
    openexr: bool = False  # also time OpenEXR half and float on it
    limit: bool = False    # also time the physical limit of its decode
    storage: str = ""      # RLE, old RLE or flat, read from the file


@dataclass
class Layer:
    """A render layer as Radiance writes it: rcode_depth or rcode_norm's encoding of the floats of
    a render (`exact`), which the library decodes and all encoders encode."""
    name: str
    kind: str        # depth or normal
    file: Path       # the .dpt or .nrm
    exact: Path      # float32, one (depth) or three (normal) a pixel: what rcode_* encoded
    width: int
    height: int
    source: str
    reference_depth: str = ""  # depth: REFDEPTH=, as given to rcode_depth -d

    @property
    def channels(self):
        return 3 if self.kind == "normal" else 1

    @property
    def program(self):
        return "rcode_depth" if self.kind == "depth" else "rcode_norm"


def reference_tools(shared, work):
    """Radiance's rcode_depth and rcode_norm, which pyradiance does not carry, built once from the
    shared folder's unmodified sources (its build.sh, a few seconds): their bin folder."""
    out = work / "radiance-ref"
    build = shared / "tools" / "radiance-ref" / "build.sh"
    tools = [out / "bin" / t for t in ("rcode_depth", "rcode_norm")]
    if all(t.exists() and t.stat().st_mtime >= build.stat().st_mtime for t in tools):
        return out / "bin"
    out.mkdir(parents=True, exist_ok=True)
    log = out / "build.log"
    with open(log, "wb") as f:
        r = subprocess.run(["bash", str(build), "codecs"], stdout=f, stderr=subprocess.STDOUT,
                           env=dict(os.environ, OUT=str(out), JOBS="2"))
    if r.returncode or not all(t.exists() for t in tools):
        raise RuntimeError(f"building Radiance's rcode_depth and rcode_norm failed (see {log})")
    return out / "bin"


def scanline_storage(path, width):
    """How the first scanline is stored: new-RLE records start 2 2 and the length, old RLE
    repeats pixels with 1 1 1 n markers, and anything else is flat."""
    data = path.read_bytes()
    end = data.find(b"\n\n")
    data = data[data.index(b"\n", end + 2) + 1:]
    if 8 <= width <= 32767 and data[:2] == b"\x02\x02" and (data[2] << 8 | data[3]) == width:
        return "RLE"
    first = data[:4 * width]
    if any(first[i:i + 3] == b"\x01\x01\x01" for i in range(0, len(first), 4)):
        return "old RLE"
    return "flat"


class Inputs:
    """Makes the inputs in work/inputs, each remade only when its recipe changes."""

    VIEWS = {"a": "-vp 0 -4 1.3 -vd 0 1 -0.15 -vh 60 -vv 60",
             "b": "-vp 3.6 -2.8 2.2 -vd -1 0.75 -0.5 -vh 55 -vv 55"}
    RENDER = "-ab 0 -av .05 .05 .05 -pa 0"
    # Renders are decoded with Radiance's +0.5 decode and scaled by pi/4, which moves every value
    # off the RGBE grid (on the grid, a decoder without the offset would look exact for no reason).
    OFF_GRID = math.pi / 4

    def __init__(self, rad, work):
        self.rad = rad
        self.dir = work / "inputs"
        self.dir.mkdir(parents=True, exist_ok=True)
        scene = (SCENE / "scene.rad").read_text() + (SCENE / "textures.cal").read_text()
        self.scene = scene + self.RENDER + str(self.OFF_GRID)
        self.tasks = []  # for radiance-bench: photos' exact values and flat copies

    def _fresh(self, name, recipe, *paths):
        stamp = self.dir / f"{name}.recipe.json"
        ok = stamp.exists() and json.loads(stamp.read_text()) == recipe
        return ok and all(p.exists() for p in paths)

    def _stamp(self, name, recipe):
        (self.dir / f"{name}.recipe.json").write_text(json.dumps(recipe))

    def _encode(self, name, kind, recipe, make, source, **flags):
        """An input whose exact values `make` returns, written by Radiance's encoder."""
        picture, exact = self.dir / f"{name}.hdr", self.dir / f"{name}.exact.f32"
        if not self._fresh(name, recipe, picture, exact):
            raster = make()
            np.ascontiguousarray(raster, dtype="<f4").tofile(exact)
            h, w, _ = raster.shape
            self.rad.run_to_file(["pvalue", "-r", "-h", "-H", "-df", "-y", h, "+x", w, exact],
                                 picture)
            self._stamp(name, recipe)
        return Input(name, kind, picture, exact, recipe["width"], recipe["height"], source,
                     **flags)

    def _raster(self, view, width, height):
        name = f"view_{view}_{width}x{height}"
        raw = self.dir / f"{name}.raster.f32"
        recipe = {"view": view, "width": width, "height": height, "scene": self.scene}
        if not self._fresh(name, recipe, raw):
            octree, rendered = self.dir / "scene.oct", self.dir / f"{name}.rpict.hdr"
            (self.dir / "textures.cal").write_text((SCENE / "textures.cal").read_text())
            self.rad.run_to_file(["oconv", SCENE / "scene.rad"], octree, cwd=self.dir)
            self.rad.run_to_file(["rpict"] + self.VIEWS[view].split() + ["-x", width, "-y", height]
                                 + self.RENDER.split() + [octree], rendered, cwd=self.dir)
            decoded = self.dir / f"{name}.decoded.f32"
            self.rad.run_to_file(["pvalue", "-h", "-H", "-df", rendered], decoded)
            values = np.fromfile(decoded, dtype="<f4") * np.float32(self.OFF_GRID)
            values.astype("<f4").tofile(raw)
            decoded.unlink()
            rendered.unlink()
            self._stamp(name, recipe)
        return np.fromfile(raw, dtype="<f4").reshape(height, width, 3)

    def render(self, name, width, height, **flags):
        recipe = {"kind": "render", "width": width, "height": height, "scene": self.scene}
        return self._encode(name, "render", recipe, lambda: self._raster("a", width, height),
                            f"rpict render of tests/bench/scene, values x pi/4", **flags)

    def composite(self, name, size, **flags):
        recipe = {"kind": "composite", "width": 2 * size, "height": size, "scene": self.scene}
        return self._encode(
            name, "composite", recipe,
            lambda: np.concatenate([self._raster("a", size, size), self._raster("b", size, size)],
                                   axis=1),
            f"two {size}x{size} renders side by side", **flags)

    REFDEPTH = "1/meter"  # as rtpict -d 1/meter writes it

    def layers(self, tools, size):
        """The depth (first intersection, rtrace -oL) and normals (-oN) of view a at size x size,
        encoded by rcode_depth and rcode_norm as rtpict does: (depth, normal) Layers."""
        stem = f"layers_{size}"
        traced = self.dir / f"{stem}.traced.f32"
        made = {k: (self.dir / f"{stem}.{k}.f32", self.dir / f"{stem}.{ext}")
                for k, ext in (("depth", "dpt"), ("normal", "nrm"))}
        recipe = {"kind": "layers", "size": size, "view": self.VIEWS["a"], "scene": self.scene,
                  "refdepth": self.REFDEPTH}
        if not self._fresh(stem, recipe, *[f for pair in made.values() for f in pair]):
            octree = self.dir / "scene.oct"
            (self.dir / "textures.cal").write_text((SCENE / "textures.cal").read_text())
            self.rad.run_to_file(["oconv", SCENE / "scene.rad"], octree, cwd=self.dir)
            bin_ = self.rad.bin
            with open(traced, "wb") as out:
                rays = subprocess.Popen(
                    [os.path.join(bin_, "vwrays"), "-ff", "-x", str(size), "-y", str(size)]
                    + self.VIEWS["a"].split(), stdout=subprocess.PIPE, env=self.rad.env)
                r = subprocess.run([os.path.join(bin_, "rtrace"), "-h", "-ff", "-oLN", "-ab", "0",
                                    str(octree)], stdin=rays.stdout, stdout=out,
                                   stderr=subprocess.PIPE, cwd=self.dir, env=self.rad.env)
                rays.stdout.close()
                if rays.wait() or r.returncode:
                    raise RuntimeError(f"vwrays | rtrace: {r.stderr.decode().strip()}")
            values = np.fromfile(traced, dtype="<f4").reshape(size * size, 4)
            traced.unlink()
            if len(values) != size * size:
                raise RuntimeError(f"rtrace traced {len(values)} rays, not {size * size}")
            np.ascontiguousarray(values[:, 0]).tofile(made["depth"][0])
            np.ascontiguousarray(values[:, 1:]).tofile(made["normal"][0])
            del values
            size_args = ["-ff", "-hi", "-x", str(size), "-y", str(size)]
            for kind, (exact, layer) in made.items():
                program = "rcode_depth" if kind == "depth" else "rcode_norm"
                argv = [str(tools / program)] + (["-d", self.REFDEPTH] if kind == "depth" else [])
                with open(layer, "wb") as out:
                    r = subprocess.run(argv + size_args + [str(exact)], stdout=out,
                                       stderr=subprocess.PIPE, env=self.rad.env)
                if r.returncode:
                    raise RuntimeError(f"{program}: {r.stderr.decode().strip()}")
            self._stamp(stem, recipe)
        what = {"depth": "rtrace -oL of tests/bench/scene (first intersection; misses at 1e10), "
                         f"rcode_depth -d {self.REFDEPTH}",
                "normal": "rtrace -oN of tests/bench/scene (unperturbed normals), rcode_norm"}
        return [Layer(f"{kind}_{'4k' if size == 4096 else size}", kind, layer, exact, size, size,
                      what[kind], self.REFDEPTH if kind == "depth" else "")
                for kind, (exact, layer) in made.items()]

    def noise(self, name, width, height, **flags):
        recipe = {"kind": "noise", "width": width, "height": height, "seed": 4}
        make = lambda: 10.0 ** np.random.default_rng(4).uniform(-2, 2, (height, width, 3))  # noqa
        return self._encode(name, "noise", recipe, make,
                            "independent log-uniform channels, 1e-2..1e2: incompressible", **flags)

    def photo_task(self, exr):
        """The photo's exact values are read by radiance-bench (OIIO's OpenEXR reader)."""
        raw = self.dir / f"photo_{exr.stem}.exact-from-exr.f32"
        self.tasks.append({"task": "exr_to_raw", "from": str(exr), "to": str(raw)})
        return raw

    @staticmethod
    def photo_name(exr):
        return "photo_" + exr.stem.split("_", 1)[-1]

    def photo(self, exr, raw, size, **flags):
        width, height = size
        recipe = {"kind": "photo", "width": width, "height": height, "source": exr.name,
                  "bytes": exr.stat().st_size}
        make = lambda: np.fromfile(raw, dtype="<f4").reshape(height, width, 3)  # noqa
        return self._encode(self.photo_name(exr), "photo", recipe, make,
                            f"shared/corpus/openexr/{exr.name}, negative and non-finite set to 0",
                            **flags)

    def flat(self, of):
        """The same pixels with every scanline stored flat, written by radiance-bench."""
        name = "flat_" + of.name
        picture = self.dir / f"{name}.hdr"
        self.tasks.append({"task": "flatten", "from": str(of.picture), "to": str(picture)})
        return Input(name, "flat", picture, of.exact, of.width, of.height,
                     f"{of.name}'s pixels, every scanline stored flat")

    def corpus(self, shared, path, name):
        """A file of another writer, read in place; its exact values are Radiance's decode."""
        relative = path.relative_to(shared)
        info = self.rad.run(["getinfo", path], check=False).decode(errors="replace")
        size = self.rad.run(["getinfo", "-d", path], check=False).decode(errors="replace")
        size = size.split(":")[-1].split() if self.rad.last_returncode == 0 else []
        if len(size) != 4 or size[0] != "-Y" or size[2] != "+X":
            return None, "not a picture of standard orientation"
        height, width = int(size[1]), int(size[3])
        fmt = [ln.split("=", 1)[1].strip() for ln in info.splitlines() if "FORMAT=" in ln]
        if fmt and fmt[-1] != "32-bit_rle_rgbe":
            return None, f"FORMAT={fmt[-1]}"
        if width * height > 64e6:
            return None, f"claims {width}x{height}"
        exact = self.dir / f"{name}.exact.f32"
        exact.write_bytes(self.rad.run(["pvalue", "-h", "-H", "-df", path], check=False))
        if self.rad.last_returncode:
            return None, "pvalue cannot decode it"
        if exact.stat().st_size != width * height * 12:
            return None, "pvalue decodes fewer pixels than it claims"
        return Input(name, "corpus", path, exact, width, height, f"shared/{relative}"), None


CORPUS_PREFIX = {"real": "real", "real-world": "world", "radiance-tools": "tools"}


def make_inputs(rad, bench, work, shared, quick, wanted):
    """The inputs `wanted` (a name -> bool) takes, in report order, the render layers it takes and
    the corpus files left out (with why). Only those are made, and what their flat copies are made
    from."""
    maker = Inputs(rad, work)
    exrs = sorted((shared / "corpus" / "openexr").glob("ScanLines_*.exr"))[:1 if quick else None]
    exrs = [e for e in exrs if wanted(maker.photo_name(e))]
    raws = [maker.photo_task(exr) for exr in exrs]
    run_tasks(bench, work, maker.tasks)  # the photos' exact values, before pvalue encodes them
    sizes = [(t["width"], t["height"]) for t in read_results(work)["tasks"]]
    maker.tasks = []
    if quick:
        generated = [("render_128", lambda: maker.render("render_128", 128, 128, openexr=True)),
                     ("noise_96x64", lambda: maker.noise("noise_96x64", 96, 64, limit=True))]
        flats = ["render_128"]
    else:
        generated = [(n, lambda n=n, w=w, h=h: maker.render(n, w, h, openexr=n == "render_4k"))
                     for n, w, h in (("render_256", 256, 256), ("render_640x480", 640, 480),
                                     ("render_1k", 1024, 1024), ("render_uhd", 3840, 2160),
                                     ("render_4k", 4096, 4096))]
        generated += [(n, lambda n=n, w=w, h=h: maker.noise(n, w, h, openexr=n == "noise_4k",
                                                            limit=n == "noise_4k"))
                      for n, w, h in (("noise_512", 512, 512), ("noise_2k", 2048, 2048),
                                      ("noise_4k", 4096, 4096))]
        generated.append(("composite_8kx4k", lambda: maker.composite("composite_8kx4k", 4096)))
        flats = ["render_640x480", "render_1k", "noise_2k"]
    made = {name: make() for name, make in generated
            if wanted(name) or (name in flats and wanted("flat_" + name))}
    inputs = [made[name] for name, _ in generated if wanted(name)]
    inputs += [maker.flat(made[name]) for name in flats if wanted("flat_" + name)]

    inputs += [maker.photo(e, r, s, openexr=not quick) for e, r, s in zip(exrs, raws, sizes)]

    skipped = []
    for folder, prefix in CORPUS_PREFIX.items():
        found = sorted(p for p in (shared / "corpus" / folder).glob("*")
                       if p.suffix in (".hdr", ".pic", ".hsr") and wanted(f"{prefix}_{p.stem}"))
        taken = 0
        for path in found:
            if quick and taken:
                break
            inp, why = maker.corpus(shared, path, f"{prefix}_{path.stem}")
            if inp:
                inputs.append(inp)
                taken += 1
            else:
                skipped.append({"file": f"shared/{path.relative_to(shared)}", "why": why})
    run_tasks(bench, work, maker.tasks)
    for inp in inputs:
        inp.storage = scanline_storage(inp.picture, inp.width)

    size = 128 if quick else 4096
    layers = []
    if any(wanted(f"{kind}_{'4k' if size == 4096 else size}") for kind in ("depth", "normal")):
        layers = [la for la in maker.layers(reference_tools(shared, work), size) if wanted(la.name)]
    return inputs, layers, skipped


# ---- Running the peers ----


def run_tasks(bench, work, tasks):
    manifest = {"work": str(work), "results": str(work / "results-of-bench.json"),
                "checks": False, "tasks": tasks}
    run_bench(bench, work, manifest, [])
    failed = [t for t in read_results(work)["tasks"] if "error" in t]
    if failed:
        raise RuntimeError(f"radiance-bench could not prepare inputs: {failed}")


def read_results(work):
    return json.loads((work / "results-of-bench.json").read_text())


def run_bench(bench, work, manifest, flags, env=None):
    path = work / "manifest.json"
    path.write_text(json.dumps(manifest, indent=1))
    subprocess.run([str(bench)] + flags + [str(path)], check=True, env=env)


class Processes:
    """Radiance's own programs as a user runs them: whole processes, output to a file (decoded
    floats to /dev/null), timed from outside, interleaved over the inputs round by round. pvalue
    for pictures, rcode_depth and rcode_norm (peer "rcode") for render layers."""

    def __init__(self, rad, work, selected, tools=None):
        self.rad, self.out, self.selected, self.tools = rad, work / "out", selected, tools

    @staticmethod
    def peer(item):
        return "rcode" if isinstance(item, Layer) else "pvalue"

    def argv(self, item, op):
        if isinstance(item, Layer):
            program = os.path.join(self.tools, item.program)
            if op == "decode":
                return [program, "-r", "-ff", "-ho", "-Ho", str(item.file)]
            depth = ["-d", item.reference_depth] if item.kind == "depth" else []
            return [program] + depth + ["-ff", "-hi", "-x", str(item.width), "-y",
                                        str(item.height), str(item.exact)]
        args = ["-h", "-H", "-df", item.picture] if op == "decode" else \
            ["-r", "-h", "-H", "-df", "-y", item.height, "+x", item.width, item.exact]
        return [os.path.join(self.rad.bin, "pvalue")] + [str(a) for a in args]

    def output(self, item, op, checked):
        (self.out / item.name).mkdir(parents=True, exist_ok=True)
        peer = self.peer(item)
        if op == "decode":
            return self.out / item.name / f"decode-{peer}.f32" if checked else Path(os.devnull)
        suffix = item.file.suffix if isinstance(item, Layer) else ".hdr"
        return self.out / item.name / f"{'encode' if checked else 'timed'}-{peer}{suffix}"

    def run(self, item, op, checked=False, memory=None):
        target = self.output(item, op, checked)
        if target != Path(os.devnull) and target.exists():
            target.unlink()  # a new file, as for every encoder
        argv = self.argv(item, op)
        if memory:
            argv = ["/usr/bin/time", "-f", "%M", "-o", str(memory)] + argv
        with open(target, "wb") as out:
            start = time.perf_counter()
            r = subprocess.run(argv, stdout=out, stderr=subprocess.PIPE, env=self.rad.env)
            seconds = time.perf_counter() - start
        if r.returncode:
            program = os.path.basename(self.argv(item, op)[0])
            raise RuntimeError(f"{program} {op} of {item.name}: {r.stderr.decode().strip()}")
        return seconds

    def measure(self, items, rounds):
        """{(op, input, peer, 1): {...}} and the files the checks judge, for pictures and layers."""
        rows, outputs = {}, {}
        for item in items:
            peer = self.peer(item)
            for op in ("decode", "encode"):
                if not self.selected(f"{op}/{item.name}/{peer}/threads:1"):
                    continue
                memory = self.out / item.name / f"{op}-{peer}.maxrss"
                row = rows[(op, item.name, peer, 1)] = {"times": []}
                try:
                    self.run(item, op, checked=True, memory=memory)
                    row["rss_peak_kib"] = int(memory.read_text().split()[-1])
                    outputs.setdefault(item.name, {})["decoded" if op == "decode" else "encoded"] \
                        = str(self.output(item, op, True))
                except RuntimeError as e:
                    row["error"] = str(e)
        for _ in range(rounds):
            for item in items:
                for op in ("decode", "encode"):
                    row = rows.get((op, item.name, self.peer(item), 1), {"error": "not selected"})
                    if "error" not in row:
                        row["times"].append(self.run(item, op))
        for row in rows.values():
            times = row.pop("times")
            if times:
                row.update(median_s=statistics.median(times), best_s=min(times),
                           repetitions=len(times), iterations=1)
        return rows, outputs


def run_oiio(bench, plugin_dir, work, manifest, flags):
    """One radiance-bench process (one OIIO): its version, checks and timings, keyed by
    (op, input, peer, threads)."""
    work.mkdir(parents=True, exist_ok=True)
    manifest = dict(manifest, work=str(work), results=str(work / "results-of-bench.json"))
    env = dict(os.environ)
    if plugin_dir:
        env["OIIO_LIBRARY_PATH"] = str(Path(plugin_dir).resolve())
    timings = work / "timings.json"
    run_bench(bench, work, manifest, flags + [
        f"--benchmark_out={timings}", "--benchmark_out_format=json",
        "--benchmark_display_aggregates_only=true"], env)
    results = read_results(work)
    checks = {}
    for name, fields in results["checks"].items():
        op, inp, peer, threads = name.split("/")
        checks[(op, inp, peer, int(threads.split(":")[1]))] = fields
    return (results["oiio_version"], checks) + read_timings(timings)


def selected_by(bench_flags):
    """radiance-bench's --benchmark_filter as a test of names, for what bench.py runs itself."""
    pattern = next((f.split("=", 1)[1] for f in bench_flags
                    if f.startswith("--benchmark_filter=")), "")
    negative = pattern.startswith("-")
    pattern = pattern[1:] if negative else pattern
    if pattern in ("", ".", "all"):
        return lambda name: not negative
    return lambda name: (re.search(pattern, name) is not None) != negative


def read_timings(path):
    """Google Benchmark's JSON: {(op, input, peer, threads): {median_s, best_s, ...}}."""
    data = json.loads(path.read_text())
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    rows = {}
    for b in data["benchmarks"]:
        op, name, peer, threads = b["run_name"].split("/")[:4]
        row = rows.setdefault((op, name, peer, int(threads.split(":")[1])), {})
        if b.get("error_occurred"):
            row["error"] = b.get("error_message", "failed")
        elif b["run_type"] == "aggregate" and b["aggregate_name"] in ("median", "best"):
            row[b["aggregate_name"] + "_s"] = b["real_time"] * unit[b["time_unit"]]
            row["repetitions"] = b["repetitions"]
        elif b["run_type"] == "iteration":
            row["iterations"] = b["iterations"]
    context = {k: data["context"].get(k) for k in ("num_cpus", "mhz_per_cpu", "caches",
                                                   "library_build_type")}
    return rows, context


# ---- Results ----


def shell(args):
    r = subprocess.run(args, capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else ""


def commit():
    head = shell(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"])
    dirty = shell(["git", "-C", str(REPO), "status", "--porcelain", "--", "lib", "plugin",
                   "tests/bench"])
    return head + (" (lib/, plugin/ or tests/bench/ modified)" if dirty else "")


PEER_ORDER = ["lib", "lib-no-offset", "plugin", "builtin", "pvalue", "rcode"]
PROCESS_PEERS = {"pvalue", "rcode"}  # whole programs, timed by bench.py


def row_order(key):
    op, name, peer, threads = key
    return (PEER_ORDER.index(peer) if peer in PEER_ORDER else len(PEER_ORDER), peer, threads)


def collect(inputs, checks, timings, processes, oiio, head):
    """One row per measurement, in report order (inputs, then layers, as given, then peers)."""
    rows = []
    position = {i.name: n for n, i in enumerate(inputs)}
    measured = {k: {**checks.get(k, {}), **processes.get(k, {})} for k in {*checks, *processes}}
    for (op, name, peer, threads) in sorted(
            measured, key=lambda k: (position.get(k[1], 0), k[0]) + row_order(k)):
        fields = measured[(op, name, peer, threads)]
        row = {"op": op, "input": name, "peer": peer, "threads": threads, "commit": head,
               "oiio": None if peer in PROCESS_PEERS else oiio,
               "process": peer in PROCESS_PEERS}
        row.update(fields)
        row.update(timings.get((op, name, peer, threads), {}))
        if "error" not in row and "median_s" not in row:
            row["error"] = "not timed"
        rows.append(row)
    for (op, name, peer, threads), fields in timings.items():
        if op == "limit":
            rows.append({"op": op, "input": name, "peer": peer, "threads": threads,
                         "commit": head, "oiio": oiio, "process": False, **fields})
    return rows


def without_machine_paths(value, names):
    """The results with this machine's folders named as the report names them (error messages
    quote the files they are about)."""
    if isinstance(value, dict):
        return {k: without_machine_paths(v, names) for k, v in value.items()}
    if isinstance(value, list):
        return [without_machine_paths(v, names) for v in value]
    if isinstance(value, str):
        for path, name in names.items():
            value = value.replace(path, name)
    return value


def byte_identity(work, inputs):
    """Threads 1 and 2 must write the same bytes (the library's promise, kept by the plugin)."""
    result = {}
    for inp in inputs:
        for peer in PATHS:
            a, b = (work / "out" / inp.name / f"encode-{peer}-t{t}.hdr" for t in (1, 2))
            if a.exists() and b.exists():  # else the encode was not measured (or failed)
                result[f"{inp.name}/{peer}"] = filecmp.cmp(a, b, shallow=False)
    return result


class Table:
    """The rows of one OIIO's process (and, for the first OIIO, pvalue's), by measurement."""

    def __init__(self, rows, inputs, oiio, processes=True):
        self.rows = [r for r in rows if r["oiio"] == oiio or (processes and r["oiio"] is None)]
        self.by = {(r["op"], r["input"], r["peer"], r["threads"]): r for r in self.rows}
        self.inputs = {i["name"]: i for i in inputs}

    def get(self, op, name, peer, threads=1):
        r = self.by.get((op, name, peer, threads))
        return r if r and "error" not in r else None

    def ratio(self, op, name, peer, threads, of="builtin", of_threads=None, stat="median_s"):
        """How many times faster this row is than `of` (same threads unless given)."""
        mine, other = self.get(op, name, peer, threads), self.get(op, name, of,
                                                                 of_threads or threads)
        return other[stat] / mine[stat] if mine and other else None

    def judge(self, target, name, peer):
        """(value, holds) of one target for one path on one input; None where it does not apply
        or was not measured (a filtered run)."""
        mine = ("decode", name, peer, 1) if target.op == "limit" else \
            (target.op, name, peer, target.threads)
        limit = ("limit", name, "memcpy+memset", 1)
        if not target.when(self.inputs[name]) or mine not in self.by or \
                (target.op == "limit" and limit not in self.by):
            return None
        row = self.get(*mine)
        if target.at_least is not None:
            value = self.ratio(target.op, name, peer, target.threads)
            if value is None and row:
                return "builtin fails", True  # ours reads what the builtin cannot
            return value, value is not None and value >= target.at_least
        if target.at_most_ms is not None:
            value = row and 1e3 * row["median_s"]
            return value, value is not None and value <= target.at_most_ms
        value = row and self.get(*limit) and row["median_s"] / self.get(*limit)["median_s"]
        return value, value is not None and value <= target.at_most_limit


def summary(table, identity, oiio, paths):
    out = []
    for name in table.inputs:
        for peer in paths:
            cells = {}
            for t in TARGETS:
                verdict = table.judge(t, name, peer)
                if verdict:
                    cells[f"{t.op}/{t.threads}"] = {"value": verdict[0], "holds": verdict[1],
                                                     "target": t.applies}
            out.append({"input": name, "peer": peer, "oiio": oiio, "targets": cells,
                        "threads_1_2_identical": identity.get(f"{name}/{peer}"),
                        "all_hold": all(c["holds"] for c in cells.values())})
    return out


# ---- The report ----


def fmt(v, digits=3):
    if v is None:
        return "–"
    return "0" if v == 0 else f"{v:.0f}" if abs(v) >= 10 ** digits else f"{v:.{digits}g}"


def pct(v):
    return "–" if v is None else f"{100 * v:.3f}"


def target_text(t):
    if t.at_least is not None:
        return f"≥ {t.at_least:g}× builtin"
    if t.at_most_ms is not None:
        return f"≤ {t.at_most_ms:g} ms"
    return f"≤ {t.at_most_limit:g}× the limit"


def summary_table(table, summ):
    cols = [("decode", 1), ("decode", 2), ("encode", 1), ("encode", 2), ("open", 1), ("open", 2)]
    lines = ["| input | Mpx | storage | path | decode 1T | decode 2T | encode 1T | encode 2T "
             "| open+close 1T | open+close 2T | 1T/2T bytes | targets |", "|" + "---|" * 12]
    for s in summ:
        inp = table.inputs[s["input"]]
        cells = [s["input"], f"{inp['width'] * inp['height'] / 1e6:.2f}", inp["storage"],
                 PATHS[s["peer"]]]
        for op, t in cols:
            v = s["targets"].get(f"{op}/{t}")
            if op == "open":
                row = table.get("open", s["input"], s["peer"], t)
                measured = ("open", s["input"], s["peer"], t) in table.by
                text = f"{1e3 * row['median_s']:.3f} ms" if row else "fails" if measured else "–"
            else:
                r = table.ratio(op, s["input"], s["peer"], t)
                text = f"{r:.2f}×" if r is not None else (v and v["value"]) or "–"
            cells.append(text + ("" if v is None else " ✓" if v["holds"] else " **✗**"))
        same = s["threads_1_2_identical"]
        cells.append("–" if same is None else "yes" if same else "**NO**")
        cells.append("–" if not s["targets"] else "all hold" if s["all_hold"] else "**missed**")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def limit_table(table):
    lines = ["| input | limit median / best ms | path | decode 1T median / best ms | × limit "
             "| target |", "|---|---|---|---|---|---|"]
    for name in table.inputs:
        limit = table.get("limit", name, "memcpy+memset")
        if not limit:
            continue
        for peer in PATHS:
            if ("decode", name, peer, 1) not in table.by:
                continue
            row = table.get("decode", name, peer, 1)
            ratio = row and row["median_s"] / limit["median_s"]
            lines.append(f"| {name} | {1e3 * limit['median_s']:.2f} / {1e3 * limit['best_s']:.2f} "
                         f"| {PATHS[peer]} | " + (f"{1e3 * row['median_s']:.2f} / "
                                                  f"{1e3 * row['best_s']:.2f}" if row else "fails")
                         + f" | {fmt(ratio)} | {'✓' if ratio and ratio <= 1.5 else '**✗**'} |")
    return "\n".join(lines)


LABELS = {"lib": "library", "lib-no-offset": "library, no-offset decode", "plugin": "plugin via OIIO",
          "builtin": "OIIO builtin hdr", "pvalue": "pvalue [process]",
          "rcode": "rcode_depth / rcode_norm [process]"}


def label(peer):
    if peer.startswith("exr-"):
        _, kind, compression = peer.split("-")
        return f"OpenEXR {kind} {compression} (OIIO)"
    return LABELS.get(peer, peer)


def same_as_radiance(row):
    differing = row.get("pixels_differing_from_reference")
    if differing is None:
        return "–"
    if differing:
        return f"{differing} px differ"
    return "pixels and RLE bytes" if row.get("records_identical_to_reference") else \
        "pixels yes, RLE differs"


def mib(kib):
    return "–" if kib is None or kib < 0 else f"{kib / 1024:.0f}"


def codec_table(table, name, op):
    inp = table.inputs[name]
    head = ("| path | thr | median ms | best ms | Mpx/s | MB/s | × builtin | × pvalue | × lib 1T "
            "| peak RSS MiB | extra MiB | max err % | mean err % | bias % |")
    if op == "encode":
        head += " bytes | same as Radiance's |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in table.rows:
        if r["input"] != name or r["op"] != op:
            continue
        if "error" in r:
            lines.append(f"| {label(r['peer'])} | {r['threads']} | fails: {r['error'][:100]} |")
            continue
        t = r["median_s"]
        nbytes = r.get("input_bytes" if op == "decode" else "output_bytes")
        cells = [label(r["peer"]), str(r["threads"]), fmt(1e3 * t), fmt(1e3 * r["best_s"]),
                 fmt(inp["width"] * inp["height"] / 1e6 / t), fmt(nbytes and nbytes / 1e6 / t),
                 fmt(table.ratio(op, name, r["peer"], r["threads"])),
                 fmt(table.ratio(op, name, r["peer"], r["threads"], "pvalue", 1)),
                 fmt(table.ratio(op, name, r["peer"], r["threads"], "lib", 1)),
                 mib(r.get("rss_peak_kib")), mib(r.get("rss_extra_kib")),
                 pct(r.get("err_max")), pct(r.get("err_mean")), pct(r.get("err_bias"))]
        if op == "encode":
            cells += [str(r.get("output_bytes", "–")), same_as_radiance(r)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def layer_table(table, layers):
    """Render layers: the library against Radiance's rcode_* (whole processes) and the limit."""
    lines = ["| layer | op | path | median ms | best ms | Mpx/s | MB/s of the file | × rcode "
             "| × the limit | peak RSS MiB | max err | mean err | same as Radiance's |",
             "|" + "---|" * 13]
    for la in layers:
        name, mpx = la["name"], la["width"] * la["height"] / 1e6
        limit = table.get("limit", name, "memcpy+memset")
        unit = "%" if la["kind"] == "depth" else "degrees"
        for op in ("decode", "encode"):
            # The library decodes on 1 and 2 threads, encodes on one.
            for peer, threads in (("lib", 1), ("lib", 2), ("rcode", 1)):
                r = table.by.get((op, name, peer, threads))
                if r is None:
                    continue
                path = f"{label(peer)}, {threads} thread{'s' if threads > 1 else ''}" \
                    if peer != "rcode" else \
                    f"{'rcode_depth' if la['kind'] == 'depth' else 'rcode_norm'}" \
                    f"{' -r' if op == 'decode' else ''} [process]"
                where = f"| {name} | {op} | {path} |"
                if "error" in r:
                    lines.append(f"{where} fails: {r['error'][:100]} |")
                    continue
                t = r["median_s"]
                err = [r.get(k) for k in ("err_max", "err_mean")]
                err = ["–" if e is None else f"{100 * e:.4f} %" if unit == "%" else f"{e:.4f}°"
                       for e in err]
                same = r.get("same_as_radiance", r.get("codes_same_as_radiance"))
                cells = [fmt(1e3 * t), fmt(1e3 * r["best_s"]), fmt(mpx / t),
                         fmt(la["file_bytes"] / 1e6 / t),
                         fmt(table.ratio(op, name, peer, threads, "rcode", 1)),
                         fmt(limit and t / limit["median_s"]), mib(r.get("rss_peak_kib")),
                         err[0], err[1],
                         "–" if same is None else "yes" if same else "**NO**"]
                lines.append(where + " " + " | ".join(cells) + " |")
        if limit:
            lines.append(f"| {name} | limit | memcpy+memset | {fmt(1e3 * limit['median_s'])} | "
                         f"{fmt(1e3 * limit['best_s'])} | {fmt(mpx / limit['median_s'])} | "
                         f"{fmt(la['file_bytes'] / 1e6 / limit['median_s'])} | – | 1 | – | – | – "
                         "| – |")
    return "\n".join(lines)


def open_table(table):
    if not table.inputs:  # a run of layers only
        return "No pictures measured."
    peers = [p for p in ("lib", "plugin", "builtin") if ("open", next(iter(table.inputs)), p, 1)
             in table.by]
    lines = ["| input | file bytes | " + " | ".join(f"{label(p)} {t}T µs" for p in peers
                                                  for t in (1, 2)) + " |",
             "|" + "---|" * (2 + 2 * len(peers))]
    for name, inp in table.inputs.items():
        cells = [name, str(inp["file_bytes"])]
        for p in peers:
            for t in (1, 2):
                r = table.get("open", name, p, t)
                cells.append(f"{1e6 * r['median_s']:.1f} / {1e6 * r['best_s']:.1f}" if r
                             else "fails")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def markdown(res):
    m = res["meta"]
    main, *others = m["oiio_runs"]
    tables = {v: Table(res["rows"], res["inputs"], v, v == main) for v in m["oiio_runs"]}
    out = [
        "# Benchmark: decoding, encoding and opening Radiance pictures, whole calls",
        "",
        f"Command: `{m['command']}`  ",
        f"Run: {m['date']}; commit {m['commit']} (every row); OpenImageIO {main} (every "
        f"in-process row unless marked; the plugin built for it)" +
        "".join(f", {v} (its own rows: the plugin built for it and its builtin)" for v in others)
        + f"; {m['radiance']} (pvalue rows)  ",
        f"Machine: {m['cpu']}, {m['cores']} cores, Linux {m['kernel']}; load average "
        f"{m['load_before']:.2f} before, {m['load_after']:.2f} after  ",
        f"Google Benchmark: {m['repetitions']} repetitions, minimum time {m['min_time']} s each, "
        f"random interleaving; pvalue: {m['repetitions']} runs." +
        (" **Quick mode: tiny inputs, short runs; the figures mean nothing.**" if m["quick"] else ""),
    ]
    for v in m["oiio_runs"]:
        out += ["", f"## Targets, OpenImageIO {v} (medians, same run; ✓ holds, ✗ missed, no mark: "
                "no target for that cell)", ""]
        if v != main:
            out += [f"The plugin built for OIIO {v} against that OIIO's builtin hdr, in one OIIO "
                    f"{v} process (a radiance-bench built for it).", ""]
        out.append(summary_table(tables[v], [s for s in res["summary"] if s["oiio"] == v]))
    out += [
        "",
        "Targets: " + "; ".join(f"{t.op} {t.threads}T, {t.applies}: {target_text(t)}"
                                for t in TARGETS) + ".",
        "",
        "## Against the physical limit (one-thread decode of the incompressible picture)",
        "",
        limit_table(tables[main]),
        "",
        "## Render layers (depth and normals)",
        "",
        "Decode: open + every value to float + close (the library's DepthMapReader and "
        "NormalMapReader on 1 and 2 threads; `rcode_depth -r -ff` and `rcode_norm -r -ff`, floats "
        "to /dev/null). "
        "Encode: the same floats to a new file (the library's writers; `rcode_depth -d REF -ff` "
        "and `rcode_norm -ff`). × rcode: rcode's median over this row's; × the limit: this row's "
        "median over the limit's (memcpy of the file's bytes and memset of its floats, the same "
        "sizes, same run). Errors against the floats rcode encoded: relative for finite depths, "
        "degrees for normals. Same as Radiance's: decode, the floats' bytes equal rcode's; "
        "encode, the codes equal rcode's of the same floats.",
        "",
        layer_table(tables[main], res["layers"]),
        "",
        "| layer | W×H | file bytes | what |",
        "|---|---|---|---|",
    ] + [f"| {la['name']} | {la['width']}×{la['height']} | {la['file_bytes']} | {la['source']} |"
         for la in res["layers"]] + [
        "",
        "## Method",
        "",
        "Every figure is made as [tests/bench/README.md](../README.md#method) says: whole calls, "
        "medians and bests over interleaved repetitions, errors against exact values.",
        "",
        "## Inputs",
        "",
        "| input | W×H | file bytes | bytes/px | storage | what |",
        "|---|---|---|---|---|---|",
    ]
    for i in res["inputs"]:
        out.append(f"| {i['name']} | {i['width']}×{i['height']} | {i['file_bytes']} | "
                   f"{i['file_bytes'] / (i['width'] * i['height']):.2f} | {i['storage']} | "
                   f"{i['source']} |")
    if res["skipped"]:
        out += ["", "Corpus files not benchmarked: " + "; ".join(
            f"{s['file']} ({s['why']})" for s in res["skipped"]) + "."]
    for v in m["oiio_runs"]:
        out += ["", f"## Open + close, OpenImageIO {v} (median / best µs)", "",
                open_table(tables[v])]
    for name in tables[main].inputs:
        out += ["", f"## {name}"]
        for v in m["oiio_runs"]:
            within = "" if v == main else f", OIIO {v}"
            out += ["", f"Decode to float RGB{within}:", "", codec_table(tables[v], name, "decode"),
                    "", f"Encode from float RGB{within}:", "",
                    codec_table(tables[v], name, "encode")]
    out += ["", "Plot: `results.png` (median ms per megapixel against the brightest channel's "
            "error; marker at the mean |error|, line up to the max).", ""]
    return "\n".join(out)


def draw_plot(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    colours = {"lib-no-offset": "tab:cyan", "lib": "tab:blue", "plugin": "tab:green",
               "builtin": "tab:red", "pvalue": "tab:gray", "exr-half": "tab:orange",
               "exr-float": "tab:purple"}
    zero = 1e-3  # % where an exact (zero-error) point is drawn on the log axis
    shown = [i for i in res["inputs"] if i["openexr"]] or res["inputs"][:1]
    fig, axes = plt.subplots(2, len(shown), figsize=(max(9.0, 4.6 * len(shown)), 9.0),
                             squeeze=False)
    for col, inp in enumerate(shown):
        for row_i, op in enumerate(("decode", "encode")):
            ax = axes[row_i][col]
            for r in res["rows"]:
                if r["oiio"] not in (res["meta"]["oiio"], None):
                    continue
                if r["input"] != inp["name"] or r["op"] != op or "error" in r or \
                        r.get("err_mean") is None:
                    continue
                x = 1e3 * r["median_s"] / (inp["width"] * inp["height"] / 1e6)
                lo, hi = max(100 * r["err_mean"], zero), max(100 * r["err_max"], zero)
                c = next((v for k, v in colours.items() if r["peer"].startswith(k)), "black")
                marker = "s" if r["threads"] == 2 else ("D" if r["process"] else "o")
                ax.plot([x, x], [lo, hi], color=c, lw=1, alpha=0.6)
                ax.plot(x, lo, marker, color=c, ms=6)
                ax.annotate(f"{r['peer']} {r['threads']}T", (x, lo), fontsize=6.5,
                            xytext=(3, -9), textcoords="offset points")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.xaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))
            ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.axhline(zero, color="k", lw=0.4, ls=":")
            ax.set_title(f"{inp['name']}: {op}", fontsize=9)
            ax.set_xlabel("median ms per Mpixel (log)", fontsize=8)
            ax.set_ylabel(f"brightest-channel rel. error, % (log; {zero:g} = exact)", fontsize=8)
            ax.grid(True, which="both", lw=0.3, alpha=0.5)
            ax.tick_params(labelsize=7)
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=k) for k, c in colours.items()]
    handles += [plt.Line2D([], [], color="k", marker=mk, ls="", label=lab)
                for mk, lab in (("o", "1 thread"), ("s", "2 threads"), ("D", "process"))]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8)
    fig.suptitle(f"Run time against error, {res['meta']['date']}, commit {res['meta']['commit']}",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---- Main ----


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--bench", required=True, help="the radiance-bench executable")
    p.add_argument("--plugin-dir", default="", help="directory of radiance.imageio.so")
    p.add_argument("--oiio", nargs=2, action="append", default=[], metavar=("BENCH", "PLUGIN_DIR"),
                   help="radiance-bench and plugin built for another OIIO: its plugin and builtin "
                        "are timed in a process of their own")
    p.add_argument("--shared", required=True, help="the shared/ folder with corpus/")
    p.add_argument("--work", required=True, help="where inputs and outputs are made")
    p.add_argument("--report", required=True, help="where results.md/.json/.png are written")
    p.add_argument("--quick", action="store_true", help="tiny inputs, short runs (CI)")
    p.add_argument("--repetitions", type=int, help="repetitions of every measurement (9)")
    p.add_argument("--min-time", type=float, help="minimum seconds of each repetition (0.1)")
    p.add_argument("--only", default="", help="comma-separated input names (for development)")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--command", default="", help="the command line to record in the report")
    return p.parse_known_args()


def main():
    args, bench_flags = parse_args()
    rad = check_support.Radiance()
    work, shared, bench = Path(args.work).resolve(), Path(args.shared).resolve(), \
        Path(args.bench).resolve()
    work.mkdir(parents=True, exist_ok=True)
    if not (shared / "corpus").is_dir():
        print(f"bench: no corpus/ in {shared} (give --shared)", file=sys.stderr)
        return 1
    reps = max(2, args.repetitions or (2 if args.quick else 9))  # medians need two
    min_time = args.min_time if args.min_time is not None else (0.001 if args.quick else 0.1)
    for earlier in [work / "out"] + list(work.glob("oiio-*")):  # no earlier run's output is judged
        shutil.rmtree(earlier, ignore_errors=True)
    load_before = os.getloadavg()[0]
    only = set(filter(None, args.only.split(",")))
    inputs, layers, skipped = make_inputs(rad, bench, work, shared, args.quick,
                                          lambda name: not only or name in only)
    print(f"bench: {len(inputs)} inputs, {len(layers)} layers, {reps} repetitions", flush=True)

    tools = layers and reference_tools(shared, work)
    processes, outputs = Processes(rad, work, selected_by(bench_flags), tools).measure(
        inputs + layers, reps)
    manifest = {"work": str(work), "results": str(work / "results-of-bench.json"),
                "checks": True, "threads": [1, 2],
                "inputs": [{"name": i.name, "picture": str(i.picture), "exact": str(i.exact),
                            "width": i.width, "height": i.height, "openexr": i.openexr,
                            "limit": i.limit, "processes": {"pvalue": outputs.get(i.name, {})}}
                           for i in inputs],
                "layers": [{"name": la.name, "kind": la.kind, "file": str(la.file),
                            "exact": str(la.exact), "width": la.width, "height": la.height,
                            "reference_depth": la.reference_depth,
                            "processes": {"rcode": outputs.get(la.name, {})}} for la in layers]}
    gb_flags = [f"--benchmark_repetitions={reps}", "--benchmark_enable_random_interleaving=true",
                f"--benchmark_min_time={min_time}"] + bench_flags
    head = commit()
    oiio, checks, timings, context = run_oiio(bench, args.plugin_dir, work, manifest, gb_flags)
    rows = collect(inputs + layers, checks, timings, processes, oiio, head)
    identity, runs = {oiio: byte_identity(work, inputs)}, [oiio]
    for n, (other_bench, other_plugin) in enumerate(args.oiio):
        # Only what depends on the OIIO: the plugin, and that OIIO's builtin beside it.
        other = dict(manifest, peers=["plugin", "builtin"], layers=[],
                     inputs=[dict(i, processes={}) for i in manifest["inputs"]])
        sub = work / f"oiio-{n + 1}"
        version, checks, timings, _ = run_oiio(Path(other_bench).resolve(), other_plugin, sub,
                                               other, gb_flags)
        rows += collect(inputs, checks, timings, {}, version, head)
        identity[version] = byte_identity(sub, inputs)
        runs.append(version)
    load_after = os.getloadavg()[0]

    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo")
                if ln.startswith("model name")), "")
    res = {
        "meta": {"date": datetime.datetime.now(datetime.timezone.utc).strftime(
                     "%Y-%m-%d %H:%M UTC"),
                 "command": args.command or "tests/bench/bench.py", "commit": head,
                 "oiio": oiio, "oiio_runs": runs, "cpu": cpu,
                 "radiance": rad.run(["rpict", "-version"]).decode().strip(),
                 "cores": os.cpu_count(), "kernel": platform.release(),
                 "load_before": load_before, "load_after": load_after, "quick": args.quick,
                 "repetitions": reps, "min_time": min_time, "google_benchmark": context},
        "targets": [{"op": t.op, "threads": t.threads, "applies": t.applies,
                     "target": target_text(t)} for t in TARGETS],
        "inputs": [{"name": i.name, "kind": i.kind, "source": i.source, "width": i.width,
                    "height": i.height, "file_bytes": i.picture.stat().st_size,
                    "storage": i.storage, "openexr": i.openexr, "limit": i.limit}
                   for i in inputs],
        "layers": [{"name": la.name, "kind": la.kind, "source": la.source, "width": la.width,
                    "height": la.height, "file_bytes": la.file.stat().st_size,
                    "channels": la.channels, "reference_depth": la.reference_depth}
                   for la in layers],
        "skipped": skipped,
        "rows": rows,
    }
    # Each folder as resolved and as given (a message may quote either); the longest first, so a
    # folder inside another (the work folder in the repository) keeps its own name.
    names = {}
    for given, resolved, name in ((args.shared, shared, "shared"), (args.work, work, "work"),
                                  (REPO, REPO, ".")):
        for spelling in (str(resolved), str(Path(given).absolute())):
            names.setdefault(spelling, name)
    res = without_machine_paths(res, dict(sorted(names.items(), key=lambda n: -len(n[0]))))
    res["summary"] = [s for v in runs for s in summary(
        Table(res["rows"], res["inputs"], v), identity[v], v,
        PATHS if v == oiio else {"plugin": PATHS["plugin"]})]
    report = Path(args.report)
    report.mkdir(parents=True, exist_ok=True)
    # One line a row keeps the file readable and a third of the size.
    rows = ",\n".join("  " + json.dumps(r) for r in res["rows"])
    text = json.dumps({**res, "rows": ["ROWS"]}, indent=1).replace('  "ROWS"', rows)
    (report / "results.json").write_text(text + "\n")
    (report / "results.md").write_text(markdown(res))
    if not args.no_plot:
        draw_plot(res, report / "results.png")
    print(f"bench: report in {report}", flush=True)

    problems = [f"{r['op']}/{r['input']}/{r['peer']}/{r['threads']}: {r['error']}"
                for r in res["rows"] if "error" in r and r["peer"] not in MAY_FAIL]
    problems += [f"{k} (OIIO {v}): threads 1 and 2 wrote different bytes"
                 for v, checked in identity.items() for k, same in checked.items() if not same]
    for p in problems:
        print(f"bench: FAILED {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
