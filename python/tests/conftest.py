"""Shared helpers of the rfptbench module's tests: the CLI binary as the oracle.

Run by ctest (python_test) with PYTHONPATH=build/python and RFPTBENCH_CLI set to
build/bin/rfptbench; by hand:
  PYTHONPATH=build/python RFPTBENCH_CLI=build/bin/rfptbench \
    /usr/bin/python3 -m pytest -q python/tests
"""
import csv
import json
import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the CLI; returns (exit status, stdout, stderr)."""
    binary = os.environ.get("RFPTBENCH_CLI")
    if not binary or not os.access(binary, os.X_OK):
        pytest.fail("RFPTBENCH_CLI must name the rfptbench binary (the tests' oracle)")

    def call(*args):
        p = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr

    return call


def cli_error(stderr):
    """The one-line message of `rfptbench: error: MESSAGE`."""
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    prefix = "rfptbench: error: "
    assert lines[0].startswith(prefix), stderr
    return lines[0][len(prefix):]


def read_summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def read_trace(folder):
    """trace.csv as (column names, {name: float64 array})."""
    with open(os.path.join(folder, "trace.csv")) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    values = np.array([[float(x) for x in r] for r in rows[1:]], dtype=np.float64)
    return names, {n: values[:, i] for i, n in enumerate(names)}


def without_timing(summary):
    return {k: v for k, v in summary.items() if k != "timing"}
