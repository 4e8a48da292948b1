#!/usr/bin/python3
"""Draw the counterparts of the paper's Figs. 1-11 (and an overview) from `rfptbench compare`.

Reads RESULTS_DIR/summary.json (each plant's trace columns by quantity among its metadata;
for a summary.json written before it had them, from `rfptbench describe --json`, which
tools/rfpt_describe.py finds) and RESULTS_DIR/runs/<scenario>/<controller>/trace.csv, and
writes RESULTS_DIR/figures/figNN.{png,svg}, overview.{png,svg} and captions.json (used by
tools/make_page.py); with several plants (model files) in one folder each figure's name
starts with its model's label (tools/plant_labels.py: "arm6-fig01").  Restyle freely:
colours, line styles and sizes are set in STYLE below, and each figure is one short function.
"""
import argparse
import json
import math
import os
import sys
import textwrap

import matplotlib.patches
import matplotlib.ticker
import numpy as np

import rfpt_describe
import figure_style
import plant_labels
from figure_style import plt, write_json

MAX_POINTS = 4000        # long traces are thinned to about this many points per curve

# Line styles: one colour per axis (nominal solid, realised dashed); the Θ figures draw the
# estimate solid and the true value dotted; the acceleration figure r_d, r and q̈.
AXIS_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink"]
AXIS_DASHES = ["-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (1, 1))]
STYLE = {
    "nominal": dict(linestyle="-", linewidth=1.2),
    "realised": dict(linestyle=(0, (4, 2)), linewidth=1.6),
    "rd": dict(color="black", linestyle="-", linewidth=1.2),
    "r": dict(color="tab:green", linestyle="--", linewidth=1.0),
    "qdd": dict(color="tab:red", linestyle="-.", linewidth=1.0),
    "estimate": dict(color="tab:blue", linestyle="-", linewidth=1.3),
    "true": dict(color="black", linestyle=":", linewidth=1.3),
}
SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉"


def axis_style(i):
    """Axis i (0-based): its colour and dash, for one curve per axis."""
    return dict(color=AXIS_COLOURS[i % len(AXIS_COLOURS)],
                linestyle=AXIS_DASHES[i % len(AXIS_DASHES)], linewidth=1.1)


def sub(i):
    """1 → '₁' (1-based axis numbers in labels)."""
    return "".join(SUBSCRIPTS[int(d)] for d in str(i))



class InputError(Exception):
    pass


# ------------------------------------------------------------------ reading the results
class Results:
    """summary.json of `rfptbench compare`: the runs and the metadata that names them (the
    controllers in registry order, each plant's axes, parameters, true Θ and trace columns,
    each scenario's plant and disturbance window), so nothing here is retyped."""

    def __init__(self, results):
        path = os.path.join(results, "summary.json")
        try:
            with open(path) as f:
                doc = json.load(f)
            runs = doc["runs"]
            if not isinstance(runs, list) or not all("controller" in r and "scenario" in r
                                                     for r in runs):
                raise ValueError("every run needs 'controller' and 'scenario'")
            if "plants" not in doc or "scenarios" not in doc:
                raise ValueError("no 'plants'/'scenarios' metadata (written by an older "
                                 "rfptbench: run `rfptbench compare` again)")
            self.plants = {p["model"]: p for p in doc["plants"]}
            self.scenarios = {s["name"]: s for s in doc["scenarios"]}
            for s in self.scenarios.values():
                if s["model"] not in self.plants:
                    raise ValueError(f"scenario {s['name']!r} names an unlisted plant model")
            for p in self.plants.values():
                check_groups(p)
        except FileNotFoundError:
            raise InputError(f"missing {path} (run `rfptbench compare` first)")
        except (ValueError, KeyError, TypeError) as e:
            raise InputError(f"malformed {path}: {e}")
        self.runs = {(r["controller"], r["scenario"]): r for r in runs}
        ran = {c for c, _ in self.runs}
        order = [c for c in doc.get("controllers", []) if c in ran]
        self.controllers = order + sorted(ran - set(order))
        self.labels = plant_labels.model_labels(self.plants)  # by model

    def plant(self, scenario):
        return self.plants[self.scenarios[scenario]["model"]]

    def plant_text(self, scenario):
        """The scenario's plant as captions name it: "coupled_vdp", "rigid: arm6"."""
        model = self.scenarios[scenario]["model"]
        return plant_labels.plant_text(self.plants[model], self.labels[model])


def read_trace(path):
    """(header, rows × columns array) of a run's trace: trace.csv, or trace.h5 (trace =
    "hdf5": one table "trace" with its column names as the attribute "columns") when
    `path` names a trace.csv that is not there but a trace.h5 beside it is."""
    h5 = os.path.join(os.path.dirname(path), "trace.h5")
    if not os.path.exists(path) and os.path.exists(h5):
        import h5py  # only runs traced as HDF5 need it (python3-h5py)
        try:
            with h5py.File(h5, "r") as f:
                table = f["trace"]
                header = [c.decode() if isinstance(c, bytes) else str(c)
                          for c in table.attrs["columns"]]
                return header, np.asarray(table[()], dtype=float)
        except (OSError, KeyError) as e:
            raise ValueError(f"not a trace table ({e})")
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


class Trace:
    """One trace (trace.csv or trace.h5) as named numpy columns: tr["e1_m"], tr.t."""

    def __init__(self, path, plant, time_column):
        try:
            header, data = read_trace(path)
            missing = [c for c in plant["trace_columns"] if c not in header]
            if missing:
                raise ValueError(f"header lacks {', '.join(missing[:4])}")
            if data.shape[0] < 2 or data.shape[1] != len(header):
                raise ValueError(f"needs >= 2 rows of {len(header)} values, got {data.shape}")
        except FileNotFoundError:
            raise InputError(f"missing {path}")
        except ValueError as e:
            reason = str(e).split("; use `usecols`")[0]  # drop numpy's advice
            raise InputError(f"malformed {path}: {reason}")
        self.path = path
        self.col = {name: data[:, i] for i, name in enumerate(header)}
        self.t = self.col[time_column]

    def __getitem__(self, name):
        return self.col[name]


def check_groups(plant):
    """summary.json's `plant` entry's trace_column_groups, when it has them: lists of column
    names that are its trace_columns in order (ValueError otherwise)."""
    groups = plant.get("trace_column_groups")
    if groups is None:
        return
    if not (isinstance(groups, dict) and all(isinstance(g, list) and
                                             all(isinstance(c, str) for c in g)
                                             for g in groups.values())):
        raise ValueError(f"trace_column_groups of {plant['model']} is not lists of names")
    if [c for g in groups.values() for c in g] != plant["trace_columns"]:
        raise ValueError(f"trace_column_groups of {plant['model']} are not its trace_columns")


def column_groups(plant, describe):
    """The trace columns of summary.json's `plant` by quantity: {"t": ["t_s"], "qN":
    ["qN1_m", …], …, "theta": [one per entry of Θ]}, from its own trace_column_groups, else
    (a summary.json written before it had them) from describe --json's plant of its type:
    `describe()` gives that description."""
    if "trace_column_groups" in plant:
        return plant["trace_column_groups"]
    try:
        groups = rfpt_describe.plant(describe(), plant["name"])["trace_column_groups"]
    except (rfpt_describe.DescribeError, KeyError) as e:
        raise InputError(f"summary.json's plant {plant['model']} has no trace_column_groups "
                         f"(written by an older rfptbench: run `rfptbench compare` again) "
                         f"and rfptbench describe --json cannot give them: {e}")
    if [c for g in groups.values() for c in g] != plant["trace_columns"]:
        raise InputError(f"summary.json's trace columns of {plant['name']} are not those of "
                         "rfptbench describe --json (results of another rfptbench?)")
    return groups


class Context:
    """What a figure needs besides the trace: the plant's axes and parameters, the trace's
    columns by quantity (column_groups), and the scenario's disturbance window."""

    def __init__(self, plant, scenario, groups):
        self.plant = plant
        self.scenario = scenario
        self.groups = groups
        self.n = len(plant["axes"])

    def col(self, quantity, i):
        """The trace column of `quantity` ("e", "qN", "F", "theta", …) on axis (or Θ entry)
        i, 0-based."""
        return self.groups[quantity][i]

    def label_unit(self, i):
        return self.plant["axes"][i]["unit"]

    def common_unit(self, key="unit"):
        units = {a[key] for a in self.plant["axes"]}
        return units.pop() if len(units) == 1 else "SI"


def mpl(text):
    """Matplotlib draws the combining hat of 'Θ̂' badly; use mathtext for it."""
    return text.replace("Θ̂", r"$\hat{\Theta}$")


def thin(n):
    """Index step that keeps about MAX_POINTS rows (plotting 20 000 rows per curve is slow)."""
    return max(1, math.ceil(n / MAX_POINTS))


# ------------------------------------------------------------------ drawing helpers
def shade_disturbance(ax, tr, ctx):
    d = ctx.scenario["disturbance"]
    a, b = d["start_s"], d["end_s"]
    if d["enabled"] and tr.t[0] < b and tr.t[-1] > a:
        ax.axvspan(a, min(b, tr.t[-1]), color="0.85", alpha=0.5, lw=0, label="disturbance on")


def plot_time(ax, tr, curves, ylabel, ctx, sl=slice(None), ncol=None):
    """curves: list of (column, label, style dict)."""
    s = slice(sl.start, sl.stop, thin(len(tr.t[sl])))
    for col, label, style in curves:
        ax.plot(tr.t[s], tr[col][s], label=label, **style)
    shade_disturbance(ax, tr, ctx)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best", ncol=ncol or len(curves))


def plot_errors(ax, tr, ctx):
    plot_time(ax, tr, [(ctx.col("e", i), f"e{sub(i + 1)}", axis_style(i))
                       for i in range(ctx.n)],
              f"tracking error $e = q_N - q$ [{ctx.common_unit()}]", ctx)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))


def plot_trajectories(ax, tr, ctx):
    curves = []
    for i in range(ctx.n):
        colour = {"color": AXIS_COLOURS[i % len(AXIS_COLOURS)]}
        curves += [(ctx.col("qN", i), f"q{sub(i + 1)} nominal",
                    {**STYLE["nominal"], **colour}),
                   (ctx.col("q", i), f"q{sub(i + 1)} realised",
                    {**STYLE["realised"], **colour, "alpha": 0.8})]
    # ncol = N puts each axis's nominal and realised curves in one legend column
    plot_time(ax, tr, curves, f"position [{ctx.common_unit()}]", ctx, ncol=ctx.n)


def plot_phase(axes, tr, ctx):
    s = slice(None, None, thin(len(tr.t)))
    for i, ax in enumerate(axes):
        ax.plot(tr[ctx.col("qN", i)][s], tr[ctx.col("qdN", i)][s], label="nominal",
                color="black", **STYLE["nominal"])
        ax.plot(tr[ctx.col("q", i)][s], tr[ctx.col("qd", i)][s], label="realised",
                color="tab:red", **STYLE["realised"])
        unit = ctx.label_unit(i)
        ax.set_xlabel(f"$q_{i + 1}$ [{unit}]")
        ax.set_ylabel(f"$\\dot q_{i + 1}$ [{unit}/s]")
        ax.set_title(f"phase portrait, {ctx.plant['axes'][i]['name']}")
        ax.legend(loc="best")


def plot_forces(ax, tr, stem, what, ctx):
    plot_time(ax, tr, [(ctx.col(stem, i), f"{what}{sub(i + 1)}",
                        axis_style(i)) for i in range(ctx.n)],
              f"force {what} [{ctx.common_unit('force_unit')}]", ctx)


def phase_grid(ctx):
    """A figure of one wide panel above the phase portraits, one per axis, in one row (up
    to 3 axes) or in rows of at most 3: (figure, top panel, [phase panel per axis])."""
    cols = ctx.n if ctx.n <= 3 else math.ceil(ctx.n / math.ceil(ctx.n / 3))
    rows = math.ceil(ctx.n / cols)
    fig = plt.figure(figsize=(max(10, 4.5 * cols), 3.5 * (1 + rows)))
    gs = fig.add_gridspec(1 + rows, cols)
    return (fig, fig.add_subplot(gs[0, :]),
            [fig.add_subplot(gs[1 + i // cols, i % cols]) for i in range(ctx.n)])


# ------------------------------------------------------------------ the figures
def fig_tracking(tr, ctx):
    """Fig. 1: nominal vs realised trajectory and tracking errors."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    plot_trajectories(a, tr, ctx)
    plot_errors(b, tr, ctx)
    a.set_xlabel("")  # shared with the panel below
    return fig


MAX_THETA_COLUMNS = 12  # a group of more parameters is split over rows of at most this


def theta_rows(params, axis_names):
    """The Θ figures' layout: ([[parameter index, …] per row], [row label or None], columns).
    Parameters keyed "<part>.<name>" (the oscillators' "osc1.m", a generic model's
    "forearm.I_xx" and "elbow.damping") are grouped by part: a group is never split over
    rows (unless longer than MAX_THETA_COLUMNS), short ones share a row (a generic model's
    joints' damping and armature), and a row of one group is labelled with its part, or
    with its axis's name when the groups are the axes' (one per axis, all of one size: the
    oscillators). Any other Θ (the arm's lumped a1…a7): rows of at most 6, evenly filled."""
    parts = [p["key"].split(".", 1)[0] if "." in p["key"] else None for p in params]
    if None in parts or len(set(parts)) < 2:
        rows = math.ceil(len(params) / 6)
        cols = math.ceil(len(params) / rows)
        return ([list(range(r * cols, min((r + 1) * cols, len(params)))) for r in range(rows)],
                [None] * rows, cols)
    groups = []  # (part, [index, …]) of consecutive parameters of one part
    for k, part in enumerate(parts):
        if groups and groups[-1][0] == part:
            groups[-1][1].append(k)
        else:
            groups.append((part, [k]))
    per_axis = (len(groups) == len(axis_names) and
                len({len(ks) for _, ks in groups}) == 1)
    chunks = []  # (label, [index, …]) of at most MAX_THETA_COLUMNS
    for i, (part, ks) in enumerate(groups):
        label = axis_names[i] if per_axis else part
        pieces = math.ceil(len(ks) / MAX_THETA_COLUMNS)
        size = math.ceil(len(ks) / pieces)
        chunks += [(label, ks[a:a + size]) for a in range(0, len(ks), size)]
    cols = max(len(ks) for _, ks in chunks)
    rows, labels = [], []
    for label, ks in chunks:
        if rows and len(rows[-1]) + len(ks) <= cols:
            rows[-1] += ks
            labels[-1] = None  # several parts: their panels' titles name them
        else:
            rows.append(list(ks))
            labels.append(label)
    return rows, labels, cols


def fig_theta(tr, ctx):
    """Figs. 2, 5, 8, 11: Θ̂ by the rows of theta_rows (one per axis for the oscillators),
    true values dotted."""
    params = ctx.plant["parameters"]
    rows, labels, cols = theta_rows(params, [a["name"] for a in ctx.plant["axes"]])
    fig, axes = plt.subplots(len(rows), cols, figsize=(2.5 * cols, 2.75 * len(rows)),
                             sharex=True, squeeze=False)
    s = slice(None, None, thin(len(tr.t)))
    for r, ks in enumerate(rows):
        for j, k in enumerate(ks):
            p = params[k]
            ax = axes[r, j]
            ax.plot(tr.t[s], tr[ctx.col("theta", k)][s], label="estimate",
                    **STYLE["estimate"])
            ax.axhline(p["true"], label="true", **STYLE["true"])
            shade_disturbance(ax, tr, ctx)
            # a long symbol (a generic model's "wrist_pitch.damping") over its unit
            gap = " " if len(p["symbol"]) <= 12 else "\n"
            ax.set_title(f"{p['symbol']}{gap}[{p['unit']}]")
            ax.ticklabel_format(axis="y", useOffset=False)
        for j in range(len(ks), cols):
            axes[r, j].set_visible(False)
        if labels[r] is not None:
            axes[r, 0].set_ylabel(labels[r])
    for j in range(cols):  # the time axis under the lowest panel of each column
        bottom = max(r for r, ks in enumerate(rows) if j < len(ks))
        axes[bottom, j].xaxis.set_tick_params(labelbottom=True)
        axes[bottom, j].set_xlabel("t [s]")
    axes[0, 0].legend(loc="best")
    return fig


def fig_deformation(tr, ctx):
    """Fig. 3: r_d, deformed r and realised q̈ per axis, early (first 0.5 s) and late (last
    0.5 s)."""
    t0, t1 = tr.t[0], tr.t[-1]
    width = min(0.5, t1 - t0)
    early = slice(0, int(np.searchsorted(tr.t, t0 + width, side="right")))
    late = slice(int(np.searchsorted(tr.t, t1 - width, side="left")), None)
    fig, axes = plt.subplots(ctx.n, 2, figsize=(11, 3.25 * ctx.n), squeeze=False)
    for i in range(ctx.n):
        for k, (sl, name) in enumerate(((early, "early"), (late, "late"))):
            ax = axes[i, k]
            plot_time(ax, tr, [(ctx.col("rd", i), "desired $r_d$", STYLE["rd"]),
                               (ctx.col("r", i), "deformed $r$", STYLE["r"]),
                               (ctx.col("qdd", i), "realised $\\ddot q$", STYLE["qdd"])],
                      f"acceleration, axis {i + 1} [{ctx.label_unit(i)}/s²]", ctx, sl)
            ax.set_title(f"axis {i + 1}, {name}: {tr.t[sl][0]:.2f}–{tr.t[sl][-1]:.2f} s")
    return fig


def fig_errors_phase(tr, ctx):
    """Fig. 4: tracking errors (top) and phase portraits (bottom)."""
    fig, top, phase = phase_grid(ctx)
    plot_errors(top, tr, ctx)
    plot_phase(phase, tr, ctx)
    return fig


def fig_traj_phase(tr, ctx):
    """Figs. 7, 10: trajectories (top) and phase portraits (bottom)."""
    fig, top, phase = phase_grid(ctx)
    plot_trajectories(top, tr, ctx)
    plot_phase(phase, tr, ctx)
    return fig


def fig_forces_errors(stem, what):
    """Figs. 6, 9: the forces (top) with the tracking errors (bottom)."""
    def draw(tr, ctx):
        fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        plot_forces(a, tr, stem, what, ctx)
        plot_errors(b, tr, ctx)
        a.set_xlabel("")  # shared with the panel below
        return fig
    return draw


def fig_overview(res, scenarios):
    """Beyond the paper: RMS‖e‖ and ‖Θ̂ − Θ‖ of every controller in each scenario (log)."""
    names = [c for c in res.controllers if any((c, s) in res.runs for s in scenarios)]
    hatches = ["", "//", "..", "xx", "\\\\", "++"]
    bars = [(s, hatches[k % len(hatches)], AXIS_COLOURS[k % len(AXIS_COLOURS)])
            for k, s in enumerate(scenarios)]
    width = 0.8 / len(bars)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    x = np.arange(len(names))
    for ax, key, label in ((axes[0], "rms_e", "RMS ‖e‖ over the run [SI]"),
                           (axes[1], "theta_err", mpl("‖Θ̂ − Θ‖ of the final estimate (SI units)"))):
        for k, (s, hatch, color) in enumerate(bars):
            for xi, c in zip(x + (k - (len(bars) - 1) / 2) * width, names):
                run = res.runs.get((c, s))
                v = run.get(key) if run else None
                if isinstance(v, (int, float)) and math.isfinite(v) and v > 0:
                    ax.bar(xi, v, width, color=color, hatch=hatch, edgecolor="black", lw=0.6)
                    continue
                note = ("missing" if run is None else
                        "diverged" if run.get("diverged_at") is not None else "n/a")
                ax.annotate(note, (xi, 0), xycoords=("data", "axes fraction"), xytext=(0, 4),
                            textcoords="offset points", rotation=90, ha="center",
                            va="bottom", fontsize=8, color="tab:red")
        if ax.patches:
            ax.set_yscale("log")
            ax.yaxis.set_minor_formatter(matplotlib.ticker.LogFormatter())  # "3", not "3×10⁰"
        ax.legend([matplotlib.patches.Patch(facecolor=c, hatch=h, edgecolor="black")
                   for _, h, c in bars], [s for s, _, _ in bars], loc="upper right")
        ax.set_xticks(x, names, rotation=20)
        ax.set_ylabel(label)
        ax.grid(True, axis="y", which="both", alpha=0.3)
        ax.grid(False, axis="x")
    axes[0].set_title("tracking error")
    axes[1].set_title("parameter error")
    return fig


# (file stem, paper figure, controller, scenario role, draw function, quantity). The role
# "nominal" is a plant's first undisturbed scenario in the summary, "disturbed" its first
# disturbed one.
FIGURES = [
    ("fig01", "Fig. 1", "rfpt-maidcr", "nominal", fig_tracking,
     "nominal vs realised trajectories and tracking errors"),
    ("fig02", "Fig. 2", "rfpt-maidcr", "nominal", fig_theta,
     "estimated parameters Θ̂ (true values dotted)"),
    ("fig03", "Fig. 3", "rfpt-maidcr", "nominal", fig_deformation,
     "desired r_d, RFPT-deformed r and realised q̈, early and late"),
    ("fig04", "Fig. 4", "maidcr", "nominal", fig_errors_phase,
     "tracking errors and phase portraits (nominal and realised)"),
    ("fig05", "Fig. 5", "maidcr", "nominal", fig_theta,
     "estimated parameters Θ̂ (true values dotted)"),
    ("fig06", "Fig. 6", "maidcr", "disturbed", fig_forces_errors("Fd", "Fd"),
     "disturbance forces Fd and tracking errors"),
    ("fig07", "Fig. 7", "maidcr", "disturbed", fig_traj_phase,
     "trajectories and phase portraits (nominal and realised)"),
    ("fig08", "Fig. 8", "maidcr", "disturbed", fig_theta,
     "estimated parameters Θ̂ (true values dotted)"),
    ("fig09", "Fig. 9", "rfpt-maidcr", "disturbed", fig_forces_errors("F", "F"),
     "driving (control) forces F and tracking errors"),
    ("fig10", "Fig. 10", "rfpt-maidcr", "disturbed", fig_traj_phase,
     "trajectories and phase portraits (nominal and realised)"),
    ("fig11", "Fig. 11", "rfpt-maidcr", "disturbed", fig_theta,
     "estimated parameters Θ̂ (true values dotted)"),
]


def figure_plan(res):
    """[(stem, paper, controller, scenario, draw, quantity)] for every plant in the summary
    whose role scenario was run; stems get a "<label>-" prefix (the model's label,
    plant_labels.py) when several plants (model files) are in one results folder."""
    by_plant = {}
    for name, sc in res.scenarios.items():
        by_plant.setdefault(sc["model"], []).append(sc)
    plan = []
    for model, scs in by_plant.items():
        roles = {}
        for sc in scs:
            roles.setdefault("disturbed" if sc["disturbance"]["enabled"] else "nominal",
                             sc["name"])
        prefix = f"{res.labels[model]}-" if len(by_plant) > 1 else ""
        for stem, paper, c, role, draw, quantity in FIGURES:
            s = roles.get(role)
            if s is not None and (c, s) in res.runs:
                plan.append((prefix + stem, paper, c, s, draw, quantity))
    return plan


def save(fig, out_dir, stem, title):
    """stem.png and stem.svg under `title`, via temporary names (figure_style.save)."""
    # Long titles (a long scenario or plant name) wrap instead of running off the figure.
    width = max(40, int(fig.get_figwidth() * 12))
    text = fig.suptitle(mpl("\n".join(textwrap.wrap(title, width))), fontsize=11)
    fig.tight_layout()
    # tight_layout can let a tall figure's (many axes') top panels reach into the title:
    # move their top edge down by the overlap.
    renderer = fig.canvas.get_renderer()
    below = text.get_window_extent(renderer).y0 - 6  # px
    top = max(ax.get_tightbbox(renderer).y1 for ax in fig.axes if ax.get_visible())
    if top > below:
        fig.subplots_adjust(top=fig.subplotpars.top - (top - below) / fig.bbox.height)
    figure_style.save(fig, out_dir, stem, tight_bbox=False)


def main():
    ap = argparse.ArgumentParser(
        description="Draw the counterparts of the paper's Figs. 1-11 and an overview figure "
                    "from the results folder of `rfptbench compare`, for each plant in it "
                    "(names, units, true Θ and the trace columns come from summary.json; "
                    "from rfptbench describe --json the trace columns of a summary.json "
                    "written before it had them). Writes "
                    "RESULTS_DIR/figures/{fig01..fig11,overview}.{png,svg} and captions.json "
                    "(the Figs. 1-11 of the controllers that ran); with several plants "
                    "(model files) the stems start with the model's label (its file's stem, "
                    "with folders when two share it: arm6-fig01); with "
                    "RESULTS_DIR/robustness/summary.json (compare -s robustness) also "
                    "robustness.{png,svg}.")
    ap.add_argument("results_dir", metavar="RESULTS_DIR",
                    help="folder with summary.json and runs/<scenario>/<controller>/trace.csv")
    rfpt_describe.add_arguments(ap)
    args = ap.parse_args()
    results = args.results_dir
    prog = os.path.basename(sys.argv[0])
    described = []

    def describe():
        """describe --json, run once and only for a plant without trace_column_groups."""
        if not described:
            described.append(rfpt_describe.load(args))
        return described[0]

    try:
        res = Results(results)
        if not res.runs:
            raise InputError(f"{results}/summary.json has no runs")
        groups = {model: column_groups(p, describe) for model, p in res.plants.items()}
        plan = figure_plan(res)
        # method §9's set, when compare -s robustness wrote RESULTS_DIR/robustness/
        robust = (Results(os.path.join(results, "robustness"))
                  if os.path.exists(os.path.join(results, "robustness", "summary.json"))
                  else None)
        traces = {}   # load every needed trace first: fail before writing anything
        for _, _, c, s, _, _ in plan:
            if (c, s) not in traces:
                model = res.scenarios[s]["model"]
                traces[(c, s)] = Trace(os.path.join(results, "runs", s, c, "trace.csv"),
                                       res.plant(s), groups[model]["t"][0])
    except InputError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2

    if not plan:
        print(f"{prog}: note: no run of rfpt-maidcr or maidcr in {results}: no counterpart "
              "of the paper's Figs. 1-11, the overview only", file=sys.stderr)
    out_dir = os.path.join(results, "figures")
    os.makedirs(out_dir, exist_ok=True)
    captions = []
    for stem, paper, c, s, draw, quantity in plan:
        plant = res.plant(s)
        title = f"{paper} counterpart — {c}, {s} scenario ({res.plant_text(s)}): {quantity}"
        diverged = res.runs[(c, s)].get("diverged_at")
        if diverged is not None:
            title += f" (diverged at t = {diverged} s)"
        ctx = Context(plant, res.scenarios[s], groups[res.scenarios[s]["model"]])
        save(draw(traces[(c, s)], ctx), out_dir, stem, title)
        model = res.scenarios[s]["model"]
        captions.append({"file": stem, "paper": paper, "controller": c, "scenario": s,
                         "plant": plant["name"], "model": res.labels[model],
                         "quantity": quantity, "caption": title})
    scenarios = list(res.scenarios)
    title = ("Overview — all controllers, scenarios " + ", ".join(scenarios) +
             ": RMS tracking error and final parameter error (log scale)")
    save(fig_overview(res, scenarios), out_dir, "overview", title)
    captions.append({"file": "overview", "paper": "beyond the paper", "controller": "all",
                     "scenario": ", ".join(scenarios), "quantity": "RMS ‖e‖ and ‖Θ̂ − Θ‖",
                     "caption": title})
    if robust is not None:
        scen = list(robust.scenarios)
        title = ("Robustness (method §9) — every controller in each scenario: "
                 "RMS tracking error and final parameter error (log scale)")
        save(fig_overview(robust, scen), out_dir, "robustness", title)
        captions.append({"file": "robustness", "paper": "beyond the paper", "controller": "all",
                         "scenario": ", ".join(scen), "quantity": "RMS ‖e‖ and ‖Θ̂ − Θ‖",
                         "caption": title})
    write_json(os.path.join(out_dir, "captions.json"), {"figures": captions})
    n = len(captions)
    print(f"{prog}: wrote {n} figure{'' if n == 1 else 's'} (PNG and SVG) to {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
