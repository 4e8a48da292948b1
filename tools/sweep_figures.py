#!/usr/bin/python3
"""Figures of `rfptbench sweep-report` reports (method §10).

For every REPORT_DIR/report.json given (or every RESULTS_DIR/sweeps/*/report.json), writes
into that folder, per metric of the report:
  - a 1-D sweep: <metric>.{png,svg}, the metric against the axis, one line per controller,
    each with its own colour, marker and dash pattern so that lines on top of each other stay
    visible (the mean, hollow markers, with its 95 % bootstrap interval as a band; the median
    as small filled markers), and the divergence rate below it;
  - a 2-D sweep: <metric>.{png,svg}, a heat map of the median per controller;
and figures.json (file, metric, caption) for tools/make_page.py.
"""
import argparse
import glob
import json
import math
import os
import sys

import matplotlib.colors

from figure_style import DASHES, MARKERS, colour_of, plt, save, write_json


class InputError(Exception):
    pass


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        doc["groups"], doc["axes"], doc["controllers"], doc["metrics"]  # noqa: B018
        doc["spec"]["axes"]  # noqa: B018
        return doc
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a sweep report ({e})")


def by_controller(doc, metric):
    """{controller: [(axis values, group)]} in the report's order."""
    out = {c: [] for c in doc["controllers"]}
    for g in doc["groups"]:
        out.setdefault(g["controller"], []).append((g["axis_values"], g))
    return out


def positive(values):
    return all(finite(v) and v > 0 for v in values)


def fig_1d(doc, metric):
    axis = doc["spec"]["axes"][0]
    fig, (ax, ax_div) = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True,
                                     gridspec_kw={"height_ratios": [3, 1]})
    all_y = []
    for i, (c, rows) in enumerate(by_controller(doc, metric).items()):
        rows = [(v[0], g) for v, g in rows if finite(v[0])]
        rows.sort(key=lambda r: r[0])
        if not rows:
            continue
        x = [r[0] for r in rows]
        stats = [r[1]["metrics"][metric] for r in rows]
        mean = [s["mean"] if finite(s["mean"]) else math.nan for s in stats]
        lo = [s["mean_ci95"][0] if finite(s["mean_ci95"][0]) else math.nan for s in stats]
        hi = [s["mean_ci95"][1] if finite(s["mean_ci95"][1]) else math.nan for s in stats]
        med = [s["median"] if finite(s["median"]) else math.nan for s in stats]
        colour = colour_of(i)
        marker, dash = MARKERS[i % len(MARKERS)], DASHES[i % len(DASHES)]
        # the mean: a line with the controller's dash and its marker hollow; the median:
        # the same marker small and filled
        ax.plot(x, mean, linestyle=dash, marker=marker, markerfacecolor="none", markersize=6,
                color=colour, label=c, linewidth=1.4)
        ax.fill_between(x, lo, hi, color=colour, alpha=0.12, linewidth=0)
        ax.plot(x, med, linestyle="none", marker=marker, color=colour, markersize=2.5)
        all_y += [v for v in mean + lo + hi if finite(v)]
        ax_div.plot(x, [100 * r[1]["divergence_rate"] for r in rows], linestyle=dash,
                    marker=marker, markerfacecolor="none", color=colour, markersize=4,
                    linewidth=1.0)
    if axis.get("spacing") == "log":
        ax.set_xscale("log")
    if all_y and positive(all_y):
        ax.set_yscale("log")
    ax.set_ylabel(metric)
    ax.set_title(f"{doc['name']}: {metric} (mean: hollow markers, 95 % bootstrap band; "
                 "small filled markers: median)")
    ax.legend(ncol=4, loc="best")
    ax_div.set_ylabel("diverged [%]")
    ax_div.set_ylim(-5, 105)
    ax_div.set_xlabel(axis["key"])
    fig.tight_layout()
    return fig


def fig_2d(doc, metric):
    ax0, ax1 = doc["spec"]["axes"][:2]
    xs, ys = ax0["values"], ax1["values"]
    ctrls = [c for c in doc["controllers"]]
    cols = min(4, len(ctrls))
    rows = math.ceil(len(ctrls) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), squeeze=False)
    values = [g["metrics"][metric]["median"] for g in doc["groups"]
              if finite(g["metrics"][metric]["median"])]
    norm = (matplotlib.colors.LogNorm(min(values), max(values))
            if values and positive(values) and min(values) < max(values) else None)
    image = None
    for k, c in enumerate(ctrls):
        ax = axes[k // cols][k % cols]
        grid = [[math.nan] * len(xs) for _ in ys]
        for g in doc["groups"]:
            if g["controller"] != c:
                continue
            v0, v1 = g["axis_values"][:2]
            if v0 in xs and v1 in ys:
                m = g["metrics"][metric]["median"]
                grid[ys.index(v1)][xs.index(v0)] = m if finite(m) else math.nan
        image = ax.imshow(grid, origin="lower", aspect="auto", norm=norm, cmap="viridis")
        ax.set_xticks(range(len(xs)), [format(v, "g") for v in xs], rotation=45, fontsize=7)
        ax.set_yticks(range(len(ys)), [format(v, "g") for v in ys], fontsize=7)
        ax.set_title(c, fontsize=9)
        ax.grid(False)
        ax.set_xlabel(ax0["key"], fontsize=7)
        ax.set_ylabel(ax1["key"], fontsize=7)
    for k in range(len(ctrls), rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    if image is not None:
        fig.colorbar(image, ax=axes, shrink=0.8, label=f"median {metric}")
    fig.suptitle(f"{doc['name']}: median {metric} per cell (white: no finished run)")
    return fig


def figures_of(report_path):
    doc = load(report_path)
    out_dir = os.path.dirname(report_path)
    axes = doc["spec"]["axes"]
    numeric = all(all(finite(v) for v in a["values"]) for a in axes)
    captions = []
    if not axes or not numeric or len(axes) > 2:
        why = ("it has no axis" if not axes else
               "an axis is not numeric" if not numeric else "it has more than two axes")
        print(f"sweep_figures: {report_path}: no figure ({why}); see report.md",
              file=sys.stderr)
    else:
        for metric in doc["metrics"]:
            fig = fig_1d(doc, metric) if len(axes) == 1 else fig_2d(doc, metric)
            save(fig, out_dir, metric)
            kind = ("against " + axes[0]["key"] if len(axes) == 1 else
                    f"over {axes[0]['key']} × {axes[1]['key']}")
            captions.append({"file": metric, "metric": metric,
                             "caption": f"{doc['name']}: {metric} {kind}"})
    write_json(os.path.join(out_dir, "figures.json"), captions)
    return len(captions)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("paths", nargs="+",
                   help="report.json files, report folders, or a results folder "
                        "(then every sweeps/*/report.json in it)")
    args = p.parse_args()
    reports = []
    for path in args.paths:
        if os.path.isfile(path):
            reports.append(path)
        elif os.path.isfile(os.path.join(path, "report.json")):
            reports.append(os.path.join(path, "report.json"))
        elif os.path.isdir(path):
            reports += sorted(glob.glob(os.path.join(path, "sweeps", "*", "report.json")))
        else:
            print(f"sweep_figures: error: {path}: no such file or folder", file=sys.stderr)
            return 2
    try:
        for r in reports:
            n = figures_of(r)
            print(f"sweep_figures: {r}: {n} figure(s)")
    except InputError as e:
        print(f"sweep_figures: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
