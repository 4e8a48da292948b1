"""Controllers written in Python: method §12's semantics through rfptbench.Controller."""
import math

import numpy as np
import pytest

import rfptbench
from conftest import without_timing

# The built-in pd's gain, as describe() states it (rfpt_gain_spec's field names).
LAMBDA = {"name": "lambda", "unit": "1/s", "meaning": "Λ: K1 = Λ², K2 = 2Λ",
          "default_value": 10.0, "min": 0.0, "min_exclusive": True}


class PythonPD(rfptbench.Controller):
    """pd from method §5 and §8: F = M̂(q_n; Θ̂_0)(K1 e + K2 ė), r = r_d = q̈N + K1 e + K2 ė."""
    name = "py-pd"
    gains = [LAMBDA]

    def reset(self, plant, gains):
        lam = gains["lambda"]
        self.k1, self.k2 = lam * lam, 2.0 * lam
        self.plant = plant
        self.theta0 = np.array(plant.theta0)
        self.m = np.empty((plant.n_axes, plant.n_axes))
        self.advances = 0

    def compute(self, obs, out):
        e = obs.q_nominal - obs.q
        ed = obs.qd_nominal - obs.qd
        v = self.k1 * e + self.k2 * ed
        self.plant.inertia(obs.q, self.theta0, False, out=self.m)
        out.force[:] = self.m @ v
        out.r[:] = obs.qdd_nominal + v
        out.r_desired[:] = out.r
        out.theta_hat[:] = self.theta0

    def advance(self):
        self.advances += 1


def relative_close(a, b, rtol):
    if a is None or b is None:
        return a is None and b is None
    if isinstance(a, list):
        return len(a) == len(b) and all(relative_close(x, y, rtol) for x, y in zip(a, b))
    if isinstance(a, str):
        return a == b
    return a == b or abs(a - b) <= rtol * max(abs(a), abs(b))


@pytest.mark.parametrize("scenario", ["disturbed", "arm-disturbed", "chain3-nominal"])
def test_python_pd_equals_builtin(scenario):
    pd = PythonPD()
    mine = rfptbench.run(scenario, pd, duration=0.5)
    builtin = rfptbench.run(scenario, "pd", duration=0.5)
    assert pd.advances == mine.summary["cycles"]
    a, b = without_timing(mine.summary), without_timing(builtin.summary)
    assert a.pop("controller") == "py-pd" and b.pop("controller") == "pd"
    assert a.keys() == b.keys()
    for key in a:
        assert relative_close(a[key], b[key], 1e-12), (key, a[key], b[key])
    for name, column in builtin.trace.items():
        np.testing.assert_allclose(mine.trace[name], column, rtol=1e-12, atol=1e-300,
                                   err_msg=name)


def test_python_controller_gains_resolve_as_builtins():
    seen = {}

    class Probe(PythonPD):
        name = "py-probe"
        gains = [LAMBDA, {"name": "py_k", "default_value": 2.0, "min": 0.0, "max": 5.0}]

        def reset(self, plant, gains):
            super().reset(plant, gains)
            seen.update(gains)
            seen["n"] = (plant.n_axes, plant.n_params, plant.timestep)

    rfptbench.run("nominal", Probe(), duration=0.01)
    assert seen == {"lambda": 10.0, "py_k": 2.0, "n": (2, 12, 1e-4)}
    # the common [gains] key, then the controller's own table
    rfptbench.run("nominal", Probe(), duration=0.01,
                  set={"gains.lambda": 7, "gains.py-probe.py_k": 3})
    assert (seen["lambda"], seen["py_k"]) == (7.0, 3.0)
    rfptbench.run("nominal", Probe(), duration=0.01, gains={"py_k": 4.5})
    assert seen["py_k"] == 4.5
    with pytest.raises(ValueError, match="py_k"):
        rfptbench.run("nominal", Probe(), duration=0.01, gains={"py_k": 6})
    assert "py-probe" in rfptbench.controllers()


def test_compare_mixes_python_and_builtin_on_threads():
    pd = PythonPD()
    results = rfptbench.compare(["nominal", "disturbed"], [pd, "pd"], jobs=2, duration=0.2)
    by = {(r.controller, r.scenario): r for r in results}
    for s in ["nominal", "disturbed"]:
        assert relative_close(by[("py-pd", s)].summary["rms_e"],
                              by[("pd", s)].summary["rms_e"], 1e-12)
    assert not hasattr(pd, "advances")  # compare drove copies


def test_outputs_preset_to_nan_and_left_means_none():
    class ForceOnly(PythonPD):
        name = "py-force-only"

        def compute(self, obs, out):
            assert np.isnan(out.r).all() and np.isnan(out.r_desired).all()
            assert np.isnan(out.theta_hat).all() and np.isnan(out.force).all()
            assert not obs.q.flags.writeable
            with pytest.raises(AttributeError):
                out.force = np.zeros(2)
            e = obs.q_nominal - obs.q
            out.force[:] = 100.0 * e

    r = rfptbench.run("nominal", ForceOnly(), duration=0.02)
    assert np.isnan(r.trace["r1_mps2"]).all()
    assert all(math.isnan(x) for x in r.trace["theta_mu1"])
    assert np.isfinite(r.trace["F1_N"]).all()


def test_cycles_arrive_in_order_and_advance_once_each():
    calls = []

    class Counting(PythonPD):
        name = "py-counting"

        def compute(self, obs, out):
            calls.append(obs.cycle)
            super().compute(obs, out)

    c = Counting()
    rfptbench.run("nominal", c, duration=0.01)
    assert calls == sorted(calls) and len(set(calls)) == c.advances == 100
