#!/usr/bin/python3
"""Turns Google Benchmark's JSON (results/bench.json) into the Markdown table results/bench.md.

Each closed-loop step is shown as a ratio to its plant's BM_BareStep/<plant> measured in the
same run, so the table says what the plant's passive forces and the controller cost on top of
MuJoCo's own step. Names are BM_<what>/<plant>[/<controller>]; the engine-free loop and the
episodes are the paper's plant (coupled_vdp).
With repetitions, a benchmark's row is its fastest repetition by default: on a shared machine
other work only ever adds time, so the fastest is the least disturbed (--statistic median
gives Google Benchmark's medians instead).
With --figure STEM, the same ratios are also drawn as one figure, STEM.{png,svg}: a
benchmark per row, its ratio on a log axis, a colour and marker per plant.
Usage: tools/bench_table.py BENCH_JSON OUT_MD [--statistic min|median] [--sweep SWEEP_JSON]
       [--figure STEM]
"""
import argparse
import json
import os
import sys


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench_json", help="Google Benchmark JSON output")
    parser.add_argument("out_md", help="Markdown table to write")
    parser.add_argument("--sweep", help="sweep_bench's JSON: adds the sweep table")
    parser.add_argument("--figure", metavar="STEM",
                        help="also draw the ratios as STEM.png and STEM.svg")
    parser.add_argument("--statistic", choices=["min", "median"], default="min",
                        help="which repetition a row shows: the fastest (default) or the median")
    args = parser.parse_args()
    try:
        with open(args.bench_json, encoding="utf-8") as f:
            data = json.load(f)
        singles = [b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
        medians = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
        repetitions = max((b.get("repetitions", 1) for b in singles), default=1)
        if args.statistic == "median" and medians:
            runs, how = medians, f"medians of {repetitions} repetitions"
        else:
            fastest = {}
            for b in singles:
                name = b.get("run_name", b["name"])
                if name not in fastest or b["real_time"] < fastest[name]["real_time"]:
                    fastest[name] = b
            runs = list(fastest.values())
            how = f"fastest of {repetitions} repetitions" if repetitions > 1 else "single runs"
        for b in runs:
            b["name"] = b.get("run_name", b["name"])
    except (OSError, ValueError, KeyError) as e:
        print(f"bench_table: error: {args.bench_json}: {e}", file=sys.stderr)
        return 2
    by_name = {b["name"]: b for b in runs}
    bare = by_name.get("BM_BareStep/coupled_vdp")
    if bare is None:
        print(f"bench_table: error: {args.bench_json}: no BM_BareStep/coupled_vdp",
              file=sys.stderr)
        return 2
    plants = sorted((n.split("/", 1)[1] for n in by_name
                     if n.startswith("BM_BareStep/") and not n.endswith("_scene")),
                    key=lambda p: (p != "coupled_vdp", p))  # the paper's plant first

    def plant_of(name):
        """The plant a benchmark runs on: its second name segment, else the paper's."""
        parts = name.split("/")
        plant = parts[1].removesuffix("_scene") if len(parts) > 1 else ""
        return plant if plant in plants else "coupled_vdp"

    def ns(b):
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        return b["real_time"] * scale

    ctx = data.get("context", {})
    lines = [
        f"Measured on {ctx.get('host_name', '?')} ({ctx.get('num_cpus', '?')} CPUs, "
        f"{ctx.get('mhz_per_cpu', '?')} MHz), {ctx.get('date', '')}; ratios are to "
        f"the bare step of the same plant in the same run (BM_BareStep/<plant>) ({how}).",
        "",
        "| benchmark | time per item | ratio to the plant's bare step | counters |",
        "|---|---:|---:|---|",
    ]
    # A fixed order (repetitions are interleaved at random, so the JSON's is not):
    # the floors, the closed loops, the controllers alone, the episodes.
    groups = ["BM_BareStep", "BM_PlantStep", "BM_ClosedLoopStep/", "BM_ClosedLoopStep_NoEngine/",
              "BM_ControllerCompute/", "BM_Episode/", "BM_Episode_NoTrace/"]

    def order(b):
        name = b["name"]
        group = max((i for i, g in enumerate(groups) if name.startswith(g)), default=len(groups))
        plant = plant_of(name)
        return (group, plants.index(plant) if plant in plants else 0, name)

    ratios = []  # (benchmark, plant, ratio) for the figure, in the table's order
    for b in sorted(runs, key=order):
        name = b["name"]
        if name.startswith("BM_Episode"):
            per_step = b.get("ns_per_step", float("nan"))
            counters = f"{per_step:.0f} ns/step, {b.get('realtime_factor', float('nan')):.0f}× real time"
            lines.append(f"| {name} | {ns(b) / 1e6:.1f} ms per episode | {per_step / ns(bare):.2f} | {counters} |")
            ratios.append((name, "coupled_vdp", per_step / ns(bare)))
            continue
        # each plant's rows over its own bare step (a scene file over its physics file's)
        floor = by_name.get("BM_BareStep/" + plant_of(name), bare)
        ratio = "" if name.startswith("BM_ControllerCompute/") else f"{ns(b) / ns(floor):.2f}"
        lines.append(f"| {name} | {ns(b):.1f} ns | {ratio} | |")
        if ratio:
            ratios.append((name, plant_of(name), ns(b) / ns(floor)))
    if args.sweep:
        try:
            with open(args.sweep, encoding="utf-8") as f:
                sweep = json.load(f)["benchmarks"]
        except (OSError, ValueError, KeyError) as e:
            print(f"bench_table: error: {args.sweep}: {e}", file=sys.stderr)
            return 2
        medians = [b for b in sweep if b.get("aggregate_name") == "median"] or \
                  [b for b in sweep if b.get("run_type", "iteration") == "iteration"]
        rows = {b.get("run_name", b["name"]).split("/iterations")[0]: b for b in medians}
        one, two = rows.get("BM_Sweep/jobs:1"), rows.get("BM_Sweep/jobs:2")
        lines += ["", "Sweep machinery (bench/sweep_bench.cc: 56 runs of 1.5 s into a fresh "
                  "SQLite store; overhead = wall × threads / Σ episodes' wall − 1):", "",
                  "| benchmark | wall per sweep | runs/s | cycles/s | overhead |",
                  "|---|---:|---:|---:|---:|"]
        for name, b in rows.items():
            lines.append(f"| {name} | {ns(b) / 1e6:.0f} ms | {b['runs_per_s']:.1f} | "
                         f"{b['cycles_per_s']:.3g} | {100 * b['overhead']:.1f} % |")
        if one and two:
            lines += ["", f"Scaling from 1 to 2 threads: {ns(one) / ns(two):.2f}×."]
    if args.figure:
        draw_ratios(ratios, plants, args.figure, how)
    tmp = args.out_md + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.out_md)
    return 0


def draw_ratios(ratios, plants, stem, how):
    """One row per benchmark (the table's order, top to bottom), its ratio to the plant's
    bare step on a log axis; a colour and marker per plant. Written under temporary names."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker as ticker
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    markers = ["o", "s", "^", "D", "v", "P"]
    fig, ax = plt.subplots(figsize=(8.5, 0.9 + 0.17 * len(ratios)))
    y = list(range(len(ratios)))[::-1]
    seen = set()
    for (name, plant, ratio), yi in zip(ratios, y):
        k = plants.index(plant) if plant in plants else 0
        label = None if plant in seen else plant
        seen.add(plant)
        ax.plot([1, ratio], [yi, yi], color=colours[k % len(colours)], linewidth=0.8, alpha=0.5)
        ax.plot([ratio], [yi], marker=markers[k % len(markers)], linestyle="none",
                color=colours[k % len(colours)], markersize=5, label=label)
    ax.set_yticks(y, [name for name, _, _ in ratios], fontsize=7)
    ax.set_xscale("log")
    plain = ticker.FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    ax.xaxis.set_minor_formatter(ticker.FuncFormatter(
        lambda v, _: f"{v:g}" if f"{v:g}"[0] in "25" else ""))
    ax.tick_params(axis="x", which="both", labelsize=7)
    ax.axvline(1, color="black", linewidth=0.8)
    ax.set_ylim(-0.8, len(ratios) - 0.2)
    ax.set_xlabel("time per step ÷ the plant's bare MuJoCo step (same run)")
    ax.set_title(f"Run time over each plant's bare step ({how})", fontsize=9)
    ax.grid(True, axis="x", which="both", alpha=0.3)
    ax.legend(title="plant", fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    for ext in ("png", "svg"):
        tmp = f"{stem}.tmp.{ext}"
        fig.savefig(tmp, format=ext, dpi=110, bbox_inches="tight")
        os.replace(tmp, f"{stem}.{ext}")
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
