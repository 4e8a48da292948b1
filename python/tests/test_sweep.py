"""sweep() and runs(): the same store as `rfptbench sweep`, read back as a DataFrame."""
import math
import sqlite3

import pandas as pd

import rfptbench

SWEEP = """description = "python_test: 2 levels × 2 controllers × 2 replicates, 0.2 s"
scenario = "noise"
controllers = ["pd", "rfpt-maidcr"]
replicates = 2
seed = 0
duration = 0.2

[[axis]]
key = "sensor.noise_qd"
values = [1e-5, 1e-3]
"""


def test_sweep_equals_cli_and_resumes(cli, tmp_path):
    file = tmp_path / "small.toml"
    file.write_text(SWEEP)
    status, _, err = cli("sweep", file, "--db", tmp_path / "cli.sqlite", "--jobs", "2")
    assert status == 0, err

    db = tmp_path / "py.sqlite"
    first = rfptbench.sweep(file, db=db, jobs=2, shard=(0, 2))
    assert (first["runs"], first["reused"], first["stored"], first["sweep_runs"]) == \
        (4, 0, 4, 8)
    second = rfptbench.sweep(file, db=db, jobs=2, shard="1/2", resume=True)
    assert (second["runs"], second["stored"]) == (4, 8)
    again = rfptbench.sweep(file, db=db)
    assert (again["runs"], again["reused"]) == (0, 8)

    frame = rfptbench.runs(db)
    assert isinstance(frame, pd.DataFrame) and len(frame) == 8
    with sqlite3.connect(tmp_path / "cli.sqlite") as c:
        c.row_factory = sqlite3.Row
        rows = [dict(r) for r in c.execute("SELECT * FROM runs ORDER BY run_index")]
    expected_columns = [k for k in rows[0] if k != "finished_utc"]
    assert list(frame.columns) == expected_columns
    for i, row in enumerate(rows):
        for key in expected_columns:
            if key in ("wall_s", "ns_per_step"):
                continue
            got, want = frame[key].iloc[i], row[key]
            if want is None:
                assert isinstance(got, float) and math.isnan(got), key
            else:
                assert got == want, (key, got, want)
