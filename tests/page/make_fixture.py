#!/usr/bin/python3
"""Write a SYNTHETIC results folder for testing tools/figures.py and tools/make_page.py.

TEST-ONLY DATA. Nothing here is simulated: the signals are made-up sinusoids shaped like
real runs, in exactly the layout `rfptbench compare` writes (summary.json, validate.json,
bench.md, runs/<scenario>/<controller>/{trace.csv,summary.json}).  Every file it writes
says so (the controller names are real, the numbers are not).

  /usr/bin/python3 tests/page/make_fixture.py OUT_DIR [--duration 2] [--no-bench]
      [--diverge slotine-li/disturbed | --diverge none]

Videos are written only when the `ffmpeg` command is installed (it is not a dependency);
otherwise the folder has no videos/ and test_page.py should be run with --expect-videos 0.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

import numpy as np

CONTROLLERS = ["pd", "ct", "aidcr", "maidcr", "rfpt", "rfpt-maidcr", "slotine-li"]
SCENARIOS = ["nominal", "disturbed"]
THETA_TRUE = np.array([10, 1, 3, 100, 1, 2, 15, 2, 6, 120, 2, 3], float)
THETA_0 = np.array([5, 2, 7, 110, 0.9, 1.5, 5, 2, 7, 110, 3, 4], float)
COLUMNS = ("t_s,qN1_m,qN2_m,qdN1_mps,qdN2_mps,q1_m,q2_m,qd1_mps,qd2_mps,e1_m,e2_m,"
           "rd1_mps2,rd2_mps2,r1_mps2,r2_mps2,qdd1_mps2,qdd2_mps2,F1_N,F2_N,Fd1_N,Fd2_N,"
           "theta_m1,theta_mu1,theta_muc1,theta_k1,theta_beta1,theta_lambda1,"
           "theta_m2,theta_mu2,theta_muc2,theta_k2,theta_beta2,theta_lambda2").split(",")
H = 1e-4          # control cycle [s]
DECIMATION = 10   # trace rows every 10 cycles
LAMBDA = 10.0
K1, K2 = LAMBDA**2, 2 * LAMBDA

# Made-up error amplitude [m], parameter-tuning time constant [s] (None: no tuning), RFPT?
STYLE = {
    "pd": (2e-2, None, False), "ct": (6e-3, None, False), "aidcr": (3e-3, 1.5, False),
    "maidcr": (2e-3, 3.0, False), "rfpt": (3e-4, None, True),
    "rfpt-maidcr": (1e-4, 1.0, True), "slotine-li": (1.5e-3, 4.0, False),
}


def nominal(t):
    """q_N, q̇_N, q̈_N of SPEC §3, shape (2, n) each."""
    q = np.array([np.sin(t) + 0.3 * np.sin(2.3 * t), 0.8 * np.cos(1.7 * t) + 0.2 * np.sin(3.1 * t)])
    qd = np.array([np.cos(t) + 0.69 * np.cos(2.3 * t), -1.36 * np.sin(1.7 * t) + 0.62 * np.cos(3.1 * t)])
    qdd = np.array([-np.sin(t) - 1.587 * np.sin(2.3 * t),
                    -2.312 * np.cos(1.7 * t) - 1.922 * np.sin(3.1 * t)])
    return q, qd, qdd


def disturbance(t):
    w = np.where((t >= 4) & (t < 8), np.sin(np.pi * (t - 4) / 4), 0.0)
    return np.array([30 * w * np.sin(3 * t), -40 * w * np.cos(2 * t)])


def regressor_force(theta, q, qd, qdd):
    """Y(q, q̇, q̈) Θ per oscillator (SPEC §2), theta shape (12, n)."""
    s = q[0] ** 2 + q[1] ** 2
    f = []
    for i in range(2):
        th = theta[6 * i:6 * i + 6]
        f.append(th[0] * qdd[i] + th[1] * qd[i] * s - th[2] * qd[i] + th[3] * q[i]
                 + th[4] * q[i] ** 3 + th[5] * q[i] ** 5)
    return np.array(f)


def make_run(controller, scenario, duration, diverge_frac):
    amp, tau_theta, rfpt = STYLE[controller]
    n = int(round(duration / H)) // DECIMATION
    t = np.arange(n) * H * DECIMATION
    qN, qdN, qddN = nominal(t)
    disturbed = scenario == "disturbed"
    Fd = disturbance(t) if disturbed else np.zeros((2, n))
    # error: decaying transient + steady ripple (+ a bump in the disturbance window)
    env = amp * (0.25 + 0.75 * np.exp(-t / 1.5))
    if disturbed:
        env = env + amp * (0.3 if rfpt else 3.0) * np.abs(Fd).sum(0) / 40
    e = np.array([env * np.sin(7 * t + 0.3), 0.8 * env * np.cos(5 * t)])
    ed = np.gradient(e, t, axis=1)
    edd = np.gradient(ed, t, axis=1)
    q, qd, qdd = qN - e, qdN - ed, qddN - edd
    rd = qddN + K1 * e + K2 * ed
    r = rd.copy()
    if rfpt:  # adaptive deformation, large early and small late (paper Fig. 3)
        r += np.array([2.0, -1.5])[:, None] * (np.exp(-t / 0.4) + 0.03) * np.sin(40 * t)[None]
    if tau_theta is None:
        theta = np.repeat(THETA_0[:, None], n, axis=1)
    else:
        decay = np.exp(-t / tau_theta) * (1 + 0.1 * np.sin(3 * t))
        theta = THETA_TRUE[:, None] + (THETA_0 - THETA_TRUE)[:, None] * decay[None]
        if disturbed:
            theta += 0.02 * THETA_TRUE[:, None] * Fd[:1] / 30
    F = regressor_force(THETA_TRUE[:, None], q, qd, qdd) - Fd   # m q̈ + … = F + Fd

    diverged_at = None
    if diverge_frac is not None:
        keep = max(2, int(n * diverge_frac))
        diverged_at = round(float(t[keep - 1]), 6)
        t, qN, qdN, q, qd, e, rd, r, qdd, F, Fd, theta = (
            a[..., :keep] for a in (t, qN, qdN, q, qd, e, rd, r, qdd, F, Fd, theta))
        F[:, -1] = np.inf  # the non-finite force that stopped the run
    table = np.vstack([t, qN, qdN, q, qd, e, rd, r, qdd, F, Fd, theta]).T
    assert table.shape[1] == len(COLUMNS)

    def rms(x, mask=None):
        x = np.linalg.norm(x, axis=0) if x.ndim == 2 else x
        x = x if mask is None else x[mask]
        return None if diverged_at is not None or x.size == 0 else float(np.sqrt(np.mean(x**2)))

    T = duration
    late2 = t >= T - 2
    summary = {
        "controller": controller, "scenario": scenario, "duration_s": duration,
        "cycles": int(round(duration / H)), "diverged_at": diverged_at,
        "rms_e": rms(e), "max_e": None if diverged_at else float(np.abs(e).max()),
        "rms_e_early": rms(e, t < 2), "rms_e_late": rms(e, t >= 0.75 * T),
        "rms_e_window": rms(e, (t >= 4) & (t < 8)),
        "rms_def_early": rms(r - rd, t < 2), "rms_def_late": rms(r - rd, late2),
        "rms_F": rms(F),
        "theta_err": None if diverged_at else float(np.linalg.norm(theta[:, -1] - THETA_TRUE)),
        "theta": None if diverged_at else [float(x) for x in theta[:, -1]],
        "timing": {"wall_s": 0.05 * duration, "ns_per_step": 2500.0 + 100 * len(controller),
                   "realtime_factor": 20.0},
        "fixture_note": "SYNTHETIC TEST DATA written by tests/page/make_fixture.py",
    }
    return table, summary


def write_validate(out, runs, duration):
    by = {(r["controller"], r["scenario"]): r for r in runs}

    def get(c, s, k):
        return by[(c, s)][k]

    def check(cid, paper, text, measured, threshold, ok):
        return {"id": cid, "paper": paper, "check": text, "measured": measured,
                "threshold": threshold, "pass": bool(ok)}

    def g(v):  # a diverged run has null metrics
        return "null" if v is None else f"{v:.3g}"

    rm, ct = get("rfpt-maidcr", "nominal", "rms_e"), get("ct", "nominal", "rms_e")
    te = get("rfpt-maidcr", "nominal", "theta_err")
    checks = [
        check("P0", "eq. 1", "MuJoCo plant equals an independent integration of eq. 1",
              "max |Δq| = 3.1e-12 m", "≤ 1e-9 m", True),
        check("C1", "Fig. 1", "rfpt-maidcr nominal rms_e < 1e-3 m and ≤ 0.2 × ct's",
              f"{g(rm)} m vs ct {g(ct)} m", "< 1e-3 m; ≤ 0.2 × ct",
              None not in (rm, ct) and rm < 1e-3 and rm <= 0.2 * ct),
        check("C2", "Fig. 2", "rfpt-maidcr nominal theta_err ≤ 0.5 × initial",
              g(te), "≤ 9.29", te is not None and te <= 9.29),
    ]
    for cid, paper in (("C3", "Fig. 3"), ("C4", "Figs. 4–5")):
        checks.append(check(cid, paper, "synthetic placeholder", "fixture", "fixture", True))
    window_ok = duration >= 8  # the 4–8 s window needs a long enough run
    for cid, paper in (("C5", "Figs. 6–8"), ("C6", "Figs. 9–11"), ("C7", "Conclusions")):
        checks.append(check(cid, paper, "needs the 4–8 s disturbance window",
                            "window covered" if window_ok else "run shorter than 8 s",
                            "fixture", window_ok))
    doc = {"all_pass": all(c["pass"] for c in checks), "checks": checks,
           "fixture_note": "SYNTHETIC TEST DATA"}
    with open(os.path.join(out, "validate.json"), "w") as f:
        json.dump(doc, f, indent=1, ensure_ascii=False)


BENCH_MD = """# Run time (SYNTHETIC TEST DATA from tests/page/make_fixture.py)

| controller | ns/step | steps/s | real-time factor |
|---|---:|---:|---:|
| pd | 2 700 | 370 k | 37 |
| rfpt-maidcr | 3 600 | 278 k | 28 |
| slotine-li | 3 500 | 286 k | 29 |

Measured with `make bench` on **nothing** — these numbers are invented.
"""


def write_videos(out, duration):
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        print("make_fixture: no ffmpeg command, writing no videos", file=sys.stderr)
        return 0
    os.makedirs(os.path.join(out, "videos"), exist_ok=True)
    for s in SCENARIOS:
        subprocess.run([ffmpeg, "-loglevel", "error", "-y", "-f", "lavfi", "-i",
                        f"testsrc=size=320x240:rate=30:duration={duration}",
                        "-pix_fmt", "yuv420p", "-c:v", "libx264", "-movflags", "+faststart",
                        os.path.join(out, "videos", f"{s}.mp4")], check=True)
    return 2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("--duration", type=float, default=2.0, help="run length [s] (default 2)")
    ap.add_argument("--no-bench", action="store_true", help="omit bench.md")
    ap.add_argument("--diverge", default="slotine-li/disturbed",
                    help="CONTROLLER/SCENARIO made to diverge at 60%% of the run, or 'none' "
                         "(default slotine-li/disturbed)")
    a = ap.parse_args()
    out = a.out_dir
    os.makedirs(out, exist_ok=True)
    runs = []
    for s in SCENARIOS:
        for c in CONTROLLERS:
            frac = 0.6 if a.diverge == f"{c}/{s}" else None
            table, summary = make_run(c, s, a.duration, frac)
            d = os.path.join(out, "runs", s, c)
            os.makedirs(d, exist_ok=True)
            np.savetxt(os.path.join(d, "trace.csv"), table, delimiter=",", fmt="%.9g",
                       header=",".join(COLUMNS), comments="")
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump(summary, f, indent=1)
            runs.append(summary)
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump({"runs": runs}, f, indent=1)
    write_validate(out, runs, a.duration)
    if not a.no_bench:
        with open(os.path.join(out, "bench.md"), "w") as f:
            f.write(BENCH_MD)
    nvid = write_videos(out, a.duration)
    print(f"make_fixture: wrote synthetic results to {out} "
          f"({len(runs)} runs of {a.duration:g} s, {nvid} videos)")


if __name__ == "__main__":
    main()
