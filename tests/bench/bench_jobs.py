# SPDX-License-Identifier: Apache-2.0
"""The peers the benchmark compares, and how one measurement of one peer on one input is run.

Every measurement is its own child process, so its peak memory is its own: radiance-bench reports
its resident-set high-water mark right after the timed runs (before it loads anything to check the
result), and whole programs (pvalue) are timed and measured from outside by radiance-bench-spawn.
"""

import json
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Peer:
    key: str            # unique within its operation, e.g. "lib-t2"
    label: str          # as the report shows it
    op: str             # "decode", "encode" or "header"
    path: str           # radiance-bench --path, or "pvalue" for Radiance's program
    threads: int = 1
    compression: str = ""   # OpenEXR references only
    half: bool = False      # OpenEXR references only
    needs_plugin: bool = False

    @property
    def process(self):
        return self.path == "pvalue"

    @property
    def openexr(self):
        return self.path == "oiio:openexr"

    @property
    def exr_variant(self):
        return f"{'half' if self.half else 'float'}-{self.compression}"


def _exr_peers(op):
    return [Peer(f"exr-{'half' if half else 'float'}-{c}",
                 f"OpenEXR {'half' if half else 'float'} {c} (OIIO)", op, "oiio:openexr",
                 compression=c, half=half)
            for half in (True, False) for c in ("none", "zip", "piz")]


DECODE_PEERS = [
    Peer("lib-t1", "library", "decode", "lib", 1),
    Peer("lib-t2", "library", "decode", "lib", 2),
    Peer("lib-no-offset-t1", "library, no-offset decode", "decode", "lib-no-offset", 1),
    Peer("plugin-t1", "plugin via OIIO", "decode", "oiio:radiance", 1, needs_plugin=True),
    Peer("plugin-t2", "plugin via OIIO", "decode", "oiio:radiance", 2, needs_plugin=True),
    Peer("oiio-hdr-t1", "OIIO builtin hdr", "decode", "oiio:hdr", 1),
    Peer("pvalue", "pvalue -h -H -df [process]", "decode", "pvalue", 1),
]
ENCODE_PEERS = [
    Peer("lib-t1", "library", "encode", "lib", 1),
    Peer("lib-t2", "library", "encode", "lib", 2),
    Peer("plugin-t1", "plugin via OIIO", "encode", "oiio:radiance", 1, needs_plugin=True),
    Peer("plugin-t2", "plugin via OIIO", "encode", "oiio:radiance", 2, needs_plugin=True),
    Peer("oiio-hdr-t1", "OIIO builtin hdr", "encode", "oiio:hdr", 1),
    Peer("pvalue", "pvalue -r -df [process]", "encode", "pvalue", 1),
]
HEADER_PEERS = [
    Peer("lib", "library", "header", "lib"),
    Peer("plugin", "plugin via OIIO", "header", "oiio:radiance", needs_plugin=True),
    Peer("oiio-hdr", "OIIO builtin hdr", "header", "oiio:hdr"),
]
EXR_DECODE_PEERS = _exr_peers("decode")
EXR_ENCODE_PEERS = _exr_peers("encode")

# Peers whose failure is a finding about someone else's code rather than a broken benchmark.
MAY_FAIL = {"oiio:hdr"}


@dataclass
class Policy:
    min_runs: int
    min_seconds: float
    max_process_runs: int = 50


def run_child(argv, env, stdout_path=None):
    """Run argv; return (exit status, stdout text, stderr text). With stdout_path, standard output
    goes to that file instead."""
    argv = [str(a) for a in argv]
    if stdout_path:
        with open(stdout_path, "wb") as out:
            r = subprocess.run(argv, stdout=out, stderr=subprocess.PIPE, env=env)
        return r.returncode, "", r.stderr.decode(errors="replace")
    r = subprocess.run(argv, capture_output=True, env=env)
    return r.returncode, r.stdout.decode(), r.stderr.decode(errors="replace")


class Runner:
    def __init__(self, bench, radiance, work, plugin_dir, policy):
        self.bench = str(bench)
        self.spawn = str(Path(bench).parent / "radiance-bench-spawn")
        self.rad = radiance
        self.out = Path(work) / "out"
        self.policy = policy
        self.env = dict(os.environ)
        if plugin_dir:
            self.env["OIIO_LIBRARY_PATH"] = str(plugin_dir)

    def output_file(self, inp, op, key, ext="hdr"):
        """Where a measurement writes: one file per input, operation and peer."""
        d = self.out / inp.name
        d.mkdir(parents=True, exist_ok=True)
        return d / f"{op}-{key}.{ext}"

    def encoded_file(self, inp, peer):
        return self.output_file(inp, peer.op, peer.key, "exr" if peer.openexr else "hdr")

    def plugin_problem(self, picture):
        """None when OIIO finds the plugin, else why not."""
        code, text, err = run_child(
            [self.bench, "header", "--path", "oiio:radiance", "--input", picture,
             "--min-runs", 1, "--min-seconds", 0], self.env)
        if code == 0:
            return None
        try:
            return json.loads(text)["error"]
        except (ValueError, KeyError):
            return (err or text).strip() or f"exit status {code}"

    def prepare_openexr(self, inp, peer):
        """The OpenEXR file the decode reference reads: written once, untimed."""
        path = self.out / inp.name / f"reference-{peer.exr_variant}.exr"
        path.parent.mkdir(parents=True, exist_ok=True)
        args = [self.bench, "encode", "--path", "oiio:openexr", "--compression", peer.compression,
                "--exact", inp.exact, "--width", inp.width, "--height", inp.height,
                "--output", path, "--min-runs", 1, "--min-seconds", 0]
        if peer.half:
            args.append("--half")
        code, text, err = run_child(args, self.env)
        if code != 0:
            raise RuntimeError(f"cannot write {path}: {text or err}")
        inp.openexr_files[peer.exr_variant] = path

    def measure(self, peer, inp, verify):
        """One sample set: {"ok", "times", "rss_peak_kib", "rss_extra_kib", "fields", "error"}."""
        if peer.process:
            return self._measure_process(peer, inp, verify)
        return self._measure_bench(peer, inp, verify)

    def _policy_args(self):
        return ["--min-runs", self.policy.min_runs, "--min-seconds", self.policy.min_seconds]

    def _measure_bench(self, peer, inp, verify):
        args = [self.bench, peer.op, "--path", peer.path, "--threads", peer.threads]
        if peer.op == "decode":
            source = inp.openexr_files[peer.exr_variant] if peer.openexr else inp.picture
            args += ["--input", source] + (["--exact", inp.exact] if verify else [])
        elif peer.op == "encode":
            args += ["--exact", inp.exact, "--width", inp.width, "--height", inp.height,
                     "--output", self.encoded_file(inp, peer)]
            if peer.openexr:
                args += ["--compression", peer.compression] + (["--half"] if peer.half else [])
            else:
                args += ["--reference", inp.picture]
            if not verify:
                args.append("--no-verify")
        else:
            args += ["--input", inp.picture]
        code, text, err = run_child(args + self._policy_args(), self.env)
        try:
            fields = json.loads(text)
        except ValueError:
            return {"ok": False, "error": f"exit status {code}: {err.strip() or text.strip()}"}
        if not fields.get("ok"):
            return {"ok": False, "error": fields.get("error", f"exit status {code}")}
        if code != 0:  # e.g. a sanitizer's report at exit, after the measurement itself passed
            return {"ok": False, "error": f"exit status {code}: {err.strip()[-300:]}"}
        return {"ok": True, "times": fields.pop("times"), "rss_peak_kib": fields["rss_peak_kib"],
                "rss_extra_kib": fields["rss_peak_kib"] - fields["rss_start_kib"],
                "fields": fields}

    def _process_argv(self, peer, inp):
        if peer.op == "decode":
            return [self.rad.tool("pvalue"), "-h", "-H", "-df", inp.picture], os.devnull
        return ([self.rad.tool("pvalue"), "-r", "-h", "-H", "-df", "-y", inp.height,
                 "+x", inp.width, inp.exact], self.encoded_file(inp, peer))

    def _measure_process(self, peer, inp, verify):
        argv, target = self._process_argv(peer, inp)
        times, peak = [], 0
        while len(times) < self.policy.max_process_runs and (
                len(times) < self.policy.min_runs or sum(times) < self.policy.min_seconds):
            code, text, err = run_child([self.spawn, "--stdout", target] + argv, self.env)
            if code != 0:
                return {"ok": False, "error": f"pvalue exit status {code}: {err.strip()}"}
            run = json.loads(text)
            times.append(run["seconds"])
            peak = max(peak, run["rss_peak_kib"])
        fields = {} if target == os.devnull else {"output_bytes": Path(target).stat().st_size}
        result = {"ok": True, "times": times, "rss_peak_kib": peak, "rss_extra_kib": None,
                  "fields": fields}
        if verify:
            check = self._check_process_output(peer, inp, argv)
            if not check.get("ok"):
                return {"ok": False, "error": check.get("error", "check failed")}
            result["fields"].update(check)
        return result

    def _check_process_output(self, peer, inp, argv):
        common = [self.bench, "check", "--exact", inp.exact, "--width", inp.width,
                  "--height", inp.height]
        if peer.op == "decode":
            decoded = self.output_file(inp, peer.op, peer.key, "f32")
            run_child(argv, self.env, stdout_path=decoded)
            args = common + ["--decoded", decoded]
        else:
            args = common + ["--picture", self.encoded_file(inp, peer), "--reference", inp.picture]
        _, text, err = run_child(args, self.env)
        if peer.op == "decode":
            decoded.unlink()
        try:
            return json.loads(text)
        except ValueError:
            return {"ok": False, "error": err.strip() or text.strip()}
