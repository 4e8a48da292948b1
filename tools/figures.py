#!/usr/bin/python3
"""Draw the counterparts of the paper's Figs. 1-11 (and an overview) from `rfptbench compare`.

Reads RESULTS_DIR/summary.json and RESULTS_DIR/runs/<scenario>/<controller>/trace.csv and
writes RESULTS_DIR/figures/figNN.{png,svg}, overview.{png,svg} and captions.json (used by
tools/make_page.py).  Restyle freely: colours, line styles and sizes are set in STYLE below,
and each figure is one short function.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (after use("Agg"))
import numpy as np  # noqa: E402

CONTROLLERS = ["pd", "ct", "aidcr", "maidcr", "rfpt", "rfpt-maidcr", "slotine-li"]
SCENARIOS = ["nominal", "disturbed"]
THETA_TRUE = [10, 1, 3, 100, 1, 2, 15, 2, 6, 120, 2, 3]
THETA_NAMES = [("m", "kg"), ("μ", "N s/m³"), ("μ·c", "N s/m"), ("k", "N/m"), ("β", "N/m³"),
               ("λ", "N/m⁵")]
THETA_KEYS = ["m", "mu", "muc", "k", "beta", "lambda"]
TRACE_COLUMNS = ("t_s,qN1_m,qN2_m,qdN1_mps,qdN2_mps,q1_m,q2_m,qd1_mps,qd2_mps,e1_m,e2_m,"
                 "rd1_mps2,rd2_mps2,r1_mps2,r2_mps2,qdd1_mps2,qdd2_mps2,F1_N,F2_N,Fd1_N,Fd2_N,"
                 + ",".join(f"theta_{k}{i}" for i in (1, 2) for k in THETA_KEYS)).split(",")
MAX_POINTS = 4000        # long traces are thinned to about this many points per curve
DISTURBANCE_WINDOW = (4.0, 8.0)  # s, shaded in the disturbed figures (method §4)

# One line style per curve of a panel (Θ figures: estimate solid, true value dotted).
STYLE = {
    "nominal": dict(color="black", linestyle="-", linewidth=1.2),
    "realised": dict(color="tab:red", linestyle="--", linewidth=1.2),
    "nominal2": dict(color="tab:blue", linestyle="-.", linewidth=1.2),
    "realised2": dict(color="tab:orange", linestyle=":", linewidth=1.6),
    "axis1": dict(color="tab:blue", linestyle="-", linewidth=1.1),
    "axis2": dict(color="tab:orange", linestyle="--", linewidth=1.1),
    "rd": dict(color="black", linestyle="-", linewidth=1.2),
    "r": dict(color="tab:green", linestyle="--", linewidth=1.0),
    "qdd": dict(color="tab:red", linestyle="-.", linewidth=1.0),
    "estimate": dict(color="tab:blue", linestyle="-", linewidth=1.3),
    "true": dict(color="black", linestyle=":", linewidth=1.3),
}
plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
                     "figure.dpi": 100, "savefig.dpi": 110, "legend.fontsize": 8,
                     "svg.hashsalt": "rfptbench"})


class InputError(Exception):
    pass


# ------------------------------------------------------------------ reading the results
def load_summary(results):
    path = os.path.join(results, "summary.json")
    try:
        with open(path) as f:
            runs = json.load(f)["runs"]
        if not isinstance(runs, list) or not all("controller" in r and "scenario" in r
                                                 for r in runs):
            raise ValueError("every run needs 'controller' and 'scenario'")
    except FileNotFoundError:
        raise InputError(f"missing {path} (run `rfptbench compare` first)")
    except (ValueError, KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: {e}")
    return {(r["controller"], r["scenario"]): r for r in runs}


class Trace:
    """One trace.csv as named numpy columns: tr["e1_m"], tr.t, tr.pair("e", "m") -> (2, n)."""

    def __init__(self, path):
        try:
            with open(path) as f:
                header = f.readline().strip().split(",")
            missing = [c for c in TRACE_COLUMNS if c not in header]
            if missing:
                raise ValueError(f"header lacks {', '.join(missing[:4])}")
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
            if data.shape[0] < 2 or data.shape[1] != len(header):
                raise ValueError(f"needs >= 2 rows of {len(header)} values, got {data.shape}")
        except FileNotFoundError:
            raise InputError(f"missing {path}")
        except ValueError as e:
            reason = str(e).split("; use `usecols`")[0]  # drop numpy's advice
            raise InputError(f"malformed {path}: {reason}")
        self.path = path
        self.col = {name: data[:, i] for i, name in enumerate(header)}
        self.t = self.col["t_s"]

    def __getitem__(self, name):
        return self.col[name]

    def pair(self, stem, unit):
        return np.array([self.col[f"{stem}1_{unit}"], self.col[f"{stem}2_{unit}"]])


def mpl(text):
    """Matplotlib draws the combining hat of 'Θ̂' badly; use mathtext for it."""
    return text.replace("Θ̂", r"$\hat{\Theta}$")


def thin(n):
    """Index step that keeps about MAX_POINTS rows (plotting 20 000 rows per curve is slow)."""
    return max(1, math.ceil(n / MAX_POINTS))


# ------------------------------------------------------------------ drawing helpers
def shade_disturbance(ax, tr, scenario):
    a, b = DISTURBANCE_WINDOW
    if scenario == "disturbed" and tr.t[0] < b and tr.t[-1] > a:
        ax.axvspan(a, min(b, tr.t[-1]), color="0.85", alpha=0.5, lw=0, label="disturbance on")


def plot_time(ax, tr, curves, ylabel, scenario=None, sl=slice(None)):
    """curves: list of (column, label, style key)."""
    s = slice(sl.start, sl.stop, thin(len(tr.t[sl])))
    for col, label, style in curves:
        ax.plot(tr.t[s], tr[col][s], label=label, **STYLE[style])
    if scenario:
        shade_disturbance(ax, tr, scenario)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best", ncol=len(curves))


def plot_errors(ax, tr, scenario):
    plot_time(ax, tr, [("e1_m", "e₁", "axis1"), ("e2_m", "e₂", "axis2")],
              "tracking error $e = q_N - q$ [m]", scenario)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))


def plot_trajectories(ax, tr, scenario):
    plot_time(ax, tr, [("qN1_m", "q₁ nominal", "nominal"), ("q1_m", "q₁ realised", "realised"),
                       ("qN2_m", "q₂ nominal", "nominal2"), ("q2_m", "q₂ realised", "realised2")],
              "position [m]", scenario)
    ax.legend(loc="best", ncol=2)


def plot_phase(axes, tr):
    s = slice(None, None, thin(len(tr.t)))
    for i, ax in zip((1, 2), axes):
        ax.plot(tr[f"qN{i}_m"][s], tr[f"qdN{i}_mps"][s], label="nominal", **STYLE["nominal"])
        ax.plot(tr[f"q{i}_m"][s], tr[f"qd{i}_mps"][s], label="realised", **STYLE["realised"])
        ax.set_xlabel(f"$q_{i}$ [m]")
        ax.set_ylabel(f"$\\dot q_{i}$ [m/s]")
        ax.set_title(f"phase portrait, oscillator {i}")
        ax.legend(loc="best")


def plot_forces(ax, tr, stem, what, scenario):
    sub = "₁₂"
    plot_time(ax, tr, [(f"{stem}1_N", f"{what}{sub[0]}", "axis1"),
                       (f"{stem}2_N", f"{what}{sub[1]}", "axis2")], f"force {what} [N]", scenario)


# ------------------------------------------------------------------ the figures
def fig_tracking(tr, scenario):
    """Fig. 1: nominal vs realised trajectory and tracking errors."""
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    plot_trajectories(a, tr, scenario)
    plot_errors(b, tr, scenario)
    a.set_xlabel("")  # shared with the panel below
    return fig


def fig_theta(tr, scenario):
    """Figs. 2, 5, 8, 11: Θ̂ of oscillator 1 (top row) and 2 (bottom row), true values dotted."""
    fig, axes = plt.subplots(2, 6, figsize=(15, 5.5), sharex=True)
    s = slice(None, None, thin(len(tr.t)))
    for i in range(2):
        for j, ((sym, unit), key) in enumerate(zip(THETA_NAMES, THETA_KEYS)):
            ax = axes[i, j]
            ax.plot(tr.t[s], tr[f"theta_{key}{i + 1}"][s], label="estimate", **STYLE["estimate"])
            ax.axhline(THETA_TRUE[6 * i + j], label="true", **STYLE["true"])
            shade_disturbance(ax, tr, scenario)
            ax.set_title(f"{sym}{'₁₂'[i]} [{unit}]")
            ax.ticklabel_format(axis="y", useOffset=False)
            if i == 1:
                ax.set_xlabel("t [s]")
    axes[0, 0].set_ylabel("oscillator 1")
    axes[1, 0].set_ylabel("oscillator 2")
    axes[0, 0].legend(loc="best")
    return fig


def fig_deformation(tr, scenario):
    """Fig. 3: r_d, deformed r and realised q̈, early (first 0.5 s) and late (last 0.5 s)."""
    t0, t1 = tr.t[0], tr.t[-1]
    width = min(0.5, t1 - t0)
    early = slice(0, int(np.searchsorted(tr.t, t0 + width, side="right")))
    late = slice(int(np.searchsorted(tr.t, t1 - width, side="left")), None)
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5))
    for i in (1, 2):
        for k, (sl, name) in enumerate(((early, "early"), (late, "late"))):
            ax = axes[i - 1, k]
            plot_time(ax, tr, [(f"rd{i}_mps2", "desired $r_d$", "rd"),
                               (f"r{i}_mps2", "deformed $r$", "r"),
                               (f"qdd{i}_mps2", "realised $\\ddot q$", "qdd")],
                      f"acceleration, axis {i} [m/s²]", scenario, sl)
            ax.set_title(f"axis {i}, {name}: {tr.t[sl][0]:.2f}–{tr.t[sl][-1]:.2f} s")
    return fig


def fig_errors_phase(tr, scenario):
    """Fig. 4: tracking errors (top) and phase portraits (bottom)."""
    fig = plt.figure(figsize=(10, 7))
    gs = fig.add_gridspec(2, 2)
    plot_errors(fig.add_subplot(gs[0, :]), tr, scenario)
    plot_phase([fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1])], tr)
    return fig


def fig_traj_phase(tr, scenario):
    """Figs. 7, 10: trajectories (top) and phase portraits (bottom)."""
    fig = plt.figure(figsize=(10, 7))
    gs = fig.add_gridspec(2, 2)
    plot_trajectories(fig.add_subplot(gs[0, :]), tr, scenario)
    plot_phase([fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1])], tr)
    return fig


def fig_forces_errors(stem, what):
    """Figs. 6, 9: a pair of forces (top) with the tracking errors (bottom)."""
    def draw(tr, scenario):
        fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        plot_forces(a, tr, stem, what, scenario)
        plot_errors(b, tr, scenario)
        a.set_xlabel("")  # shared with the panel below
        return fig
    return draw


def fig_overview(summary):
    """Beyond the paper: RMS‖e‖ and ‖Θ̂ − Θ‖ of every controller in both scenarios (log)."""
    names = [c for c in CONTROLLERS if any((c, s) in summary for s in SCENARIOS)]
    names += sorted({c for c, _ in summary} - set(names))
    bars = (("nominal", "", "tab:blue"), ("disturbed", "//", "tab:orange"))
    width = 0.38
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    x = np.arange(len(names))
    for ax, key, label in ((axes[0], "rms_e", "RMS ‖e‖ over the run [m]"),
                           (axes[1], "theta_err", mpl("‖Θ̂ − Θ‖ of the final estimate (SI units)"))):
        for k, (s, hatch, color) in enumerate(bars):
            for xi, c in zip(x + (k - 0.5) * width, names):
                run = summary.get((c, s))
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


# (file stem, paper figure, controller, scenario, draw function, quantity)
FIGURES = [
    ("fig01", "Fig. 1", "rfpt-maidcr", "nominal", fig_tracking,
     "nominal vs realised trajectories q₁, q₂ and tracking errors"),
    ("fig02", "Fig. 2", "rfpt-maidcr", "nominal", fig_theta,
     "estimated parameters Θ̂ of oscillators 1 and 2 (true values dotted)"),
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


def save(fig, out_dir, stem, title):
    """Write stem.png and stem.svg via temporary names, so a reader never sees half a file."""
    fig.suptitle(mpl(title), fontsize=11)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".{ext}", dir=out_dir)
        try:
            with os.fdopen(fd, "wb") as f:
                fig.savefig(f, format=ext)
            os.chmod(tmp, 0o644)
            os.replace(tmp, os.path.join(out_dir, f"{stem}.{ext}"))
        except BaseException:
            os.unlink(tmp)
            raise
    plt.close(fig)


def write_json(path, doc):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(
        description="Draw the counterparts of the paper's Figs. 1-11 and an overview figure "
                    "from the results folder of `rfptbench compare`. Writes "
                    "RESULTS_DIR/figures/{fig01..fig11,overview}.{png,svg} and captions.json.")
    ap.add_argument("results_dir", metavar="RESULTS_DIR",
                    help="folder with summary.json and runs/<scenario>/<controller>/trace.csv")
    args = ap.parse_args()
    results = args.results_dir
    prog = os.path.basename(sys.argv[0])
    try:
        summary = load_summary(results)
        traces = {}   # load every needed trace first: fail before writing anything
        for _, _, c, s, _, _ in FIGURES:
            if (c, s) not in traces:
                traces[(c, s)] = Trace(os.path.join(results, "runs", s, c, "trace.csv"))
    except InputError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2

    out_dir = os.path.join(results, "figures")
    os.makedirs(out_dir, exist_ok=True)
    captions = []
    for stem, paper, c, s, draw, quantity in FIGURES:
        title = f"{paper} counterpart — {c}, {s} scenario: {quantity}"
        diverged = (summary.get((c, s)) or {}).get("diverged_at")
        if diverged is not None:
            title += f" (diverged at t = {diverged} s)"
        save(draw(traces[(c, s)], s), out_dir, stem, title)
        captions.append({"file": stem, "paper": paper, "controller": c, "scenario": s,
                         "quantity": quantity, "caption": title})
    title = ("Overview — all controllers, nominal and disturbed scenarios: "
             "RMS tracking error and final parameter error (log scale)")
    save(fig_overview(summary), out_dir, "overview", title)
    captions.append({"file": "overview", "paper": "beyond the paper", "controller": "all",
                     "scenario": "nominal, disturbed", "quantity": "RMS ‖e‖ and ‖Θ̂ − Θ‖",
                     "caption": title})
    write_json(os.path.join(out_dir, "captions.json"), {"figures": captions})
    print(f"{prog}: wrote {len(captions)} figures (PNG and SVG) to {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
