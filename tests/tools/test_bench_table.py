#!/usr/bin/python3
"""tools/bench_table.py on a made-up Google Benchmark JSON with repetitions.

  /usr/bin/python3 tests/tools/test_bench_table.py

Checks: by default a row is the benchmark's fastest repetition (and the ratio divides the
fastest by the fastest bare step), --statistic median takes Google Benchmark's medians, the
header says which, an Episode row takes its ns_per_step from the same repetition, and a JSON
without BM_BareStep/coupled_vdp fails with exit 2 and one line.  Exits 1 on any failure.
"""
import json
import os
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "bench_table.py")


def repetitions(name, times, unit="ns", **counters):
    rows = [dict(name=name, run_name=name, run_type="iteration", repetitions=len(times),
                 real_time=t, time_unit=unit, **{k: v[i] for k, v in counters.items()})
            for i, t in enumerate(times)]
    ordered = sorted(times)
    rows.append(dict(name=name + "_median", run_name=name, run_type="aggregate",
                     aggregate_name="median", repetitions=len(times),
                     real_time=ordered[len(ordered) // 2], time_unit=unit,
                     **{k: sorted(v)[len(v) // 2] for k, v in counters.items()}))
    return rows


def run(data, *extra):
    with tempfile.TemporaryDirectory() as d:
        src, out = os.path.join(d, "bench.json"), os.path.join(d, "bench.md")
        with open(src, "w", encoding="utf-8") as f:
            json.dump(data, f)
        r = subprocess.run([sys.executable, TOOL, src, out, *extra], capture_output=True,
                           text=True, check=False)
        text = open(out, encoding="utf-8").read() if os.path.exists(out) else ""
        return r, text


def main() -> int:
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    data = {"context": {"host_name": "h", "num_cpus": 2, "mhz_per_cpu": 1, "date": "d"},
            "benchmarks": repetitions("BM_BareStep/coupled_vdp", [900.0, 600.0, 700.0])
            + repetitions("BM_ClosedLoopStep/coupled_vdp/pd", [1500.0, 900.0, 1200.0])
            + repetitions("BM_Episode/pd/disturbed/iterations:2", [300.0, 200.0, 250.0], "ms",
                          ns_per_step=[1500.0, 1000.0, 1250.0])}
    r, text = run(data)
    check(r.returncode == 0, f"default run exits 0 (got {r.returncode}: {r.stderr})")
    check("fastest of 3 repetitions" in text, "the header says fastest of 3")
    check("| BM_BareStep/coupled_vdp | 600.0 ns | 1.00 |" in text, "bare: the fastest")
    check("| BM_ClosedLoopStep/coupled_vdp/pd | 900.0 ns | 1.50 |" in text,
          "closed loop: fastest over fastest")
    check("| 200.0 ms per episode | 1.67 | 1000 ns/step" in text,
          "episode: its fastest repetition's ns/step")
    r, text = run(data, "--statistic", "median")
    check(r.returncode == 0, "median run exits 0")
    check("medians of 3 repetitions" in text, "the header says medians")
    check("| BM_BareStep/coupled_vdp | 700.0 ns | 1.00 |" in text, "bare: the median")
    check("| BM_ClosedLoopStep/coupled_vdp/pd | 1200.0 ns | 1.71 |" in text,
          "closed loop: median over median")
    data["benchmarks"] = [b for b in data["benchmarks"] if "BareStep" not in b["name"]]
    r, text = run(data)
    check(r.returncode == 2 and "no BM_BareStep/coupled_vdp" in r.stderr
          and r.stderr.count("\n") == 1, "no bare step: exit 2, one line")
    for f in failures:
        print(f"test_bench_table: FAIL: {f}")
    print(f"test_bench_table: {'ok' if not failures else f'{len(failures)} failures'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
