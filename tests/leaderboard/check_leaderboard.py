#!/usr/bin/python3
"""`rfptbench leaderboard` against an independent implementation of method §10.1.

  /usr/bin/python3 tests/leaderboard/check_leaderboard.py RFPTBENCH WORK_DIR

Runs two small sweeps with the binary (a scenario list × a noise axis, and a cell where rfpt
diverges in every replicate), then `rfptbench leaderboard` on both stores, and recomputes
every number of leaderboard.json from the SQLite stores alone (sqlite3 + numpy; nothing of
the C++ code): the medians, the normalisers, the normalised scores, the profiles, their
areas, the share of cells won, the IQM of the per-run scores, P(k beats k'), the divergence
rates and their Wilson intervals, and the stratified bootstrap intervals from the documented
stream (SplitMix64, seed 0, per resample and cell R draws of next() mod R; docs/method.md
§10.1). Every number must agree to 1e-9 (relative to max(1, |value|)); +inf is null in the
JSON. Then tools/leaderboard_figures.py draws the figures. Exits 1 with one line per
mismatch.
"""
import json
import math
import os
import shutil
import sqlite3
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES = os.path.join(HERE, "..", "..", "tools", "leaderboard_figures.py")
TOL = 1e-9
INF = math.inf
RESAMPLES, SEED = 2000, 0
MASK = (1 << 64) - 1

SWEEP_A = """
description = "leaderboard test: two scenarios x two noise levels"
scenario = ["nominal", "noise"]
controllers = ["pd", "aidcr", "rfpt", "rfpt-maidcr"]
replicates = 4
seed = 3
duration = 0.3
[[axis]]
key = "sensor.noise_q"
values = [0.0, 2e-4]
"""
SWEEP_B = """
description = "leaderboard test: rfpt diverges"
scenario = "delay"
controllers = ["pd", "aidcr", "rfpt", "rfpt-maidcr"]
replicates = 4
duration = 0.3
[[axis]]
key = "gains.rfpt.rfpt_Kc"
values = [1e12]
"""


# ------------------------------------------------------------------ §10.1, written afresh
def splitmix64(seed, count):
    """The first `count` outputs of SplitMix64 from `seed` (Vigna's reference code): output
    i mixes the state seed + (i + 1) · 0x9E3779B97F4A7C15 mod 2^64."""
    out = []
    state = seed
    for _ in range(count):
        state = (state + 0x9E3779B97F4A7C15) & MASK
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        out.append(z ^ (z >> 31))
    return out


def median(values):
    v = sorted(values)
    n = len(v)
    if n % 2:
        return v[n // 2]
    a, b = v[n // 2 - 1], v[n // 2]
    if b == INF:
        return INF
    return a + 0.5 * (b - a)


def ratio(x, best):
    if best == INF:
        return INF
    if best == 0:
        return 1.0 if x == 0 else INF
    return x / best


def iqm(values):
    v = np.sort(np.asarray(values, dtype=float))
    cut = len(v) // 4
    kept = v[cut:len(v) - cut]
    return INF if np.isinf(kept).any() else float(np.mean(kept))


def quantile7(sorted_values, q):
    pos = q * (len(sorted_values) - 1)
    lo = math.floor(pos)
    f = pos - lo
    if f == 0:
        return sorted_values[lo]
    a, b = sorted_values[lo], sorted_values[lo + 1]
    return INF if b == INF else a + f * (b - a)


def interval(stats):
    s = sorted(stats)
    return [quantile7(s, 0.025), quantile7(s, 0.975)]


def wilson(d, n):
    z = 1.959963984540054
    p = d / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z / den * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return [max(0.0, centre - half), min(1.0, centre + half)]


def read_cells(stores, metric):
    """[(store index, cell, {controller: [x per replicate]})], stores as given, cells by
    index; x = +inf for a diverged run."""
    cells = []
    for s, path in enumerate(stores):
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        rows = db.execute(f'SELECT cell, controller, replicate, status, "{metric}" FROM runs')
        by_cell = {}
        for cell, ctrl, rep, status, x in rows:
            by_cell.setdefault(cell, {}).setdefault(ctrl, {})[rep] = (
                INF if status == "diverged" else float(x))
        db.close()
        for cell in sorted(by_cell):
            per = by_cell[cell]
            cells.append((s, cell, {c: [per[c][r] for r in sorted(per[c])] for c in per}))
    return cells


def leaderboard(stores, metric):
    cells = read_cells(stores, metric)
    ctrls = sorted(cells[0][2])
    R = len(cells[0][2][ctrls[0]])
    C = len(cells)
    med = [{k: median(x[k]) for k in ctrls} for _, _, x in cells]
    best = [min(m.values()) for m in med]
    score = [{k: ratio(med[c][k], best[c]) for k in ctrls} for c in range(C)]
    finite = [z for c in range(C) for z in score[c].values() if z != INF]
    tau_max = max([1.0] + finite)
    out = {"cells": [], "entries": {}, "tau_max": tau_max}
    for c, (s, cell, x) in enumerate(cells):
        out["cells"].append({"store": s, "cell": cell, "best_median": best[c],
                             "median": med[c], "score": score[c]})
    L = math.log10(tau_max)
    # per-run scores and raw values, [k] -> array over (cell, replicate) cell-major
    srun = {k: np.array([ratio(cells[c][2][k][r], best[c]) for c in range(C) for r in range(R)])
            for k in ctrls}
    xrun = {k: np.array([cells[c][2][k][r] for c in range(C) for r in range(R)]) for k in ctrls}
    for k in ctrls:
        zs = sorted(score[c][k] for c in range(C))
        steps_tau, steps_rho = [], []
        for z in zs:
            if z == INF:
                continue
            rho = sum(1 for w in zs if w <= z) / C
            if steps_tau and steps_tau[-1] == z:
                continue
            steps_tau.append(z)
            steps_rho.append(rho)
        share = sum(1 for z in zs if z <= 1) / C
        # the area under the step function rho(10^s) on [0, L], integrated step by step
        if L > 0:
            area, prev_s, prev_rho = 0.0, 0.0, 0.0
            for t, rho in zip(steps_tau, steps_rho):
                sp = math.log10(t)
                area += prev_rho * (sp - prev_s)
                prev_s, prev_rho = sp, rho
            area += prev_rho * (L - prev_s)
            area /= L
        else:
            area = share
        d = int(np.isinf(xrun[k]).sum())
        out["entries"][k] = {"iqm": iqm(srun[k]), "share_won": share, "profile_area": area,
                             "profile_tau": steps_tau, "profile_rho": steps_rho,
                             "runs": C * R, "diverged": d, "divergence_rate": d / (C * R),
                             "divergence_wilson95": wilson(d, C * R)}

    def p_beats(xa, xb):
        return float(((xa < xb) + 0.5 * (xa == xb)).mean())

    out["p"] = {(a, b): p_beats(xrun[a], xrun[b]) for a in ctrls for b in ctrls}
    # the stratified bootstrap: one stream, resample-major, cells in order, R draws each
    draws = np.array(splitmix64(SEED, RESAMPLES * C * R), dtype=np.uint64)
    picks = (draws % np.uint64(R)).astype(np.int64).reshape(RESAMPLES, C, R)
    base = (np.arange(C) * R)[None, :, None]
    flat = (picks + base).reshape(RESAMPLES, C * R)
    iqm_b = {k: [iqm(srun[k][flat[b]]) for b in range(RESAMPLES)] for k in ctrls}
    for k in ctrls:
        out["entries"][k]["iqm_ci95"] = interval(iqm_b[k])
    out["p_ci"] = {}
    for a in ctrls:
        for b in ctrls:
            xa, xb = xrun[a][flat], xrun[b][flat]
            stats = ((xa < xb) + 0.5 * (xa == xb)).mean(axis=1)
            out["p_ci"][(a, b)] = interval([float(v) for v in stats])
    return out, ctrls, R, C


# ------------------------------------------------------------------ comparison
def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"check_leaderboard: FAIL: {' '.join(args)} exited {r.returncode}: "
              f"{r.stderr.strip()}", file=sys.stderr)
        sys.exit(1)
def close(want, got):
    if got is None:
        return want == INF
    if want == INF:
        return False
    return abs(want - got) <= TOL * max(1.0, abs(want))


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    binary, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    stores = []
    for name, text in (("a", SWEEP_A), ("b", SWEEP_B)):
        path = os.path.join(work, f"{name}.toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        db = os.path.join(work, f"{name}.sqlite")
        run([binary, "sweep", path, "--jobs", "2", "--db", db])
        stores.append(db)
    out = os.path.join(work, "board")
    run([binary, "leaderboard", *stores, "--out", out])
    with open(os.path.join(out, "leaderboard.json"), encoding="utf-8") as f:
        doc = json.load(f)

    errors = []

    def check(what, want, got):
        if isinstance(want, (list, tuple)):
            if not isinstance(got, list) or len(got) != len(want):
                errors.append(f"{what}: {got!r}, expected {len(want)} values {want!r}")
                return
            for i, (w, g) in enumerate(zip(want, got)):
                check(f"{what}[{i}]", w, g)
        elif not close(want, got):
            errors.append(f"{what}: {got!r}, expected {want!r}")

    want, ctrls, R, C = leaderboard(stores, "rms_e")
    if sorted(doc["controllers"]) != ctrls:
        errors.append(f"controllers {doc['controllers']}, the stores have {ctrls}")
        ctrls = []
    order = doc["controllers"]
    if doc["metric"] != "rms_e" or doc["replicates"] != R or len(doc["cells"]) != C:
        errors.append(f"metric/replicates/cells: {doc['metric']}, {doc['replicates']}, "
                      f"{len(doc['cells'])}; expected rms_e, {R}, {C}")
    if doc["bootstrap"]["resamples"] != RESAMPLES or doc["bootstrap"]["seed"] != SEED:
        errors.append(f"bootstrap {doc['bootstrap']}")
    check("tau_max", want["tau_max"], doc["tau_max"])
    for c, (w, g) in enumerate(zip(want["cells"], doc["cells"])):
        if (w["store"], w["cell"]) != (g["store"], g["cell"]):
            errors.append(f"cells[{c}] is store {g['store']} cell {g['cell']}, expected "
                          f"store {w['store']} cell {w['cell']}")
        check(f"cells[{c}].best_median", w["best_median"], g["best_median"])
        check(f"cells[{c}].median", [w["median"][k] for k in order], g["median"])
        check(f"cells[{c}].score", [w["score"][k] for k in order], g["score"])
    got_entries = {e["controller"]: e for e in doc["entries"]}
    for k in ctrls:
        for key, value in want["entries"][k].items():
            check(f"{k}.{key}", value, got_entries[k][key])
    for i, a in enumerate(order if ctrls else []):
        for j, b in enumerate(order):
            check(f"p_beats[{a}][{b}]", want["p"][(a, b)], doc["p_beats"][i][j])
            check(f"p_beats_ci95[{a}][{b}]", want["p_ci"][(a, b)],
                  [doc["p_beats_ci95_lo"][i][j], doc["p_beats_ci95_hi"][i][j]])
    # the ranking: by IQM, then the share of cells won
    ranking = sorted(order if ctrls else [], key=lambda k: (want["entries"][k]["iqm"],
                                           -want["entries"][k]["share_won"]))
    if ctrls and doc["ranking"] != ranking:
        errors.append(f"ranking {doc['ranking']}, expected {ranking}")
    if ctrls and not (doc["verdict"].startswith(f"Over {C} cells") and
                      f"), {ranking[0]} has the lowest" in doc["verdict"]):
        errors.append(f"verdict does not open with the cells and the first by IQM: "
                      f"{doc['verdict'][:120]!r}")
    # the test must exercise what it checks: a diverged median, a random cell, both stores
    if not any(z is None for cell in doc["cells"] for z in cell["score"]):
        errors.append("no diverged median in the fixture: the +inf paths are untested")
    if not any(e["diverged"] for e in doc["entries"]):
        errors.append("no diverged run in the fixture")
    if ctrls and not any(doc["p_beats_ci95_lo"][i][j] < doc["p_beats_ci95_hi"][i][j]
                         for i in range(len(order)) for j in range(len(order)) if i != j):
        errors.append("every P(k beats k') interval is a point: its bootstrap is untested")
    if doc["repeated_cells"] in (0, C):
        errors.append(f"repeated_cells {doc['repeated_cells']} of {C}: expected some random "
                      "cells and some repeated ones")

    r = subprocess.run([sys.executable, FIGURES, out], capture_output=True, text=True)
    if r.returncode != 0:
        errors.append(f"leaderboard_figures.py exited {r.returncode}: {r.stderr.strip()}")
    else:
        for stem in ("profile", "p_beats"):
            if not os.path.exists(os.path.join(out, stem + ".png")):
                errors.append(f"leaderboard_figures.py wrote no {stem}.png")

    for e in errors[:40]:
        print(f"check_leaderboard: FAIL: {e}", file=sys.stderr)
    if len(errors) > 40:
        print(f"check_leaderboard: FAIL: … and {len(errors) - 40} more", file=sys.stderr)
    if errors:
        return 1
    n = sum(len(v) if isinstance(v, list) else 1 for e in want["entries"].values()
            for v in e.values())
    print(f"check_leaderboard: OK: {C} cells x {len(ctrls)} controllers x {R} replicates; "
          f"{n} per-controller numbers, {2 * C * len(ctrls) + C} cell numbers and "
          f"{3 * len(ctrls) ** 2} matrix numbers agree to {TOL:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
