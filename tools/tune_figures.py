#!/usr/bin/python3
"""The convergence figure of `rfptbench tune` (method §11).

Reads TUNE_DIR/report.json and writes TUNE_DIR/convergence.{png,svg}: the best objective
(mean training rms_e, or method §10.2's lqr objective, log scale) after each evaluation, one line per controller, each
controller's default-gains objective as a dotted line of the same colour. Every controller
had the same budget, so the lines end at the same evaluation.
"""
import argparse
import json
import math
import os
import sys

from figure_style import colour_of, plt, save


class InputError(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        for c in doc["controllers"]:
            c["controller"], c["best_so_far"], c["train_objective"]["default"]  # noqa: B018
        return doc
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a tuning report ({e})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tune_dir", metavar="TUNE_DIR", help="the --out folder of rfptbench tune")
    args = ap.parse_args()
    prog = os.path.basename(sys.argv[0])
    try:
        doc = load(os.path.join(args.tune_dir, "report.json"))
    except InputError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for k, c in enumerate(doc["controllers"]):
        colour = colour_of(k)
        best = [v if v is not None and math.isfinite(v) else float("nan")
                for v in c["best_so_far"]]
        ax.plot(range(1, len(best) + 1), best, color=colour, label=c["controller"])
        default = c["train_objective"]["default"]
        if default is not None and math.isfinite(default):
            ax.axhline(default, color=colour, linestyle=":", linewidth=0.9)
    ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    objective = doc.get("objective", {}).get("name", "rms_e")
    ax.set_ylabel("best mean training rms_e [m]" if objective == "rms_e"
                  else "best mean training ise/T + ρ·effort/T")
    ax.set_title(f"Tuning convergence: {doc.get('optimiser', '?')}, budget "
                 f"{doc.get('budget', '?')} per controller (dotted: default gains)")
    ax.legend(loc="upper right", ncol=2)
    save(fig, args.tune_dir, "convergence")
    print(f"{prog}: wrote {os.path.join(args.tune_dir, 'convergence')}.{{png,svg}}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
