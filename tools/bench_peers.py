#!/usr/bin/python3
"""make bench-peers: the paper's kind of Scilab loop and a GNU Octave one beside `rfptbench run`.

Runs bench/peers/closed_loop.sci (scilab-cli), bench/peers/closed_loop.m (octave-cli) and
`rfptbench run` (with its default trace) on the same scenario and duration, interleaved: in
each repetition every controller runs once in every tool, the tools' order rotating from one
repetition to the next. Then it checks that every peer run's rms_e agrees with rfptbench's to
--tolerance (relative), and writes OUT/bench-peers.json and OUT/bench-peers.md atomically.

What is timed: for a peer, its loop alone (tic/toc inside the program, start-up and parsing
outside), divided by the cycles; for rfptbench, the ns_per_step of its summary.json (its
episode loop: engine, controller, metrics and the trace); for every tool, also the whole
process from start to exit.

Usage: tools/bench_peers.py [--rfptbench build/bin/rfptbench] [--out results]
         [--duration 2] [--repetitions 3] [--controllers rfpt-maidcr,pd] [--scenario nominal]
Exit: 0 done; 1 a tool failed or an rms_e disagreed (nothing written); 2 bad input.
"""
import argparse
import datetime
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEERS_DIR = os.path.join(ROOT, "bench", "peers")
CONTROLLERS = ("rfpt-maidcr", "pd")      # what the peers implement
SCENARIOS = ("nominal", "disturbed")
H = 1e-4                                 # the plant's time step [s] (models/coupled_vdp.xml)
MAX_DURATION = 20.0                      # the scenarios' length [s]
TARGET_CONTROLLER, TARGET_RATIO = "rfpt-maidcr", 100.0   # issue 27: run >= 100x Scilab
PACKAGES = {"scilab": "scilab-cli", "octave": "octave"}
LABELS = {"rfptbench": "rfptbench run", "scilab": "Scilab loop", "octave": "Octave loop"}


class BadInput(Exception):
    """Exit 2: the command line or the environment cannot give a measurement."""


class RunFailed(Exception):
    """Exit 1: a tool failed, or the numbers do not agree."""


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="bench_peers.py", description=__doc__.splitlines()[0],
        epilog="The peers need `make deps-peers` (Debian's scilab-cli and octave).")
    p.add_argument("--rfptbench", default=os.path.join(ROOT, "build", "bin", "rfptbench"),
                   help="the rfptbench binary (default: build/bin/rfptbench)")
    p.add_argument("--out", default=os.path.join(ROOT, "results"),
                   help="folder for bench-peers.json and bench-peers.md (default: results)")
    p.add_argument("--duration", type=float, default=2.0,
                   help="simulated seconds of every run, the same in every tool (default 2: "
                        "20 000 cycles; at most 20)")
    p.add_argument("--repetitions", type=int, default=3,
                   help="runs of each (tool, controller), interleaved (default 3)")
    p.add_argument("--controllers", default=",".join(CONTROLLERS),
                   help="comma-separated subset of rfpt-maidcr,pd (default: both)")
    p.add_argument("--scenario", default="nominal", help="nominal (default) or disturbed")
    p.add_argument("--peers", default="scilab,octave",
                   help="comma-separated subset of scilab,octave (default: both)")
    p.add_argument("--scilab", default="scilab-cli", help="the Scilab binary (scilab-cli)")
    p.add_argument("--octave", default="octave-cli", help="the Octave binary (octave-cli)")
    p.add_argument("--tolerance", type=float, default=1e-9,
                   help="largest relative difference of rms_e allowed (default 1e-9)")
    return p.parse_args(argv)


def check_args(a):
    """The checked configuration, or BadInput naming the first problem."""
    if not (math.isfinite(a.duration) and 0 < a.duration <= MAX_DURATION):
        raise BadInput(f"--duration must be in (0, {MAX_DURATION:g}] s, not {a.duration!r}")
    cycles = int(math.floor(a.duration / H + 0.5))
    if cycles < 1:
        raise BadInput(f"--duration {a.duration!r} s is less than one cycle (h = {H:g} s)")
    if a.repetitions < 1:
        raise BadInput(f"--repetitions must be at least 1, not {a.repetitions}")
    if not (math.isfinite(a.tolerance) and a.tolerance >= 0):
        raise BadInput(f"--tolerance must be a non-negative number, not {a.tolerance!r}")
    controllers = [c for c in a.controllers.split(",") if c]
    for c in controllers:
        if c not in CONTROLLERS:
            raise BadInput(f"controller {c!r}: the peers implement {', '.join(CONTROLLERS)}")
    if not controllers or len(set(controllers)) != len(controllers):
        raise BadInput(f"--controllers {a.controllers!r}: name each controller once")
    if a.scenario not in SCENARIOS:
        raise BadInput(f"scenario {a.scenario!r}: the peers implement {', '.join(SCENARIOS)}")
    peers = [t for t in a.peers.split(",") if t]
    for t in peers:
        if t not in PACKAGES:
            raise BadInput(f"peer {t!r}: choose from scilab, octave")
    if not peers or len(set(peers)) != len(peers):
        raise BadInput(f"--peers {a.peers!r}: name each peer once")
    binaries = {"rfptbench": a.rfptbench, "scilab": a.scilab, "octave": a.octave}
    paths = {}
    for tool in ["rfptbench"] + peers:
        found = shutil.which(binaries[tool])
        if found is None:
            hint = ("make build builds it" if tool == "rfptbench"
                    else "make deps-peers installs it")
            raise BadInput(f"{binaries[tool]} not found ({hint})")
        paths[tool] = found
    out = os.path.abspath(a.out)
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        raise BadInput(f"cannot create the output folder {out}: {e.strerror}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise BadInput(f"cannot write to the output folder {out}")
    return {"cycles": cycles, "controllers": controllers, "peers": peers, "paths": paths,
            "out": out}


def parse_peer_line(tool, text):
    """The key=value line a peer prints (its last one starting with peer=)."""
    lines = [ln for ln in text.splitlines() if ln.startswith("peer=")]
    if not lines:
        raise RunFailed(f"{tool} printed no result line")
    fields = dict(kv.split("=", 1) for kv in lines[-1].split())
    try:
        return {"cycles": int(fields["cycles"]), "loop_s": float(fields["loop_s"]),
                "rms_e": float(fields["rms_e"]), "max_e": float(fields["max_e"]),
                "rms_F": float(fields["rms_F"]), "theta_err": float(fields["theta_err"])}
    except (KeyError, ValueError) as e:
        raise RunFailed(f"{tool}: malformed result line {lines[-1]!r} ({e})") from None


def peer_command(tool, path, controller, scenario, duration):
    args = f"'{controller}', '{scenario}', {duration!r}"
    if tool == "scilab":
        sci = os.path.join(PEERS_DIR, "closed_loop.sci")
        return [path, "-nb", "-quit", "-e", f"exec('{sci}', -1); closed_loop({args})"]
    return [path, "--norc", "--no-history", "--no-window-system", "-q", "--path", PEERS_DIR,
            "--eval", f"closed_loop({args})"]


def last_line(text):
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else "(no output)"


def run_once(tool, path, controller, scenario, duration, work):
    """One run: its numbers, per-cycle time of its loop and whole-process time."""
    if tool == "rfptbench":
        out = os.path.join(work, "run")
        cmd = [path, "run", "-c", controller, "-s", scenario, "--duration", repr(duration),
               "--out", out]
    else:
        cmd = peer_command(tool, path, controller, scenario, duration)
    start = time.perf_counter()
    r = subprocess.run(cmd, cwd=ROOT, stdin=subprocess.DEVNULL, capture_output=True,
                       text=True, check=False)
    process_s = time.perf_counter() - start
    if r.returncode != 0:
        raise RunFailed(f"{LABELS[tool]} failed on {controller}/{scenario} (exit "
                        f"{r.returncode}): {last_line(r.stderr or r.stdout)}")
    if tool == "rfptbench":
        try:
            with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            res = {k: s[k] for k in ("rms_e", "max_e", "rms_F", "theta_err")}
            res["cycles"] = int(s["cycles_run"])
            res["loop_ns_per_cycle"] = float(s["timing"]["ns_per_step"])
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise RunFailed(f"rfptbench run wrote no usable summary.json ({e})") from None
        if s.get("diverged_at") is not None:
            raise RunFailed(f"rfptbench run: {controller}/{scenario} diverged")
        shutil.rmtree(out)
    else:
        res = parse_peer_line(LABELS[tool], r.stdout)
        res["loop_ns_per_cycle"] = res.pop("loop_s") * 1e9 / max(res["cycles"], 1)
    res["process_s"] = process_s
    return res


def relative(a, b):
    if a == b:
        return 0.0
    return abs(a - b) / abs(b) if b != 0 else math.inf


def check_agreement(runs, tolerance):
    """Every peer run against rfptbench's run of the same controller and repetition.

    Returns the largest relative difference of rms_e; raises RunFailed (one line) on the
    first run beyond the tolerance or of another cycle count."""
    reference = {(r["controller"], r["repetition"]): r for r in runs if r["tool"] == "rfptbench"}
    worst = 0.0
    for r in runs:
        ref = reference[(r["controller"], r["repetition"])]
        if r["cycles"] != ref["cycles"]:
            raise RunFailed(f"{LABELS[r['tool']]} ran {r['cycles']} cycles of {r['controller']}, "
                            f"rfptbench {ref['cycles']}")
        d = relative(r["rms_e"], ref["rms_e"])
        r["rms_e_relative_difference"] = d
        if not d <= tolerance:
            raise RunFailed(f"{LABELS[r['tool']]}'s rms_e of {r['controller']} "
                            f"{r['rms_e']!r} disagrees with rfptbench's {ref['rms_e']!r} "
                            f"(relative {d:.3g} > {tolerance:g}, repetition {r['repetition']})")
        worst = max(worst, d)
    return worst


def spread(values):
    return {"min": min(values), "median": statistics.median(values), "max": max(values)}


def summarise(runs, controllers, tools):
    """Per controller and tool: the spread of the loop's per-cycle time and of the process
    time over the repetitions; per peer, its per-cycle time over rfptbench's, pairing the
    runs of one repetition, and its fastest run over rfptbench's fastest."""
    out = {}
    for c in controllers:
        by_tool = {t: [r for r in runs if r["controller"] == c and r["tool"] == t]
                   for t in tools}
        entry = {}
        for t, rs in by_tool.items():
            entry[t] = {"loop_ns_per_cycle": spread([r["loop_ns_per_cycle"] for r in rs]),
                        "process_s": spread([r["process_s"] for r in rs]),
                        "rms_e": rs[0]["rms_e"], "runs": len(rs)}
        ref = {r["repetition"]: r["loop_ns_per_cycle"] for r in by_tool["rfptbench"]}
        for t in tools:
            if t != "rfptbench":
                entry[t]["times_rfptbench"] = spread(
                    [r["loop_ns_per_cycle"] / ref[r["repetition"]] for r in by_tool[t]])
                entry[t]["times_rfptbench_fastest"] = (
                    entry[t]["loop_ns_per_cycle"]["min"] /
                    entry["rfptbench"]["loop_ns_per_cycle"]["min"])
        out[c] = entry
    return out


def package_version(tool):
    if tool not in PACKAGES:
        return None
    r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", PACKAGES[tool]],
                       capture_output=True, text=True, check=False)
    return f"{PACKAGES[tool]} {r.stdout.strip()}" if r.returncode == 0 else None


def loadavg():
    try:
        return list(os.getloadavg())
    except OSError:
        return None


def fmt_time_ns(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.3g} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.3g} µs"
    return f"{ns:.0f} ns"


def fmt_load(values):
    return "unknown" if values is None else ", ".join(f"{v:.2f}" for v in values)


def fmt_spread(s, f):
    return f"{f(s['median'])} ({f(s['min'])} – {f(s['max'])})"


def markdown(report):
    cfg = report["config"]
    lines = [
        "# The paper's Scilab loop (and Octave's) beside `rfptbench run`",
        "",
        f"`make bench-peers` (`tools/bench_peers.py`) on {report['date']}: scenario "
        f"`{cfg['scenario']}`, {cfg['duration_s']:g} s = {cfg['cycles']} cycles per run, "
        f"{cfg['repetitions']} interleaved repetitions of every (tool, controller); "
        f"{report['host']['cpus']} CPUs, load average (1, 5, 15 min) "
        f"{fmt_load(report['host']['loadavg_start'])} at the start and "
        f"{fmt_load(report['host']['loadavg_end'])} at the end (other work on the machine "
        "makes every wall time an upper bound).",
        "",
        "Per cycle: the peers' loop alone (tic/toc inside the program); rfptbench's "
        "`ns_per_step` from summary.json (its episode loop, with the default trace). Whole "
        "process: start to exit, start-up included. Median (min – max) over the repetitions.",
        "",
        "The ratio column divides a peer's per-cycle time by rfptbench's in the same "
        "repetition (median, min – max) and, last, its fastest run by rfptbench's fastest.",
        "",
        "| controller | tool | per cycle | whole process | × rfptbench per cycle | rms_e |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for c, entry in report["summary"].items():
        for t, s in entry.items():
            ratio = (fmt_spread(s["times_rfptbench"], lambda x: f"{x:.1f}×") +
                     f"; {s['times_rfptbench_fastest']:.1f}×"
                     if "times_rfptbench" in s else "1")
            name = LABELS[t] + (f" ({report['tools'][t]})" if report["tools"].get(t) else "")
            lines.append(f"| {c} | {name} | {fmt_spread(s['loop_ns_per_cycle'], fmt_time_ns)} "
                         f"| {fmt_spread(s['process_s'], lambda x: f'{x:.2f} s')} | {ratio} "
                         f"| {s['rms_e']:.12e} |")
    a = report["agreement"]
    lines += ["", f"Agreement: every peer run's rms_e is rfptbench's to a relative "
              f"{a['max_relative_difference']:.3g} (tolerance {a['tolerance']:g})."]
    tg = report["target"]
    if tg is not None:
        verdict = "met" if tg["met"] else "not met"
        lines += ["", f"Target (issue 27): `rfptbench run` ≥ {tg['ratio']:g}× faster per cycle "
                  f"than the Scilab loop on {tg['controller']}: {tg['measured']['median']:.1f}× "
                  f"(median; {tg['measured']['min']:.1f}× – {tg['measured']['max']:.1f}× over "
                  f"the repetitions; fastest over fastest {tg['fastest']:.1f}×): "
                  f"**{verdict}**."]
    return "\n".join(lines) + "\n"


def write_atomically(out, files):
    """Every file to a temporary name in `out` first, then all renamed: no half-written
    report, and a failure leaves the old ones in place."""
    temps = []
    try:
        for name, text in files.items():
            fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=out)
            temps.append((tmp, name))
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(text)
        for tmp, name in temps:
            os.chmod(tmp, 0o644)
            os.replace(tmp, os.path.join(out, name))
    finally:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.unlink(tmp)


def measure(args, cfg):
    tools = ["rfptbench"] + cfg["peers"]
    runs = []
    start_load = loadavg()
    with tempfile.TemporaryDirectory(prefix="bench_peers.") as work:
        for rep in range(args.repetitions):
            order = tools[rep % len(tools):] + tools[:rep % len(tools)]
            for c in cfg["controllers"]:
                for t in order:
                    res = run_once(t, cfg["paths"][t], c, args.scenario, args.duration, work)
                    res.update(tool=t, controller=c, repetition=rep, order=len(runs))
                    runs.append(res)
                    print(f"bench_peers: {rep + 1}/{args.repetitions} {c:12s} {LABELS[t]:14s} "
                          f"{fmt_time_ns(res['loop_ns_per_cycle']):>9s}/cycle, "
                          f"{res['process_s']:.2f} s process, rms_e {res['rms_e']:.12e}",
                          flush=True)
    worst = check_agreement(runs, args.tolerance)
    summary = summarise(runs, cfg["controllers"], tools)
    target = None
    if TARGET_CONTROLLER in summary and "scilab" in summary[TARGET_CONTROLLER]:
        measured = summary[TARGET_CONTROLLER]["scilab"]["times_rfptbench"]
        target = {"controller": TARGET_CONTROLLER, "ratio": TARGET_RATIO,
                  "measured": measured, "met": measured["median"] >= TARGET_RATIO,
                  "fastest": summary[TARGET_CONTROLLER]["scilab"]["times_rfptbench_fastest"]}
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "config": {"scenario": args.scenario, "duration_s": args.duration,
                   "cycles": cfg["cycles"], "repetitions": args.repetitions,
                   "controllers": cfg["controllers"], "tools": tools},
        "host": {"cpus": os.cpu_count(), "loadavg_start": start_load,
                 "loadavg_end": loadavg()},
        "tools": {t: package_version(t) for t in tools},
        "timing": {"rfptbench": "ns_per_step of summary.json: the episode loop with the "
                                "default trace", "peers": "tic/toc around the loop, per cycle",
                   "process_s": "each tool's whole process, start to exit"},
        "agreement": {"metric": "rms_e", "tolerance": args.tolerance,
                      "max_relative_difference": worst},
        "target": target,
        "summary": summary,
        "runs": runs,
    }


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        cfg = check_args(args)
        report = measure(args, cfg)
    except BadInput as e:
        print(f"bench_peers: error: {e}", file=sys.stderr)
        return 2
    except RunFailed as e:
        print(f"bench_peers: error: {e}", file=sys.stderr)
        return 1
    write_atomically(cfg["out"], {"bench-peers.json": json.dumps(report, indent=1) + "\n",
                                  "bench-peers.md": markdown(report)})
    tg = report["target"]
    if tg is not None:
        print(f"bench_peers: rfptbench run is {tg['measured']['median']:.1f}x faster per cycle "
              f"than the Scilab loop on {tg['controller']} (target {tg['ratio']:g}x: "
              f"{'met' if tg['met'] else 'not met'})")
    print(f"bench_peers: wrote {os.path.join(cfg['out'], 'bench-peers.json')}, bench-peers.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
