#!/usr/bin/python3
"""The Scilab and Octave loops of bench/peers/ against `rfptbench run`, for real.

  /usr/bin/python3 tests/tools/test_peers_agree.py RFPTBENCH

Skipped (exit 77, ctest's SKIP_RETURN_CODE) unless scilab-cli and octave-cli are installed
(`make deps-peers`). Runs tools/bench_peers.py for 0.2 s of `nominal` (rfpt-maidcr and pd,
both peers, one repetition), then 4.1 s of `disturbed` (rfpt-maidcr, Scilab only: the
disturbance starts at 4 s), and checks that it exits 0 and that every peer's rms_e, max_e,
rms_F and theta_err are rfptbench's to 1e-9 relative (bench_peers.py itself holds rms_e to
1e-9; the other metrics are checked here).  Exits 1 on any failure.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "bench_peers.py")
SKIP = 77


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: test_peers_agree.py RFPTBENCH", file=sys.stderr)
        return 2
    missing = [t for t in ("scilab-cli", "octave-cli") if shutil.which(t) is None]
    if missing:
        print(f"test_peers_agree: skipped: {', '.join(missing)} not installed "
              "(make deps-peers)")
        return SKIP
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    cases = [(["--scenario", "nominal", "--duration", "0.2"], 2 * 3),
             (["--scenario", "disturbed", "--duration", "4.1", "--controllers", "rfpt-maidcr",
               "--peers", "scilab"], 2)]
    with tempfile.TemporaryDirectory() as d:
        for extra, n_runs in cases:
            r = subprocess.run([sys.executable, TOOL, "--rfptbench", sys.argv[1], "--out", d,
                                "--repetitions", "1", *extra],
                               capture_output=True, text=True, check=False)
            what = " ".join(extra)
            check(r.returncode == 0, f"{what}: exit 0 (got {r.returncode}: {r.stderr.strip()})")
            if r.returncode != 0:
                continue
            with open(os.path.join(d, "bench-peers.json"), encoding="utf-8") as f:
                runs = json.load(f)["runs"]
            check(len(runs) == n_runs, f"{what}: {n_runs} runs (got {len(runs)})")
            ref = {x["controller"]: x for x in runs if x["tool"] == "rfptbench"}
            for x in runs:
                for m in ("rms_e", "max_e", "rms_F", "theta_err"):
                    a, b = x[m], ref[x["controller"]][m]
                    check(abs(a - b) <= 1e-9 * abs(b),
                          f"{what}: {x['tool']} {x['controller']} {m} {a!r} vs {b!r}")
    for f in failures:
        print(f"FAIL: {f}")
    print(f"test_peers_agree: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
