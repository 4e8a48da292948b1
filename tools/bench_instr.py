#!/usr/bin/python3
"""make bench-instr: instruction counts per control cycle under Callgrind (issue 16).

Runs build/bin/instr_bench once per case under `valgrind --tool=callgrind
--collect-atstart=no` (only the measured loop of CYCLES cycles is collected), and writes
OUT_DIR/bench-instr.json and OUT_DIR/bench-instr.md: instructions per cycle, the ratio to the
bare step, and for two cases a second run's deviation (instruction counts do not wobble as
wall-clock times do).
The controllers come from `rfptbench describe --json` (the rfptbench next to INSTR_BENCH,
unless --rfptbench or --describe says otherwise).
Usage: tools/bench_instr.py INSTR_BENCH OUT_DIR [--cycles N]
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import rfpt_describe

REPEATED = ["bare", "closed/rfpt-maidcr"]


def all_cases(controllers):
    """Every case: the engine alone, each controller's closed loop, one loop with each trace
    format (trace.csv, trace.h5)."""
    return (["bare", "bare_scene", "plant"] + [f"closed/{c}" for c in controllers] +
            ["trace/rfpt-maidcr", "trace_hdf5/rfpt-maidcr"])


def count(binary, case, cycles, work):
    out = os.path.join(work, "callgrind.out")
    cmd = ["valgrind", "--tool=callgrind", "--collect-atstart=no",
           f"--callgrind-out-file={out}", binary, case, str(cycles)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{case}: {' '.join(cmd)} exited {r.returncode}: "
                           f"{r.stderr.strip().splitlines()[-1:] or ''}")
    with open(out, encoding="utf-8") as f:
        m = re.search(r"^totals:\s+(\d+)", f.read(), re.M)
    if not m:
        raise RuntimeError(f"{case}: no totals in {out}")
    return int(m.group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("instr_bench")
    p.add_argument("out_dir")
    p.add_argument("--cycles", type=int, default=20000)
    p.add_argument("--cases", help="comma-separated subset of: bare, bare_scene, plant, "
                   "closed/<controller>, trace/rfpt-maidcr, trace_hdf5/rfpt-maidcr (default: all, "
                   "every controller)")
    p.add_argument("--max-repeat-deviation", type=float,
                   help="exit 1 when a repeated case differs by more (e.g. 0.005)")
    rfpt_describe.add_arguments(p)
    args = p.parse_args()
    if shutil.which("valgrind") is None:
        print("bench_instr: error: valgrind not found (make deps installs it)", file=sys.stderr)
        return 2
    if args.cases:
        cases = args.cases.split(",")
    else:
        try:
            sibling = os.path.join(os.path.dirname(os.path.abspath(args.instr_bench)),
                                   "rfptbench")
            desc = rfpt_describe.load(args, rfptbench=args.rfptbench or (
                sibling if os.path.exists(sibling) else None))
        except rfpt_describe.DescribeError as e:
            print(f"bench_instr: error: {e}", file=sys.stderr)
            return 2
        cases = all_cases(rfpt_describe.controllers(desc))
    os.makedirs(args.out_dir, exist_ok=True)
    rows = {}
    with tempfile.TemporaryDirectory() as work:
        try:
            for case in cases:
                rows[case] = {"instructions": count(args.instr_bench, case, args.cycles, work)}
                print(f"bench_instr: {case}: {rows[case]['instructions'] / args.cycles:.0f} "
                      "instructions/cycle", file=sys.stderr)
            for case in REPEATED:
                if case in rows:
                    again = count(args.instr_bench, case, args.cycles, work)
                    rows[case]["repeat_deviation"] = again / rows[case]["instructions"] - 1
        except RuntimeError as e:
            print(f"bench_instr: error: {e}", file=sys.stderr)
            return 1
    bare = rows.get("bare", {}).get("instructions")
    for r in rows.values():
        r["per_cycle"] = r["instructions"] / args.cycles
        r["ratio_to_bare"] = r["instructions"] / bare if bare else None
    doc = {"cycles": args.cycles, "valgrind": subprocess.run(
        ["valgrind", "--version"], capture_output=True, text=True).stdout.strip(),
        "cases": rows}
    lines = [f"Instructions per control cycle under Callgrind ({doc['valgrind']}), "
             f"{args.cycles} cycles of the measured loop only, after 1000 of warm-up "
             "(bench/instr_bench.cc; the paper's plant, `disturbed`).", "",
             "| case | instructions/cycle | ratio to bare | repeat |", "|---|---:|---:|---:|"]
    for case, r in rows.items():
        ratio = f"{r['ratio_to_bare']:.3f}" if r["ratio_to_bare"] else ""
        rep = (f"{100 * r['repeat_deviation']:+.3f} %" if "repeat_deviation" in r else "")
        lines.append(f"| {case} | {r['per_cycle']:.0f} | {ratio} | {rep} |")
    for name, text in (("bench-instr.json", json.dumps(doc, indent=1) + "\n"),
                       ("bench-instr.md", "\n".join(lines) + "\n")):
        tmp = os.path.join(args.out_dir, name + ".tmp")
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, os.path.join(args.out_dir, name))
    print("\n".join(lines))
    if args.max_repeat_deviation is not None:
        for case, r in rows.items():
            if abs(r.get("repeat_deviation", 0)) > args.max_repeat_deviation:
                print(f"bench_instr: error: {case} differs by {r['repeat_deviation']:+.3%} "
                      "between two runs", file=sys.stderr)
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
