#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The benchmark of issue 4: decode, encode and header-only open of Radiance pictures by this
library, its OpenImageIO plugin, OIIO's builtin hdr reader and writer, and Radiance's pvalue, with
OpenEXR half and float as reference points; run time against error, in one interleaved run.

scripts/bench.sh builds and calls this; ctest calls it with --quick as a smoke test. Exit status: 0
when every measurement ran, 1 when one of ours (library, plugin, pvalue, OpenEXR, or a
threads-1-vs-2 byte comparison) failed; without Radiance's programs, check_support.missing (skip, or
fail in strict mode).
"""

import argparse
import datetime
import filecmp
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import bench_jobs  # noqa: E402
from check_support import missing  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--bench", required=True, help="the radiance-bench executable")
    p.add_argument("--plugin-dir", default="", help="directory of radiance.imageio.so")
    p.add_argument("--shared", default="", help="the shared/ folder with corpus/")
    p.add_argument("--work", required=True, help="where inputs and outputs are made")
    p.add_argument("--report", required=True, help="where results.md/.json/.png are written")
    p.add_argument("--quick", action="store_true", help="tiny inputs, one run each (CI)")
    p.add_argument("--rounds", type=int, help="interleaved rounds over all peers (default 3)")
    p.add_argument("--min-runs", type=int, help="timed runs per measurement and round (default 2)")
    p.add_argument("--min-seconds", type=float, help="least timed seconds per measurement")
    p.add_argument("--only", default="", help="comma-separated input names (for development)")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--command", default="", help="the command line to record in the report")
    return p.parse_args()


def shell(args):
    try:
        return subprocess.run(args, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def machine_facts(radiance, plugin_problem):
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    repo = Path(__file__).resolve().parents[2]
    commit = shell(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"])
    dirty = shell(["git", "-C", str(repo), "status", "--porcelain", "--", "lib", "plugin"])
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": cpu, "cores": os.cpu_count(), "kernel": platform.release(),
        "load_before": os.getloadavg()[0],
        "commit": commit + (" (lib/ or plugin/ modified)" if dirty else ""),
        "oiio": shell(["pkg-config", "--modversion", "OpenImageIO"]),
        "radiance": radiance.version(),
        "plugin": "found" if plugin_problem is None else f"not measured: {plugin_problem}",
    }


def peers_for(inp, plugin_ok):
    peers = list(bench_jobs.DECODE_PEERS) + list(bench_jobs.ENCODE_PEERS)
    if inp.openexr_references:
        peers += bench_jobs.EXR_DECODE_PEERS + bench_jobs.EXR_ENCODE_PEERS
    peers += bench_jobs.HEADER_PEERS
    order = {"decode": 0, "encode": 1, "header": 2}
    peers.sort(key=lambda p: order[p.op])  # stable: keeps each list's order within an operation
    return [p for p in peers if plugin_ok or not p.needs_plugin]


def new_record(inp, peer):
    return {"input": inp.name, "op": peer.op, "peer": peer.key, "label": peer.label,
            "path": peer.path, "threads": peer.threads, "process": peer.process,
            "openexr": peer.openexr, "times": [], "rss_peak_kib": None, "rss_extra_kib": None,
            "fields": {}, "error": None}


def merge(record, sample):
    if not sample["ok"]:
        record["error"] = sample["error"]
        return
    record["times"] += sample["times"]
    for key in ("rss_peak_kib", "rss_extra_kib"):
        if sample[key] is not None:
            record[key] = max(record[key] or 0, sample[key])
    # The first round's fields hold the checks (errors, byte comparisons); later rounds only add.
    record["fields"] = {**sample["fields"], **record["fields"]}


def summarized(record):
    """The record with its run times replaced by their count, best and median (seconds)."""
    times = record["times"]
    summary = {k: v for k, v in record.items() if k != "times"}
    summary.update(runs=len(times), best_s=min(times) if times else None,
                   median_s=statistics.median(times) if times else None)
    return summary


def byte_identity(runner, inp, plugin_ok):
    """Threads 1 and 2 must write the same bytes (the library's promise, kept by the plugin)."""
    pairs = [("lib-t1", "lib-t2")] + ([("plugin-t1", "plugin-t2")] if plugin_ok else [])
    result = {}
    for a, b in pairs:
        fa, fb = runner.output_file(inp, "encode", a), runner.output_file(inp, "encode", b)
        result[f"{a} == {b}"] = fa.exists() and fb.exists() and filecmp.cmp(fa, fb, shallow=False)
    return result


def has_matplotlib():
    try:
        import matplotlib  # noqa: F401
        return True
    except ImportError:
        print("bench: no matplotlib in this Python, so no plot (scripts/bench.sh installs it)")
        return False


def main():
    args = parse_args()
    import bench_inputs
    try:
        radiance = bench_inputs.Radiance()
    except ImportError:
        missing("this Python has no pyradiance (Radiance's programs)")
    if not Path(args.bench).is_file():  # checked before anything is made
        print(f"bench: {args.bench} does not exist", file=sys.stderr)
        return 1
    rounds = args.rounds or (1 if args.quick else 3)
    policy = bench_jobs.Policy(
        min_runs=args.min_runs or (1 if args.quick else 2),
        min_seconds=args.min_seconds if args.min_seconds is not None else
        (0.0 if args.quick else 0.3))
    work = Path(args.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    args.bench = str(Path(args.bench).resolve())

    inputs = bench_inputs.make_inputs(radiance, args.bench, work, args.shared, args.quick)
    if args.only:
        wanted = set(args.only.split(","))
        inputs = [i for i in inputs if i.name in wanted]
    runner = bench_jobs.Runner(args.bench, radiance, work, args.plugin_dir, policy)
    plugin_problem = (runner.plugin_problem(inputs[0].picture) if args.plugin_dir
                      else "no plugin directory given")
    plugin_ok = plugin_problem is None
    facts = machine_facts(radiance, plugin_problem)
    print(f"bench: {len(inputs)} inputs, {rounds} rounds, plugin {facts['plugin']}", flush=True)

    plan = [(inp, peers_for(inp, plugin_ok)) for inp in inputs]
    for inp, peers in plan:
        for peer in peers:
            if peer.openexr and peer.op == "decode":
                runner.prepare_openexr(inp, peer)
    records = {(inp.name, p.op, p.key): new_record(inp, p) for inp, peers in plan for p in peers}
    for r in range(rounds):
        for inp, peers in plan:
            for peer in peers:
                record = records[(inp.name, peer.op, peer.key)]
                if record["error"]:
                    continue  # a failure is reported once, not retried every round
                merge(record, runner.measure(peer, inp, verify=(r == 0)))
            print(f"bench: round {r + 1}/{rounds} {inp.name} done", flush=True)

    facts["load_after"] = os.getloadavg()[0]
    results = {
        "meta": dict(facts, command=args.command, quick=args.quick, rounds=rounds,
                     min_runs=policy.min_runs, min_seconds=policy.min_seconds),
        "inputs": [{"name": i.name, "kind": i.kind, "width": i.width, "height": i.height,
                    "file_bytes": i.file_bytes, "description": i.description,
                    "exact_is_radiance_decode": i.exact_is_radiance_decode} for i in inputs],
        "measurements": list(records.values()),
        "byte_identity": {i.name: byte_identity(runner, i, plugin_ok) for i in inputs},
    }
    report = Path(args.report)
    report.mkdir(parents=True, exist_ok=True)
    # Every run time stays in the work directory; the report keeps the summary, small enough to
    # commit.
    (work / "results-with-times.json").write_text(json.dumps(results) + "\n")
    results["measurements"] = [summarized(m) for m in results["measurements"]]
    (report / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    import bench_report
    plot = not args.no_plot and has_matplotlib()
    bench_report.write_report(results, report, plot=plot)
    print(f"bench: report in {report}", flush=True)

    problems = [f"{m['input']} {m['op']} {m['peer']}: {m['error']}"
                for m in records.values()
                if m["error"] and m["path"] not in bench_jobs.MAY_FAIL]
    problems += [f"{name}: {pair} is false" for name, checks in results["byte_identity"].items()
                 for pair, same in checks.items() if not same]
    for p in problems:
        print(f"bench: FAILED {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
