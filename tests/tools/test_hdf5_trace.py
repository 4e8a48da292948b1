#!/usr/bin/python3
"""trace = "hdf5" holds the numbers of trace.csv, bit for bit (issue 27).

For runs whose measured and applied columns differ from the true ones (the `realistic`
scenario's sensor and actuator models, an adapting controller) and on the arm (other
units), `rfptbench run --trace hdf5` and the same run with the CSV trace are read
independently (h5py; Python's own float parsing of the CSV text) and compared: the same
column names in the same order, the same shape, and every double equal to the bit. The
HDF5 table is one chunked float64 dataset with the columns' names and units as
attributes; the scenario key `trace = "none"` writes no trace at all.

usage: test_hdf5_trace.py RFPTBENCH
"""
import csv
import json
import os
import struct
import subprocess
import sys
import tempfile

import h5py

FAILURES = []


def check(ok, what):
    if not ok:
        FAILURES.append(what)


def run(rfptbench, out, *args):
    subprocess.run([rfptbench, "run", "--out", out, *args], check=True,
                   stdout=subprocess.DEVNULL)


def bits(x):
    return struct.pack("<d", x)


def compare(rfptbench, tmp, controller, scenario, duration, units_wanted):
    csv_dir = os.path.join(tmp, f"{scenario}-{controller}-csv")
    h5_dir = os.path.join(tmp, f"{scenario}-{controller}-h5")
    common = ["-c", controller, "-s", scenario, "--duration", duration]
    run(rfptbench, csv_dir, *common)
    run(rfptbench, h5_dir, *common, "--trace", "hdf5")
    name = f"{controller} on {scenario}"
    check(not os.path.exists(os.path.join(h5_dir, "trace.csv")), f"{name}: a csv beside the h5")
    with open(os.path.join(csv_dir, "trace.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], [[float(v) for v in r] for r in rows[1:]]
    with h5py.File(os.path.join(h5_dir, "trace.h5"), "r") as f:
        table = f["trace"]
        check(table.dtype == "float64", f"{name}: dtype {table.dtype}")
        check(table.chunks is not None, f"{name}: not chunked")
        columns = [c.decode() if isinstance(c, bytes) else c for c in table.attrs["columns"]]
        units = [u.decode() if isinstance(u, bytes) else u for u in table.attrs["units"]]
        data = table[()]
    check(columns == header, f"{name}: columns {columns[:5]}… != csv header {header[:5]}…")
    check(len(units) == len(columns), f"{name}: {len(units)} units for {len(columns)} columns")
    for column, unit in units_wanted.items():
        if column in columns:
            got = units[columns.index(column)]
            check(got == unit, f"{name}: unit of {column} is {got!r}, expected {unit!r}")
        else:
            check(False, f"{name}: no column {column}")
    check(data.shape == (len(body), len(header)),
          f"{name}: shape {data.shape}, csv {len(body)} x {len(header)}")
    differing = 0
    for i, row in enumerate(body):
        for j, value in enumerate(row):
            if bits(value) != bits(float(data[i, j])):
                differing += 1
                if differing <= 3:
                    check(False, f"{name}: row {i} {header[j]}: csv {value!r}, h5 {data[i, j]!r}")
    # The runs' summaries agree too (the trace format changes no number).
    with open(os.path.join(csv_dir, "summary.json")) as f:
        a = json.load(f)
    with open(os.path.join(h5_dir, "summary.json")) as f:
        b = json.load(f)
    check(a.get("rms_e") == b.get("rms_e"), f"{name}: rms_e differs between the two runs")
    return len(body) * len(header)


def main():
    rfptbench = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        n = compare(rfptbench, tmp, "rfpt-maidcr", "realistic", "0.5",
                    {"t_s": "s", "q1_m": "m", "qd1_mps": "m/s", "qdd1_mps2": "m/s²",
                     "F1_N": "N", "theta_m1": "kg"})
        n += compare(rfptbench, tmp, "slotine-li", "arm-disturbed", "0.5",
                     {"q1_rad": "rad", "qd2_radps": "rad/s", "F1_Nm": "N m"})
        none_dir = os.path.join(tmp, "none")
        run(rfptbench, none_dir, "-c", "pd", "-s", "nominal", "--duration", "0.2",
            "--set", 'trace="none"')
        check(sorted(os.listdir(none_dir)) == ["summary.json"],
              f"trace = \"none\" wrote {sorted(os.listdir(none_dir))}")
    for f in FAILURES:
        print("FAIL", f)
    print(f"{n} values compared; {len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
