#!/usr/bin/python3
"""The Pareto fronts of `rfptbench tune --pareto` (method §10.2).

Reads OUT/pareto.json and writes OUT/pareto.{png,svg}: for each controller, its tunings
over the rho list as held-out rms_e (log) against held-out rms_F, joined in rho order, each
controller with its own marker and line style so that fronts lying on top of each other
stay visible; points another rho's tuning of the same controller dominates are hollow.
"""
import argparse
import json
import math
import os
import sys

from figure_style import plt, save, style


class InputError(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        for p in doc["points"]:
            p["controller"], p["rho"], p["rms_e"], p["rms_F"], p["dominated"]  # noqa: B018
        return doc
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a Pareto report of rfptbench tune ({e})")


def finite(v):
    return v is not None and math.isfinite(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", metavar="OUT", help="the --out folder of rfptbench tune --pareto")
    args = ap.parse_args()
    prog = os.path.basename(sys.argv[0])
    try:
        doc = load(os.path.join(args.out, "pareto.json"))
    except InputError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    controllers = []
    for p in doc["points"]:
        if p["controller"] not in controllers:
            controllers.append(p["controller"])
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for k, name in enumerate(controllers):
        pts = sorted((p for p in doc["points"] if p["controller"] == name
                      and finite(p["rms_F"]) and finite(p["rms_e"])),
                     key=lambda p: p["rho"])
        if not pts:
            continue
        s = style(k)
        colour, marker = s["color"], s["marker"]
        ax.plot([p["rms_F"] for p in pts], [p["rms_e"] for p in pts], color=colour,
                linestyle=s["linestyle"], linewidth=1.0, label=name)
        for p in pts:
            ax.plot(p["rms_F"], p["rms_e"], marker=marker, color=colour, markersize=6,
                    markerfacecolor="none" if p["dominated"] else colour, linestyle="none")
    ax.set_yscale("log")
    ax.set_xlabel("held-out rms_F [N]")
    ax.set_ylabel("held-out rms_e [m]")
    rhos = sorted({p["rho"] for p in doc["points"]})
    ax.set_title(f"Pareto fronts over rho = {rhos[0]:g} … {rhos[-1]:g} m²/N² "
                 f"(hollow: dominated)" if rhos else "Pareto fronts")
    ax.legend(loc="best", ncol=2)
    save(fig, args.out, "pareto")
    print(f"{prog}: wrote {os.path.join(args.out, 'pareto')}.{{png,svg}}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
