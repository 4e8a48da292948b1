#!/usr/bin/python3
"""tools/bench_peers.py (make bench-peers) on recorded tool outputs: no Scilab or Octave needed.

  /usr/bin/python3 tests/tools/test_bench_peers.py

Stand-ins for scilab-cli, octave-cli and rfptbench replay what the real tools printed and
wrote for 0.2 s of `nominal` (bench/peers/closed_loop.{sci,m} and `rfptbench run`,
2026-12-18), and log each call. Checks: --help; the runs interleaved (each repetition runs
every tool for every controller, the tools' order rotating); per-cycle times from the peers'
loop_s and rfptbench's ns_per_step, with their spread, the ratio per repetition and
fastest over fastest; the target's verdict; both reports written and no temporary file
left; an rms_e 2e-9 away (relative) is refused with exit 1 and one line and leaves the old
reports as they were, 5e-10 away passes; a failing peer and a cycle count that differs are
exit 1; bad input is exit 2 with one line and writes nothing.  Exits 1 on any failure.
"""
import json
import os
import stat
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "bench_peers.py")

# What the tools printed / wrote (rms_e, max_e, rms_F, theta_err of 2000 cycles).
RECORDED = {
    "rfpt-maidcr": (0.0008726720905229608, 0.0011446705207259766, 60.465986611902565,
                    17.430155130580594),
    "pd": (0.02391234852222318, 0.0479632573668245, 37.672256246644366, 18.581173267584585),
}

# One stand-in, specialised by its file name. Per (tool, controller) the k-th call (k = 0, 1,
# 2) reports a loop of 0.2, 0.4, 0.6 s for a peer (100, 200, 300 µs a cycle) and rfptbench
# 1600 ns a cycle. FAKE_SCALE_<TOOL> multiplies the reported rms_e, FAKE_FAIL_<TOOL> makes
# it fail, FAKE_CYCLES_<TOOL> changes the cycle count it reports.
FAKE = r'''#!/usr/bin/python3
import json, os, re, sys
RECORDED = %r
tool = os.path.basename(sys.argv[0])
args = sys.argv[1:]
log = os.environ["FAKE_LOG"]
if tool == "rfptbench":
    controller = args[args.index("-c") + 1]
else:
    controller = re.search(r"closed_loop\('([^']*)'", " ".join(args)).group(1)
calls = [l.split() for l in open(log)] if os.path.exists(log) else []
k = sum(1 for t, c in calls if t == tool and c == controller)
with open(log, "a") as f:
    f.write(f"{tool} {controller}\n")
key = tool.upper().replace("-", "_")
if os.environ.get("FAKE_FAIL_" + key):
    sys.stderr.write("error: something broke\n")
    sys.exit(1)
rms_e, max_e, rms_F, theta_err = RECORDED[controller]
rms_e *= float(os.environ.get("FAKE_SCALE_" + key, "1"))
cycles = int(os.environ.get("FAKE_CYCLES_" + key, "2000"))
if tool == "rfptbench":
    out = args[args.index("--out") + 1]
    os.makedirs(out)
    json.dump({"rms_e": rms_e, "max_e": max_e, "rms_F": rms_F, "theta_err": theta_err,
               "cycles": cycles, "cycles_run": cycles, "diverged_at": None,
               "timing": {"wall_s": cycles * 1.6e-6, "ns_per_step": 1600.0}},
              open(os.path.join(out, "summary.json"), "w"))
    open(os.path.join(out, "trace.csv"), "w").write("t\n")
else:
    peer = "scilab" if tool == "scilab-cli" else "octave"
    print("some banner")
    print(f"peer={peer} controller={controller} scenario=nominal cycles={cycles} "
          f"loop_s={[0.2, 0.4, 0.6][k %% 3]!r} rms_e={rms_e!r} max_e={max_e!r} rms_F={rms_F!r} "
          f"theta_err={theta_err!r}")
'''


def main() -> int:
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d:
        bindir = os.path.join(d, "bin")
        os.mkdir(bindir)
        for name in ("rfptbench", "scilab-cli", "octave-cli"):
            path = os.path.join(bindir, name)
            with open(path, "w", encoding="utf-8") as f:
                f.write(FAKE % (RECORDED,))
            os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        log = os.path.join(d, "calls.log")
        out = os.path.join(d, "out")

        def run(*extra, env=None, out_dir=out):
            if os.path.exists(log):
                os.unlink(log)
            e = dict(os.environ, FAKE_LOG=log, **(env or {}))
            cmd = [sys.executable, TOOL, "--rfptbench", os.path.join(bindir, "rfptbench"),
                   "--scilab", os.path.join(bindir, "scilab-cli"),
                   "--octave", os.path.join(bindir, "octave-cli"),
                   "--out", out_dir, "--duration", "0.2", *extra]
            r = subprocess.run(cmd, capture_output=True, text=True, env=e, check=False)
            calls = [tuple(l.split()) for l in open(log)] if os.path.exists(log) else []
            return r, calls

        r = subprocess.run([sys.executable, TOOL, "--help"], capture_output=True, text=True,
                           check=False)
        check(r.returncode == 0 and "--duration" in r.stdout and "--repetitions" in r.stdout,
              f"--help exits 0 and lists the options (got {r.returncode})")

        # Agreeing tools, 3 repetitions.
        r, calls = run()
        check(r.returncode == 0, f"agreeing tools: exit 0 (got {r.returncode}: {r.stderr})")
        tools = ["rfptbench", "scilab-cli", "octave-cli"]
        expected = []
        for rep in range(3):
            order = tools[rep:] + tools[:rep]
            for c in ("rfpt-maidcr", "pd"):
                expected += [(t, c) for t in order]
        check(calls == expected, f"interleaved, rotating order (got {calls})")
        try:
            with open(os.path.join(out, "bench-peers.json"), encoding="utf-8") as f:
                report = json.load(f)
            with open(os.path.join(out, "bench-peers.md"), encoding="utf-8") as f:
                md = f.read()
        except (OSError, ValueError) as e:
            report, md = {}, ""
            failures.append(f"reports written and readable ({e})")
        check(sorted(os.listdir(out)) == ["bench-peers.json", "bench-peers.md"],
              f"only the two reports in the folder (got {sorted(os.listdir(out))})")
        runs = report.get("runs", [])
        check(len(runs) == 18, f"3 repetitions x 2 controllers x 3 tools = 18 runs ({len(runs)})")
        s = report.get("summary", {}).get("rfpt-maidcr", {})
        sc = s.get("scilab", {})
        check(sc.get("loop_ns_per_cycle") == {"min": 1e5, "median": 2e5, "max": 3e5},
              f"Scilab per cycle: loop_s / cycles, spread (got {sc.get('loop_ns_per_cycle')})")
        check(s.get("rfptbench", {}).get("loop_ns_per_cycle", {}).get("median") == 1600.0,
              "rfptbench per cycle: its ns_per_step")
        check(sc.get("times_rfptbench") == {"min": 62.5, "median": 125.0, "max": 187.5},
              f"ratio per repetition (got {sc.get('times_rfptbench')})")
        check(sc.get("times_rfptbench_fastest") == 62.5,
              f"fastest over fastest (got {sc.get('times_rfptbench_fastest')})")
        tg = report.get("target") or {}
        check(tg.get("met") is True and tg.get("controller") == "rfpt-maidcr",
              f"125x meets the 100x target on rfpt-maidcr (got {tg})")
        check(report.get("agreement", {}).get("max_relative_difference") == 0.0,
              "identical rms_e: relative difference 0")
        check(all(rr.get("process_s", 0) > 0 for rr in runs), "every run has its process time")
        check("| rfpt-maidcr | Scilab loop" in md and "125.0×" in md and "**met**" in md,
              "the Markdown table shows the Scilab row, the ratio and the verdict")
        old = {n: open(os.path.join(out, n), encoding="utf-8").read()
               for n in ("bench-peers.json", "bench-peers.md")}

        def unchanged():
            return all(open(os.path.join(out, n), encoding="utf-8").read() == t
                       for n, t in old.items()) and len(os.listdir(out)) == 2

        # Disagreement beyond 1e-9 relative: exit 1, one line, old reports kept.
        r, _ = run("--repetitions", "1", env={"FAKE_SCALE_OCTAVE_CLI": str(1 + 2e-9)})
        err = r.stderr.strip().splitlines()
        check(r.returncode == 1 and len(err) == 1 and "Octave loop" in r.stderr
              and "disagrees" in r.stderr,
              f"2e-9 apart: exit 1 and one line naming the peer (got {r.returncode}: {err})")
        check(unchanged(), "a disagreement leaves the old reports as they were")

        # Within the tolerance: passes, and says how close.
        r, _ = run("--repetitions", "1", "--out", os.path.join(d, "out2"),
                   env={"FAKE_SCALE_SCILAB_CLI": str(1 + 5e-10)})
        check(r.returncode == 0, f"5e-10 apart: exit 0 (got {r.returncode}: {r.stderr})")
        try:
            with open(os.path.join(d, "out2", "bench-peers.json"), encoding="utf-8") as f:
                worst = json.load(f)["agreement"]["max_relative_difference"]
        except (OSError, ValueError, KeyError):
            worst = None
        check(worst is not None and abs(worst - 5e-10) < 1e-12,
              f"the largest relative difference is reported (got {worst})")

        # A failing peer, and a peer that ran another number of cycles.
        r, _ = run("--repetitions", "1", env={"FAKE_FAIL_SCILAB_CLI": "1"})
        check(r.returncode == 1 and "Scilab loop failed" in r.stderr
              and "something broke" in r.stderr,
              f"a failing peer: exit 1 with its message (got {r.returncode}: {r.stderr})")
        r, _ = run("--repetitions", "1", env={"FAKE_CYCLES_OCTAVE_CLI": "1999"})
        check(r.returncode == 1 and "1999" in r.stderr,
              f"another cycle count: exit 1 (got {r.returncode}: {r.stderr})")
        check(unchanged(), "failures leave the old reports as they were")

        # Bad input: exit 2, one line, no tool run, nothing written.
        blocker = os.path.join(d, "a-file")
        open(blocker, "w").close()
        for extra, what in [(["--duration", "0"], "duration 0"),
                            (["--duration", "25"], "longer than the scenario"),
                            (["--repetitions", "0"], "no repetition"),
                            (["--controllers", "ct"], "a controller the peers lack"),
                            (["--scenario", "noise"], "a scenario the peers lack"),
                            (["--peers", "matlab"], "an unknown peer"),
                            (["--scilab", os.path.join(d, "nope")], "a missing peer"),
                            (["--out", os.path.join(blocker, "sub")], "an unwritable folder")]:
            r, calls = run(*extra, out_dir=os.path.join(d, "bad"))
            err = r.stderr.strip().splitlines()
            check(r.returncode == 2 and len(err) == 1 and err[0].startswith("bench_peers: error"),
                  f"{what}: exit 2 and one line (got {r.returncode}: {err})")
            check(not calls, f"{what}: no tool runs")
            check(not os.path.exists(os.path.join(d, "bad", "bench-peers.json")),
                  f"{what}: nothing written")

    for f in failures:
        print(f"FAIL: {f}")
    print(f"test_bench_peers: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
