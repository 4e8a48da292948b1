"""run(), compare() and describe() against the CLI: the same numbers, bit for bit."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import rfptbench
from conftest import read_summary, read_trace, without_timing


@pytest.mark.parametrize("scenario,controller,args,kwargs", [
    ("disturbed", "rfpt-maidcr", ["--duration", "0.5"], {"duration": 0.5}),
    # seeds, replicates and --set keys on a scenario with random streams
    ("noise", "slotine-li",
     ["--duration", "0.3", "--seed", "7", "--replicate", "2",
      "--set", "gains.lambda=8", "--set", "sensor.noise_q=2e-5"],
     {"duration": 0.3, "seed": 7, "replicate": 2,
      "set": {"gains.lambda": 8, "sensor.noise_q": 2e-5}}),
    # a controller's own gains; the arm (N = 2 coupled through M̂)
    ("arm-disturbed", "maidcr", ["--duration", "0.4", "--set", "gains.maidcr.lambda=6"],
     {"duration": 0.4, "gains": {"lambda": 6}}),
])
def test_run_equals_cli(cli, tmp_path, scenario, controller, args, kwargs):
    status, _, err = cli("run", "-s", scenario, "-c", controller, *args, "--out", tmp_path)
    assert status == 0, err
    result = rfptbench.run(scenario, controller, **kwargs)

    assert without_timing(result.summary) == without_timing(read_summary(tmp_path))
    assert set(result.summary["timing"]) == {"wall_s", "ns_per_step", "realtime_factor"}

    names, columns = read_trace(tmp_path)
    assert list(result.trace) == names
    for name in names:
        got = result.trace[name]
        assert got.dtype == np.float64
        # The CSV holds the shortest text that reads back as the same double.
        np.testing.assert_array_equal(got, columns[name], err_msg=name)


def test_trace_is_optional_and_decimated():
    r = rfptbench.run("nominal", "pd", duration=0.05, trace=False)
    assert r.trace is None
    r = rfptbench.run("nominal", "pd", duration=0.05)
    cycles = r.summary["cycles"]
    assert len(r.trace["t_s"]) == (cycles + 9) // 10
    np.testing.assert_allclose(np.diff(r.trace["t_s"]), 10 * 1e-4, rtol=1e-9)


def test_compare_equals_run():
    results = rfptbench.compare(["nominal", "disturbed"], ["pd", "rfpt-maidcr"], jobs=2,
                                duration=0.2)
    assert [(r.controller, r.scenario) for r in results] == [
        ("pd", "nominal"), ("pd", "disturbed"),
        ("rfpt-maidcr", "nominal"), ("rfpt-maidcr", "disturbed")]
    for r in results:
        alone = rfptbench.run(r.scenario, r.controller, duration=0.2)
        assert without_timing(r.summary) == without_timing(alone.summary)
        for name, column in alone.trace.items():
            np.testing.assert_array_equal(r.trace[name], column, err_msg=name)


def test_compare_names_scenarios_as_the_cli(tmp_path):
    # The generic models' scenarios by the name -s takes; two user files of one stem
    # by their folders (README "Scenario names").
    names = ["arm6/nominal", "spatial_arm3/nominal", "arm6/disturbed"]
    results = rfptbench.compare(names, ["pd"], duration=0.02, trace=False)
    assert [r.scenario for r in results] == names
    model = next(p["model"] for p in rfptbench.describe()["plants"]
                 if p["name"] == "coupled_vdp")
    shipped = os.path.join(os.path.dirname(os.path.dirname(model)), "scenarios",
                           "nominal.toml")
    with open(shipped) as f:
        text = f.read().replace('"../models/coupled_vdp.xml"', json.dumps(model), 1)
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "nominal.toml").write_text(text)
    results = rfptbench.compare([tmp_path / "a" / "nominal.toml",
                                 tmp_path / "b" / "nominal.toml"], ["pd"],
                                duration=0.02, trace=False)
    assert [r.scenario for r in results] == ["a/nominal", "b/nominal"]
    with pytest.raises(ValueError, match='two scenarios are named "nominal"'):
        rfptbench.compare(["nominal", shipped], ["pd"], duration=0.02, trace=False)


def test_compare_all_is_the_registry_and_a_named_set_expands(cli, tmp_path):
    status, _, err = cli("compare", "-s", "robustness", "-c", "ct", "--duration", "0.01",
                         "--out", tmp_path)
    assert status == 0, err
    expected = [r["scenario"] for r in read_summary(tmp_path)["runs"]]
    results = rfptbench.compare("robustness", ["ct"], duration=0.01, trace=False)
    assert len(expected) > 1
    assert [r.scenario for r in results] == expected
    status, _, err = cli("compare", "-s", "nominal", "-c", "all", "--duration", "0.01",
                         "--out", tmp_path / "all")
    assert status == 0, err
    expected = [r["controller"] for r in read_summary(tmp_path / "all")["runs"]]
    results = rfptbench.compare("nominal", duration=0.01, trace=False)
    assert [r.controller for r in results] == expected


def test_describe_equals_cli(cli):
    status, out, err = cli("describe", "--json")
    assert status == 0, err
    # In a fresh interpreter: this one may have registered Python controllers.
    fresh = subprocess.run([sys.executable, "-c", "import json, rfptbench; "
                            "print(json.dumps(rfptbench.describe()))"],
                           capture_output=True, text=True, check=True)
    assert json.loads(fresh.stdout) == json.loads(out)
    d = rfptbench.describe()
    assert all(c["origin"].startswith("python:") for c in d["controllers"][7:])
    assert rfptbench.plants() == [p["name"] for p in d["plants"]]
    assert set(rfptbench.scenarios()) >= {"nominal", "disturbed", "noise",
                                          "arm6/nominal", "planar_arm2_rigid/disturbed"}
    assert rfptbench.scenarios() == [s["name"] for s in d["scenarios"]]
    assert rfptbench.controllers()[:7] == [c["name"] for c in d["controllers"]][:7]


def test_diverged_raises_with_t():
    # A huge RFPT gain makes the paper's pair blow up within the first second.
    with pytest.raises(rfptbench.Diverged) as info:
        rfptbench.run("disturbed", "rfpt-maidcr", duration=2,
                      set={"gains.rfpt-maidcr.rfpt_Kc": -1e12})
    e = info.value
    assert isinstance(e.t, float) and 0 <= e.t < 2
    assert e.result.diverged_at == e.t
    assert f"t = {e.t:.4f} s" in str(e)
    assert math.isfinite(e.t)


def test_compare_releases_the_gil():
    # Another Python thread runs while the episode does (it could not, were
    # the GIL held).
    import threading
    import time
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        start = time.monotonic()
        [r] = rfptbench.compare("disturbed", ["rfpt-maidcr"], jobs=1, duration=20,
                                trace=False)
        end = time.monotonic()
    finally:
        stop.set()
        t.join()
    # The episode's loop (its own wall time) lies within the call; what of the
    # call is not the loop (slack) may be before or after it, so the loop
    # covers at least [start + slack, end - slack].
    slack = (end - start) - r.summary["timing"]["wall_s"]
    assert slack < (end - start) / 2
    assert any(start + slack < x < end - slack for x in ticks)
