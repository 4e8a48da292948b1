#!/usr/bin/python3
"""Turns Google Benchmark's JSON (results/bench.json) into the Markdown table results/bench.md.

Each closed-loop step is shown as a ratio to its plant's BM_BareStep/<plant> measured in the
same run, so the table says what the plant's passive forces and the controller cost on top of
MuJoCo's own step. Names are BM_<what>/<plant>[/<controller>]; the engine-free loop and the
episodes are the paper's plant (coupled_vdp).
With repetitions, a benchmark's row is its fastest repetition by default: on a shared machine
other work only ever adds time, so the fastest is the least disturbed (--statistic median
gives Google Benchmark's medians instead).
Usage: tools/bench_table.py BENCH_JSON OUT_MD [--statistic min|median] [--sweep SWEEP_JSON]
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

    for b in sorted(runs, key=order):
        name = b["name"]
        if name.startswith("BM_Episode"):
            per_step = b.get("ns_per_step", float("nan"))
            counters = f"{per_step:.0f} ns/step, {b.get('realtime_factor', float('nan')):.0f}× real time"
            lines.append(f"| {name} | {ns(b) / 1e6:.1f} ms per episode | {per_step / ns(bare):.2f} | {counters} |")
            continue
        # each plant's rows over its own bare step (a scene file over its physics file's)
        floor = by_name.get("BM_BareStep/" + plant_of(name), bare)
        ratio = "" if name.startswith("BM_ControllerCompute/") else f"{ns(b) / ns(floor):.2f}"
        lines.append(f"| {name} | {ns(b):.1f} ns | {ratio} | |")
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
    tmp = args.out_md + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.out_md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
