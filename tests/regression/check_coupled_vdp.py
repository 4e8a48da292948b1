#!/usr/bin/env python3
"""The paper's numbers must not move: `rfptbench compare` on the coupled_vdp
plant (7 controllers x nominal, disturbed, 20 s) against the summary recorded
before the plant-generic redesign, every metric within 1e-12 relative.

usage: check_coupled_vdp.py RFPTBENCH OUT_DIR
"""
import json
import math
import os
import subprocess
import sys

TOLERANCE = 1e-12
HERE = os.path.dirname(os.path.abspath(__file__))


def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    if a == b:
        return True
    return abs(a - b) <= TOLERANCE * max(abs(a), abs(b))


def main():
    rfptbench, out = sys.argv[1], sys.argv[2]
    subprocess.run([rfptbench, "compare", "--out", out, "--jobs", "2"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(HERE, "coupled_vdp_summary.json")) as f:
        expected = json.load(f)["runs"]
    with open(os.path.join(out, "summary.json")) as f:
        actual = json.load(f)["runs"]
    failures = []
    checked = 0
    if len(actual) != len(expected):
        failures.append(f"{len(actual)} runs, expected {len(expected)}")
    for want, got in zip(expected, actual):
        run = f"{want['controller']}/{want['scenario']}"
        for key, value in want.items():
            if key not in got:
                failures.append(f"{run}: {key} missing")
                continue
            if isinstance(value, list):
                pairs = list(zip(value, got[key]))
                if len(value) != len(got[key]):
                    failures.append(f"{run}: {key} has {len(got[key])} entries")
            else:
                pairs = [(value, got[key])]
            for a, b in pairs:
                checked += 1
                if isinstance(a, str) or isinstance(a, bool):
                    ok = a == b
                else:
                    ok = close(a, b)
                if not ok:
                    failures.append(f"{run}: {key} = {b!r}, recorded {a!r}")
    for f in failures:
        print("FAIL", f)
    print(f"{checked - len(failures)} passed, {len(failures)} failed")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
