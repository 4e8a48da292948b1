#!/usr/bin/python3
"""Figures of `rfptbench leaderboard` (method §10.1).

  /usr/bin/python3 tools/leaderboard_figures.py LEADERBOARD_DIR...

Reads LEADERBOARD_DIR/leaderboard.json and writes beside it:
  - profile.{png,svg}: the performance profiles ρ_k(τ) (Dolan–Moré) on a log τ axis, one
    step line per controller, each with its own marker and line style so that lines lying
    on top of each other stay visible;
  - p_beats.{png,svg}: the matrix P(row beats column) with its 95 % intervals;
  - figures.json (file, caption) for tools/make_page.py.
Each file is written under a temporary name and renamed: no half-written figure.
"""
import argparse
import json
import math
import os
import sys

from figure_style import plt, save, style, write_json


class InputError(Exception):
    pass


def load(folder):
    path = os.path.join(folder, "leaderboard.json")
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        doc["entries"], doc["controllers"], doc["p_beats"], doc["tau_max"]  # noqa: B018
        return doc
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a leaderboard ({e})")


def profile_figure(doc):
    tau_max = max(doc["tau_max"], 1.0)
    right = tau_max * 1.5 if tau_max > 1 else 10.0
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for i, e in enumerate(doc["entries"]):
        # ρ(τ) as steps from τ = 1: ρ(1) is the share of cells won
        taus, rhos = e["profile_tau"], e["profile_rho"]
        xs, ys = [1.0], [rhos[0] if taus and taus[0] <= 1 else 0.0]
        for t, r in zip(taus, rhos):
            if t > 1:
                xs.append(t)
                ys.append(r)
        xs.append(right)
        ys.append(ys[-1])
        s = style(i)
        ax.step(xs, ys, where="post", color=s["color"], linestyle=s["linestyle"],
                linewidth=1.5, label=f"{e['controller']} (area {e['profile_area']:.2f})")
        ax.plot(xs[:-1], ys[:-1], linestyle="none", marker=s["marker"], color=s["color"],
                markersize=5, markerfacecolor="none", clip_on=False)
    ax.set_xscale("log")
    ax.set_xlim(0.93, right)
    ax.axvline(1, color="black", linewidth=0.6)
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("τ: within a factor τ of the best median of a cell")
    ax.set_ylabel("share of cells ρ(τ)")
    n = len(doc["cells"])
    ax.set_title(f"Performance profiles, {doc['metric']}: {n} cells × "
                 f"{doc['replicates']} replicates")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=4, frameon=False)
    fig.tight_layout()
    return fig


def p_figure(doc):
    names = doc["controllers"]
    k = len(names)
    p, lo, hi = doc["p_beats"], doc["p_beats_ci95_lo"], doc["p_beats_ci95_hi"]
    fig, ax = plt.subplots(figsize=(1.05 * k + 2.2, 0.8 * k + 1.6))
    grid = [[math.nan if a == b else p[a][b] for b in range(k)] for a in range(k)]
    image = ax.imshow(grid, cmap="RdBu", vmin=0, vmax=1)
    for a in range(k):
        for b in range(k):
            if a == b:
                continue
            ax.text(b, a, f"{p[a][b]:.2f}\n[{lo[a][b]:.2f}, {hi[a][b]:.2f}]", ha="center",
                    va="center", fontsize=6.5,
                    color="white" if abs(p[a][b] - 0.5) > 0.3 else "black")
    ax.set_xticks(range(k), names, rotation=40, ha="right")
    ax.set_yticks(range(k), names)
    ax.grid(False)
    ax.set_xlabel("column k'")
    ax.set_ylabel("row k")
    ax.set_title(f"P(k beats k') on {doc['metric']}, paired runs [95 % CI]")
    fig.colorbar(image, ax=ax, shrink=0.8)
    fig.tight_layout()
    return fig


def figures_of(folder):
    doc = load(folder)
    n = len(doc["cells"])
    captions = [
        {"file": "profile", "caption": f"Performance profiles of {doc['metric']} over {n} "
                                       "cells: the share of cells where a controller's median "
                                       "is within a factor τ of the best (method §10.1)"},
        {"file": "p_beats", "caption": f"P(row beats column) on {doc['metric']} over every "
                                       "(cell, replicate) pair, with stratified bootstrap "
                                       "95 % intervals"},
    ]
    save(profile_figure(doc), folder, "profile")
    save(p_figure(doc), folder, "p_beats")
    write_json(os.path.join(folder, "figures.json"), captions)
    return len(captions)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folders", nargs="+", metavar="LEADERBOARD_DIR")
    args = p.parse_args()
    try:
        for folder in args.folders:
            n = figures_of(folder)
            print(f"leaderboard_figures: {folder}: {n} figures")
    except InputError as e:
        print(f"leaderboard_figures: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
