#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The benchmark's smoke test: a quick run of bench.py must make a complete report.

Asserts no time. It asserts that results.json parses and names the commit, OIIO version and load;
that every measurement of every input is there (each peer, each thread count, the limit row, the
OpenEXR references where asked), timed or, for OIIO's builtin only, failed with a message; that our
decoders stay within RGBE's error bound of the exact values (and equal Radiance's decode of the
corpus files); that our encoders write Radiance's own pixels, and the same bytes on one and two
threads; that the render layers (a depth and a normal map rcode_depth and rcode_norm wrote) have
their library (decode on 1 and 2 threads), rcode and limit rows, the library decoding to rcode's
floats and encoding rcode's codes; that every target has a verdict; that results.md has its tables and results.png is a PNG;
and that no committed-style file holds a path of this machine.

    check_report.py BENCH_PY --bench EXE --plugin-dir DIR --shared DIR --work DIR
"""
import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import check_support  # noqa: E402

RADIANCE_BOUND = 0.5 / 128 + 1e-6  # max relative error of the brightest channel, +0.5 decode
NO_OFFSET_BOUND = 1 / 128 + 1e-6
GENERATED = {"render", "noise", "composite", "photo", "flat"}


def expected(inp):
    """(op, peer, threads) of every row the report must have for this input."""
    both = (1, 2)
    rows = [("decode", p, t) for p in ("lib", "plugin", "builtin") for t in both]
    rows += [("decode", "lib-no-offset", 1), ("decode", "pvalue", 1), ("encode", "pvalue", 1)]
    rows += [("encode", p, t) for p in ("lib", "plugin", "builtin") for t in both]
    rows += [("open", p, t) for p in ("lib", "plugin", "builtin") for t in both]
    if inp["openexr"]:
        rows += [(op, f"exr-{kind}-{c}", 1) for op in ("decode", "encode")
                 for kind in ("half", "float") for c in ("none", "zip", "piz")]
    if inp["limit"]:
        rows.append(("limit", "memcpy+memset", 1))
    return rows


LAYER_ROWS = [("decode", "lib", 1), ("decode", "lib", 2), ("encode", "lib", 1),
              ("decode", "rcode", 1), ("encode", "rcode", 1), ("limit", "memcpy+memset", 1)]


def check_layers(res, rows, md):
    problems = []
    kinds = {la["kind"] for la in res.get("layers", [])}
    for kind in ("depth", "normal"):
        if kind not in kinds:
            problems.append(f"no {kind} layer")
    if "## Render layers" not in md:
        problems.append("results.md has no render layer table")
    for la in res.get("layers", []):
        name = la["name"]
        if f"| {name} | decode |" not in md:
            problems.append(f"results.md's layer table has no row for {name}")
        for op, peer, threads in LAYER_ROWS:
            row = rows.get((op, name, peer, threads))
            where = f"{op}/{name}/{peer}/{threads}T"
            if row is None:
                problems.append(f"{where}: missing")
            elif "error" in row:
                problems.append(f"{where}: {row['error']}")
            elif not 0 < row["best_s"] <= row["median_s"]:
                problems.append(f"{where}: best {row['best_s']} and median {row['median_s']}")
            elif (op, peer) == ("decode", "lib") and row.get("same_as_radiance") is not True:
                problems.append(f"{where}: the floats differ from rcode's decode")
            elif op == "encode" and row.get("codes_same_as_radiance") is not True:
                problems.append(f"{where}: the codes differ from Radiance's encode")
    return problems


def main():
    bench_py, args = sys.argv[1], sys.argv[2:]
    check_support.Radiance()  # pyradiance, or skip (a failure in strict mode)
    check_support.require_numpy()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        check_support.missing("matplotlib is not installed for " + sys.executable)
    options = dict(zip(args[::2], args[1::2]))
    check_support.require_corpus(options["--shared"])
    work = Path(options["--work"])
    report = work / "report"
    r = subprocess.run([sys.executable, bench_py, "--quick", "--report", str(report)] + args)
    if r.returncode != 0:
        check_support.fail(f"bench.py --quick exited {r.returncode}")

    problems = []
    text = (report / "results.json").read_text()
    res = json.loads(text)
    for key in ("commit", "oiio", "date", "load_before", "load_after", "radiance"):
        if res["meta"].get(key) in (None, ""):
            problems.append(f"meta has no {key}")
    md = (report / "results.md").read_text()
    for name in ("results.json", "results.md"):
        content = (report / name).read_text()
        # Both spellings: a message quotes a path as it was given, "..", symbolic links and all.
        given = (options["--shared"], work, Path(__file__).parents[2])
        for machine_path in ({str(Path(p).resolve()) for p in given} |
                             {str(Path(p).absolute()) for p in given}):
            if machine_path in content:
                problems.append(f"{name} holds the machine path {machine_path}")
    if not (report / "results.png").read_bytes().startswith(b"\x89PNG"):
        problems.append("results.png is not a PNG")

    rows = {(r["op"], r["input"], r["peer"], r["threads"]): r for r in res["rows"]}
    summary = {(s["input"], s["peer"]): s for s in res["summary"] if s["oiio"] == res["meta"]["oiio"]}
    kinds = {i["kind"] for i in res["inputs"]}
    for kind in ("render", "noise", "flat", "photo", "corpus"):
        if kind not in kinds:
            problems.append(f"no {kind} input")
    for inp in res["inputs"]:
        name = inp["name"]
        if f"## {name}\n" not in md:
            problems.append(f"results.md has no section for {name}")
        for op, peer, threads in expected(inp):
            row = rows.get((op, name, peer, threads))
            where = f"{op}/{name}/{peer}/{threads}T"
            if row is None:
                problems.append(f"{where}: missing")
            elif "error" in row:
                if peer != "builtin" or not row["error"]:
                    problems.append(f"{where}: {row['error']}")
            elif not 0 < row["best_s"] <= row["median_s"]:
                problems.append(f"{where}: best {row['best_s']} and median {row['median_s']}")
            elif op == "decode" and peer in ("lib", "plugin", "lib-no-offset", "pvalue"):
                bound = RADIANCE_BOUND if peer != "lib-no-offset" else NO_OFFSET_BOUND
                if inp["kind"] == "corpus" and peer != "lib-no-offset":
                    bound = 0  # the reference is Radiance's own decode of the file
                if not row["err_max"] <= bound:
                    problems.append(f"{where}: error {row['err_max']} beyond {bound}")
            elif op == "encode" and peer in ("lib", "plugin", "pvalue") and \
                    inp["kind"] in GENERATED:
                if row.get("pixels_differing_from_reference") != 0:
                    problems.append(f"{where}: pixels differ from Radiance's file")
                if peer == "pvalue" and inp["kind"] != "flat" and \
                        row.get("records_identical_to_reference") is not True:
                    problems.append(f"{where}: Radiance's encoder differs from its own file")
        for peer in ("lib", "plugin"):
            s = summary.get((name, peer))
            if s is None:
                problems.append(f"summary has no {name}/{peer}")
                continue
            if s["threads_1_2_identical"] is not True:
                problems.append(f"{name}/{peer}: one and two threads wrote different bytes")
            if not s["targets"]:
                problems.append(f"{name}/{peer}: no target judged")
            if f"| {name} |" not in md:
                problems.append(f"results.md's summary has no row for {name}")
    problems += check_layers(res, rows, md)
    for p in problems:
        print("FAIL: " + p)
    if problems:
        return 1
    print(f"bench report complete: {len(res['inputs'])} inputs, {len(res['layers'])} layers, "
          f"{len(res['rows'])} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
