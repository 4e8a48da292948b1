#!/usr/bin/python3
"""What the Python module costs (README, "From Python").

1. Per control cycle: examples/python/python_controller.py's computed torque
   in Python (py-ct: F = Y(q, q̇, r_d) Θ̂_0 with NumPy) beside the built-in ct,
   and a Python controller that only writes a zero force (the price of the
   call itself), on the same scenario, each run REPS times with trace=False;
   the wall time of the episode's loop divided by its cycles (the summary's
   timing.ns_per_step).
2. run()'s overhead over the CLI's episode: the wall time of the whole
   rfptbench.run() call minus the episode's own (loading, building, the
   summary, the trace arrays), and beside it the wall time of the CLI process
   `rfptbench run` of the same run, whole and minus its episode (start-up,
   loading, trace.csv and summary.json written).

Prints min, median and max over REPS repetitions, interleaved.

  PYTHONPATH=build/python /usr/bin/python3 tools/python_bench.py \
      build/bin/rfptbench [--reps 7] [--scenario disturbed] [--duration 2]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import rfptbench

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                "examples", "python"))
from python_controller import PyComputedTorque  # noqa: E402


class Empty(rfptbench.Controller):
    """Writes a zero force: the price of the call itself."""
    name = "py-zero-bench"

    def compute(self, obs, out):
        out.force[:] = 0.0


def spread(values, unit, scale=1.0):
    v = sorted(x * scale for x in values)
    return (f"min {v[0]:.3g} {unit}, median {statistics.median(v):.3g} {unit}, "
            f"max {v[-1]:.3g} {unit}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cli", help="the rfptbench binary")
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--scenario", default="disturbed")
    ap.add_argument("--duration", type=float, default=2.0)
    args = ap.parse_args()

    per_cycle = {"ct (built-in)": [], "py-ct (Python)": [], "zero force (Python)": []}
    overhead, cli_wall, cli_beyond, episode = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.reps):
            for label, c in [("ct (built-in)", "ct"), ("py-ct (Python)", PyComputedTorque()),
                             ("zero force (Python)", Empty())]:
                r = rfptbench.run(args.scenario, c, duration=args.duration, trace=False)
                per_cycle[label].append(r.summary["timing"]["ns_per_step"])
            start = time.perf_counter()
            r = rfptbench.run(args.scenario, "ct", duration=args.duration)
            total = time.perf_counter() - start
            episode.append(r.summary["timing"]["wall_s"])
            overhead.append(total - r.summary["timing"]["wall_s"])
            start = time.perf_counter()
            subprocess.run([args.cli, "run", "-s", args.scenario, "-c", "ct", "--duration",
                            str(args.duration), "--out", tmp], check=True,
                           stdout=subprocess.DEVNULL)
            cli_wall.append(time.perf_counter() - start)
            with open(os.path.join(tmp, "summary.json")) as f:
                cli_beyond.append(cli_wall[-1] - json.load(f)["timing"]["wall_s"])

    cycles = round(args.duration / 1e-4)
    print(f"{args.scenario}, {args.duration:g} s = {cycles} cycles, {args.reps} repetitions")
    for label, values in per_cycle.items():
        print(f"  per cycle, {label:<20} {spread(values, 'µs', 1e-3)}")
    print(f"  run('{args.scenario}', 'ct') with its trace:")
    print(f"    its episode                 {spread(episode, 'ms', 1e3)}")
    print(f"    the rest of the call        {spread(overhead, 'ms', 1e3)}")
    print(f"  the CLI process `rfptbench run -c ct`: {spread(cli_wall, 'ms', 1e3)}")
    print(f"    beyond its episode          {spread(cli_beyond, 'ms', 1e3)}")


if __name__ == "__main__":
    main()
