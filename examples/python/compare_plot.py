#!/usr/bin/python3
"""A comparison plotted from the arrays rfptbench returns (no files in between).

pd, ct, maidcr and rfpt-maidcr on the paper's disturbed scenario for its first
T seconds, on C++ threads; the tracking errors |e1|, |e2| of each over time (the
trace arrays) and a table of the summary metrics. Headless (matplotlib's Agg backend).

  PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_plot.py \
      [--duration 10] [--out results/python/compare.png]
"""
import argparse
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rfptbench  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--scenario", default="disturbed")
    ap.add_argument("--out", default="results/python/compare.png")
    args = ap.parse_args()

    controllers = ["pd", "ct", "maidcr", "rfpt-maidcr"]
    results = rfptbench.compare(args.scenario, controllers, duration=args.duration)

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    for r in results:
        for axis, column in zip(axes, ["e1_m", "e2_m"]):
            axis.semilogy(r.trace["t_s"], np.abs(r.trace[column]), label=r.controller,
                          lw=0.8)
    for axis, column in zip(axes, ["|e1| [m]", "|e2| [m]"]):
        axis.set_ylabel(column)
        axis.grid(alpha=0.3)
    axes[0].legend(ncol=len(results), fontsize=8)
    axes[1].set_xlabel("t [s]")
    fig.suptitle(f"tracking error on {args.scenario} ({args.duration:g} s)")
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    fig.savefig(args.out, dpi=120)

    print(f"{'controller':<14}{'rms_e [m]':>12}{'max_e [m]':>12}{'ns/cycle':>10}")
    for r in results:
        s = r.summary
        print(f"{r.controller:<14}{s['rms_e']:>12.3e}{s['max_e']:>12.3e}"
              f"{s['timing']['ns_per_step']:>10.0f}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
