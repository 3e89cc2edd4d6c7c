# SPDX-License-Identifier: Apache-2.0
"""results.json -> results.md (tables) and results.png (run time against error).

Also runnable alone, to redraw a report from a results.json:
    python3 tests/bench/bench_report.py tests/bench/report/results.json
"""

import json
import sys
from pathlib import Path

BUILTIN = {"decode": "oiio-hdr-t1", "encode": "oiio-hdr-t1", "header": "oiio-hdr"}
PVALUE = "pvalue"
LIB = {"decode": "lib-t1", "encode": "lib-t1", "header": "lib"}

EXACT_DEFINITION = """\
**Exact values.** Every generated input is an RGBE file written by Radiance's own encoder (`pvalue
-r -df`) from a float32 RGB raster, and that raster is the exact value set the errors are measured
against: rpict renders (`tests/bench/scene`, `-ab 0`) decoded with Radiance's +0.5 decode and
scaled by pi/4 so the values fall between RGBE steps; noise of independent log-uniform channels in
1e-2..1e2; the composite of two 4K renders; the OpenEXR photos with negative and non-finite values
set to 0 (their source is half data, so OpenEXR half stores them exactly). Encoders are given that
raster; their output is decoded with the library's Radiance (+0.5) decode for the error columns,
and compared with Radiance's file ("same as Radiance's": the RGBE pixels, then the RLE records
after the header byte for byte; for a real file the comparison is with the file itself, whatever
wrote it). For the real corpus files the true values are unknown: the reference there is Radiance's
decode of the file (pvalue), so their error columns are differences from Radiance.

**Error** is the relative error of each pixel's brightest exact channel, (decoded - exact) / exact,
over all non-black pixels: max |.|, mean |.|, and the mean signed value (bias; negative = darker).
RGBE bounds it at 0.39% with Radiance's +0.5 decode and 0.78% without.

**Throughput**: Mpx/s is pixels per second; MB/s is compressed bytes per second, read (decode) or
written (encode), 10^6 bytes. **Speed ratios** are the peer's best time divided by this row's best
time (above 1 = this row is faster), measured in the same run on the same file. Times cover open,
decode or encode, and close; the output buffer is allocated and written before timing (first-touch
page faults excluded); the input file is in the page cache; encoders write a new file (the
previous run's output is removed, untimed, so ext4's truncation of it is not counted). [process] rows time a whole Radiance
program (start-up, file I/O and, for pvalue decode, writing binary floats to /dev/null). **Peak
RSS** is the measuring process's resident-set high-water mark (VmHWM; for radiance-bench it
includes ~120 MB of OpenImageIO's shared libraries, and the caller's float buffer; a process's
figure comes from wait4 in a small launcher and includes that launcher's ~2 MB); **extra** is what
the measured path added on top of the process as it stood just before (a memory-mapped input
counts, since its pages are resident)."""


def fmt(value, digits=3):
    if value is None:
        return "–"
    if value == 0:
        return "0"
    if abs(value) >= 10 ** digits:
        return f"{value:.0f}"
    return f"{value:.{digits}g}"


def pct(value):
    return "–" if value is None else f"{100 * value:.3f}"


class Results:
    def __init__(self, data):
        self.data = data
        self.meta = data["meta"]
        self.inputs = {i["name"]: i for i in data["inputs"]}
        self.by_key = {(m["input"], m["op"], m["peer"]): m for m in data["measurements"]}

    def rows(self, name, op):
        return [m for m in self.data["measurements"] if m["input"] == name and m["op"] == op]

    def best(self, name, op, peer):
        m = self.by_key.get((name, op, peer))
        return m["best_s"] if m and not m["error"] else None

    def ratio(self, name, op, peer, row):
        other = self.best(name, op, peer)
        mine = row["best_s"] if not row["error"] else None
        return other / mine if other and mine else None


def throughput(inp, row, op):
    t = row["best_s"]
    if not t or row["error"]:
        return None, None
    mpx = inp["width"] * inp["height"] / 1e6
    nbytes = row["fields"].get("input_bytes" if op == "decode" else "output_bytes")
    if op == "decode" and row["process"]:
        nbytes = inp["file_bytes"]
    return mpx / t, (nbytes / 1e6 / t if nbytes else None)


def mib(kib):
    return "–" if kib is None else f"{kib / 1024:.0f}"


def same_as_radiance(fields):
    """Whether an encoder wrote what Radiance's encoder wrote: pixels, then the RLE records."""
    differing = fields.get("pixels_differing_from_reference")
    if differing is None:
        return "–"
    if differing:
        return f"{differing} px differ"
    records = fields.get("records_identical_to_reference")
    if records is None:
        return "pixels yes"
    return "pixels and RLE bytes" if records else "pixels yes, RLE differs"


def codec_table(res, name, op):
    inp = res.inputs[name]
    head = ("| path | thr | best ms | median ms | Mpx/s | MB/s | × builtin | × pvalue | × lib t1 "
            "| peak RSS MiB | extra MiB | max err % | mean err % | bias % |")
    if op == "encode":
        head += " bytes | same as Radiance's |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for row in res.rows(name, op):
        label = row["label"]
        if row["error"]:
            lines.append(f"| {label} | {row['threads']} | fails: {row['error'][:90]} |")
            continue
        f = row["fields"]
        mpxs, mbs = throughput(inp, row, op)
        cells = [label, str(row["threads"]), fmt(1e3 * row["best_s"]),
                 fmt(1e3 * row["median_s"]), fmt(mpxs), fmt(mbs),
                 fmt(res.ratio(name, op, BUILTIN[op], row)), fmt(res.ratio(name, op, PVALUE, row)),
                 fmt(res.ratio(name, op, LIB[op], row)),
                 mib(row["rss_peak_kib"]), mib(row["rss_extra_kib"]),
                 pct(f.get("err_max")), pct(f.get("err_mean")), pct(f.get("err_bias"))]
        if op == "encode":
            cells += [str(f.get("output_bytes", "–")), same_as_radiance(f)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def targets_table(res):
    lines = ["| input | Mpx | decode lib t1 | lib t2 | plugin t1 | plugin t2 | encode lib t1 "
             "| lib t2 | plugin t1 | plugin t2 | t1/t2 bytes identical |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, inp in res.inputs.items():
        if inp["kind"] == "real":
            continue
        cells = [name, f"{inp['width'] * inp['height'] / 1e6:.2f}"]
        for op in ("decode", "encode"):
            for peer in ("lib-t1", "lib-t2", "plugin-t1", "plugin-t2"):
                row = res.by_key.get((name, op, peer))
                r = res.ratio(name, op, BUILTIN[op], row) if row else None
                cells.append("–" if r is None else f"{r:.2f}×")
        ident = res.data["byte_identity"].get(name, {})
        cells.append(", ".join(f"{k.split(' ')[0].split('-')[0]}: {'yes' if v else 'NO'}"
                               for k, v in ident.items()) or "–")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def header_table(res):
    peers = ["lib", "plugin", "oiio-hdr"]
    lines = ["| input | file MB | library µs (best/median) | plugin µs | OIIO builtin µs |",
             "|---|---|---|---|---|"]
    for name, inp in res.inputs.items():
        cells = [name, f"{inp['file_bytes'] / 1e6:.3g}"]
        for peer in peers:
            m = res.by_key.get((name, "header", peer))
            if not m:
                cells.append("–")
            elif m["error"]:
                cells.append("fails")
            else:
                cells.append(f"{1e6 * m['best_s']:.1f} / {1e6 * m['median_s']:.1f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def real_table(res, op):
    peers = [p for p in ("lib-t1", "lib-t2", "lib-no-offset-t1", "plugin-t1", "plugin-t2",
                         "oiio-hdr-t1", "pvalue") if op == "decode" or "no-offset" not in p]
    lines = ["| file | W×H | " + " | ".join(f"{p} µs" for p in peers) +
             " | lib t1 × builtin | builtin max err % |",
             "|" + "---|" * (len(peers) + 4)]
    for name, inp in res.inputs.items():
        if inp["kind"] != "real":
            continue
        cells = [name.removeprefix("real_"), f"{inp['width']}×{inp['height']}"]
        for peer in peers:
            m = res.by_key.get((name, op, peer))
            if not m:
                cells.append("–")
            elif m["error"]:
                cells.append("fails")
            else:
                cells.append(f"{1e6 * m['best_s']:.0f}")
        lib = res.by_key.get((name, op, "lib-t1"))
        cells.append(fmt(res.ratio(name, op, BUILTIN[op], lib)) if lib else "–")
        builtin = res.by_key.get((name, op, BUILTIN[op]))
        cells.append(pct(builtin["fields"].get("err_max"))
                     if builtin and not builtin["error"] else "–")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def markdown(res):
    m = res.meta
    out = [
        "# Benchmark: Radiance picture decode, encode and header open",
        "",
        f"Command: `{m.get('command') or 'scripts/bench.sh'}`  ",
        f"Date: {m['date']}; commit {m['commit']}  ",
        f"Machine: {m['cpu']}, {m['cores']} cores, Linux {m['kernel']}; load average "
        f"{m['load_before']:.2f} before, {m['load_after']:.2f} after (other jobs share the cores, "
        f"so absolute times are noisy; ratios come from one interleaved run)  ",
        f"OpenImageIO {m['oiio']}; {m['radiance']}; plugin: {m['plugin']}  ",
        f"Method: {m['rounds']} interleaved rounds over all peers; each measurement is a fresh "
        f"process doing one untimed warm-up run, then at least {m['min_runs']} timed runs and "
        f"{m['min_seconds']} s; best and median over all rounds." +
        (" **Quick mode: tiny inputs, one run; the numbers mean nothing.**" if m["quick"] else ""),
        "",
        EXACT_DEFINITION,
        "",
        "## Targets of issue 4: speed against OIIO's builtin hdr (same run, same files)",
        "",
        targets_table(res),
        "",
        "## Inputs",
        "",
        "| input | W×H | file bytes | bytes/px | what |",
        "|---|---|---|---|---|",
    ]
    for name, i in res.inputs.items():
        out.append(f"| {name} | {i['width']}×{i['height']} | {i['file_bytes']} | "
                   f"{i['file_bytes'] / (i['width'] * i['height']):.2f} | {i['description']} |")
    for name, inp in res.inputs.items():
        if inp["kind"] == "real":
            continue
        out += ["", f"## {name}", "", "Decode to float RGB:", "", codec_table(res, name, "decode"),
                "", "Encode from float RGB:", "", codec_table(res, name, "encode")]
    out += ["", "## Header-only open (what iinfo does)", "", header_table(res)]
    if any(i["kind"] == "real" for i in res.inputs.values()):
        out += ["", "## Real files (shared/corpus/real): decode, best µs", "",
                real_table(res, "decode"), "", "## Real files: encode, best µs", "",
                real_table(res, "encode")]
    out += ["", "Plot: `results.png` (run time per megapixel against error of the brightest "
            "channel; marker at the mean |error|, line up to the max).", ""]
    return "\n".join(out)


STYLE = {  # path prefix -> colour
    "lib-no-offset": "tab:cyan", "lib": "tab:blue", "plugin": "tab:green",
    "oiio-hdr": "tab:red", "pvalue": "tab:gray", "exr-half": "tab:orange",
    "exr-float": "tab:purple",
}
ZERO_ERROR = 1e-3  # % where an exact (zero-error) point is drawn on the log axis


def colour(peer):
    for prefix, c in STYLE.items():
        if peer.startswith(prefix):
            return c
    return "black"


def draw_plot(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    names = [n for n, i in res.inputs.items() if i["kind"] != "real"]
    shown = [n for n in names if any(m["openexr"] for m in res.rows(n, "decode"))] or names[:1]
    fig, axes = plt.subplots(2, len(shown), figsize=(max(9.0, 4.6 * len(shown)), 9.0),
                             squeeze=False)
    for col, name in enumerate(shown):
        inp = res.inputs[name]
        mpx = inp["width"] * inp["height"] / 1e6
        for row_i, op in enumerate(("decode", "encode")):
            ax = axes[row_i][col]
            for m in res.rows(name, op):
                f = m["fields"]
                if m["error"] or not m["runs"] or f.get("err_mean") is None:
                    continue
                x = 1e3 * m["best_s"] / mpx
                lo = max(f["err_mean"] * 100, ZERO_ERROR)
                hi = max(f["err_max"] * 100, ZERO_ERROR)
                marker = "s" if m["threads"] == 2 else ("D" if m["process"] else "o")
                ax.plot([x, x], [lo, hi], color=colour(m["peer"]), lw=1, alpha=0.6)
                ax.plot(x, lo, marker, color=colour(m["peer"]), ms=6)
                ax.annotate(m["peer"], (x, lo), fontsize=6.5, xytext=(3, -9),
                            textcoords="offset points")
            ax.set_xscale("log")
            ax.set_yscale("log")
            # Plain numbers at 1-2-5 steps: the default labels every minor tick on short spans.
            ax.xaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))
            ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.axhline(ZERO_ERROR, color="k", lw=0.4, ls=":")
            ax.set_title(f"{name}: {op}", fontsize=9)
            ax.set_xlabel("best ms per Mpixel (log)", fontsize=8)
            ax.set_ylabel(f"brightest-channel rel. error, % (log; {ZERO_ERROR:g} = exact)",
                          fontsize=8)
            ax.grid(True, which="both", lw=0.3, alpha=0.5)
            ax.tick_params(labelsize=7)
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=k) for k, c in STYLE.items()]
    handles += [plt.Line2D([], [], color="k", marker=mk, ls="", label=lab)
                for mk, lab in (("o", "1 thread"), ("s", "2 threads"), ("D", "process"))]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8)
    fig.suptitle(f"Run time against error, {res.meta['date']}, {res.meta['cores']} cores\n"
                 "marker = mean |error|, line up to max error", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(data, directory, plot=True):
    directory = Path(directory)
    res = Results(data)
    (directory / "results.md").write_text(markdown(res))
    if plot:
        draw_plot(res, directory / "results.png")


if __name__ == "__main__":
    results_json = Path(sys.argv[1])
    write_report(json.loads(results_json.read_text()), results_json.parent)
