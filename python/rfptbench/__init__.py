"""rfptbench from Python: runs, comparisons and sweeps in process.

The benchmark's C++ library is called directly (no CLI underneath): a run
returns its summary (the dict of summary.json's run object) and its trace (each
column of trace.csv as a float64 NumPy array); comparisons run on C++ threads
with the GIL released; sweeps go into the same resumable SQLite stores as
`rfptbench sweep`, and runs(db) reads one back as a pandas DataFrame.
Controllers can be written in Python (subclass Controller) and go wherever a
controller name goes.

Errors: ValueError for bad input, with the CLI's one-line message;
ControllerError (a ValueError) when a Python controller raises, from the
original exception; Diverged (with .t) when run()'s simulation diverges;
KeyboardInterrupt on Ctrl-C, which stops a run or a sweep within 512 control
cycles of simulated work (0.05 s at h = 1e-4 s), as the CLI stops.

See README.md, "From Python".
"""
import json
import math
import numbers
import os
import re
from collections.abc import Mapping

# An installed module (<prefix>/lib/python3/dist-packages/rfptbench) uses the
# data of its own prefix (<prefix>/share/rfptbench), as the installed binary does.
if not os.environ.get("RFPTBENCH_DATA_DIR"):
    _share = os.path.normpath(os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "share",
        "rfptbench"))
    if os.path.isdir(os.path.join(_share, "scenarios")):
        os.environ["RFPTBENCH_DATA_DIR"] = _share

from . import _rfptbench  # noqa: E402

__all__ = ["Controller", "ControllerError", "Diverged", "Result", "compare",
           "controllers", "describe", "load_plugin", "plants", "run", "runs",
           "scenarios", "sweep"]

Plant = _rfptbench.Plant
Observation = _rfptbench.Observation
Output = _rfptbench.Output


class ControllerError(ValueError):
    """A Python controller raised: the message names it, the cycle and the
    exception; __cause__ is the original exception (with its traceback)."""


class Diverged(RuntimeError):
    """run()'s simulation diverged: .t is the time of the first non-finite
    state or force [s], .reason what was not finite, .result the Result of the
    cycles before it."""

    def __init__(self, message, t, reason, result):
        super().__init__(message)
        self.t = t
        self.reason = reason
        self.result = result


class Controller:
    """A controller written in Python (method §12's contract).

    Subclass it and set `name` (letters, digits, '-', '_'; not a built-in's or
    a plug-in's), optionally `description` and `gains` (a list of dicts with
    rfpt_gain_spec's fields: name, unit, meaning, default_value, min, max,
    min_exclusive, tunable, tune_min, tune_max, log_scale; name and
    default_value are required). Gains resolve as a built-in's: the defaults,
    the scenario's [gains] keys the controller declares, then
    [gains.<name>], `set`/`gains` of run() and compare().

    reset(plant, gains) is called before cycle 0 (plant: n_axes, n_params,
    timestep, theta0, axis_names, param_names, regressor(q, qd, v, a),
    inertia(q, theta, clamp); gains: name → value). compute(obs, out)
    computes cycle n from the state after cycle n − 1 and must not change what
    a later compute of the same cycle reads (it may be called again for one
    cycle); it writes out.force in place (out.force[:] = ...) and, if it has
    them, out.r, out.r_desired and out.theta_hat (all preset to NaN; NaN left
    means "none", and a NaN force is a divergence). advance() commits the
    cycle, once. obs has cycle, t and the read-only arrays q, qd, qdd_prev,
    q_nominal, qd_nominal, qdd_nominal. The arrays are made once per run and
    refilled in place: copy what you keep.

    run() drives the instance given; compare() drives a copy.deepcopy of it
    per run, so runs on different threads share no state.
    """

    name = None
    description = ""
    gains = ()

    def reset(self, plant, gains):
        pass

    def compute(self, obs, out):
        raise NotImplementedError(type(self).__name__ + ".compute")

    def advance(self):
        pass


class Result:
    """One run: .summary (summary.json's run object as a dict) and .trace
    (trace.csv's column name → float64 array, every trace_every cycles), or
    None without a trace."""

    def __init__(self, summary, trace, diverged_reason=""):
        self.summary = summary
        self.trace = trace
        self.diverged_reason = diverged_reason

    @property
    def controller(self):
        return self.summary["controller"]

    @property
    def scenario(self):
        return self.summary["scenario"]

    @property
    def diverged_at(self):
        """t of the divergence [s], or None."""
        return self.summary["diverged_at"]

    def trace_frame(self):
        """The trace as a pandas DataFrame (columns in trace.csv's order)."""
        import pandas
        return pandas.DataFrame(self.trace)

    def __repr__(self):
        return (f"Result({self.controller} on {self.scenario}: rms_e = "
                f"{self.summary.get('rms_e')}, diverged_at = {self.diverged_at})")


_NAME = re.compile(r"^[A-Za-z0-9_-]+$")


def _controller_name(controller, copy_per_run):
    """A name as it is, or a Controller instance registered under its name."""
    if isinstance(controller, str):
        return controller, False
    if not isinstance(controller, Controller):
        raise ValueError(f"a controller is a name or a rfptbench.Controller, not "
                         f"{type(controller).__name__}")
    cls = type(controller)
    name = controller.name
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"Python controller {cls.__qualname__}: its name {name!r} "
                         f"must be letters, digits, '-' and '_'")
    if isinstance(controller.gains, (str, bytes, Mapping)):
        gains = None
    else:
        try:
            gains = list(controller.gains)
        except TypeError:
            gains = None
    if gains is None:
        raise ValueError(f"Python controller {cls.__qualname__}: gains must be a list of "
                         f"dicts, not {type(controller.gains).__name__}")
    description = controller.description or (cls.__doc__ or "").strip().split("\n")[0]
    _rfptbench.bind_python_controller(
        name, description, f"python:{cls.__module__}.{cls.__qualname__}", gains,
        controller, copy_per_run)
    return name, True


def _toml(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    raise ValueError(f"cannot write {value!r} as a scenario value")


def _mapping(value, what, expected):
    """value as a dict (None: empty), or ValueError naming the argument."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ValueError(f"{what}: expected {expected}, got {type(value).__name__}")
    return value


def _sets(set_, gains_by_controller):
    sets = []
    for key, value in _mapping(set_, "set", "a dict of --set keys").items():
        sets.append(f"{key}={_toml(value)}")
    for controller, gains in gains_by_controller.items():
        gains = _mapping(gains, f"gains of {controller}", "a dict {gain: value}")
        for key, value in gains.items():
            sets.append(f"gains.{controller}.{key}={_toml(value)}")
    return sets


def _positive_seconds(duration):
    if duration is None:
        return 0.0
    if (isinstance(duration, bool) or not isinstance(duration, numbers.Real)
            or not math.isfinite(duration) or duration <= 0):
        raise ValueError(f"duration: expected a positive number of seconds, got "
                         f"{duration!r}")
    return float(duration)


def _count(value, what, default, low=0, high=None):
    if value is None:
        return default
    if (isinstance(value, bool) or not isinstance(value, numbers.Integral)
            or value < low or (high is not None and value > high)):
        bound = f"an integer ≥ {low}" + (f" and ≤ {high}" if high is not None else "")
        raise ValueError(f"{what}: expected {bound}, got {value!r}")
    return int(value)


_MAX_CYCLES = 1_000_000_000  # the CLI's default --max-cycles
_INT64_MAX = 2**63 - 1  # what the library's integers hold


def _result(row):
    summary_json, trace, reason = row
    return Result(json.loads(summary_json), trace, reason)


def run(scenario, controller, duration=None, seed=None, replicate=None, set=None,
        gains=None, trace=True, max_cycles=None):
    """One episode, as `rfptbench run -s SCENARIO -c CONTROLLER`.

    scenario: a shipped scenario's name or a .toml path; controller: a name or
    a Controller instance; duration: only the first T seconds; seed, replicate:
    the random streams' keys (method §9); set: {key: value} of --set keys
    ("gains.lambda": 12, "duration": 5); gains: {gain: value} for this
    controller ([gains.<controller>]); trace=False skips the trace. Returns a
    Result; raises Diverged when the simulation diverges.
    """
    name, python = _controller_name(controller, copy_per_run=False)
    row = _rfptbench.run(
        os.fspath(scenario), name, _sets(set, {name: gains} if gains is not None else {}),
        _positive_seconds(duration), _count(seed, "seed", -1, high=_INT64_MAX),
        _count(replicate, "replicate", 0, high=_INT64_MAX),
        _count(max_cycles, "max_cycles", _MAX_CYCLES, low=1, high=_INT64_MAX),
        bool(trace), python)
    result = _result(row)
    if result.diverged_at is not None:
        raise Diverged(f"run diverged at t = {result.diverged_at:.4f} s "
                       f"({result.diverged_reason})", result.diverged_at,
                       result.diverged_reason, result)
    return result


def compare(scenarios, controllers="all", jobs=None, duration=None, seed=None,
            replicate=None, set=None, gains=None, trace=True, max_cycles=None):
    """Every controller on every scenario, as `rfptbench compare`, on `jobs` C++
    threads (default: one per core) with the GIL released.

    scenarios: a name, path or named set ("robustness"), or a list of them;
    controllers: "all" (the built-ins and the plug-ins loaded, as the CLI's
    "all"), or a list of names and Controller instances; gains: a tuned-gains file or folder (compare
    --gains), or {controller: {gain: value}}. Returns the Results,
    controller-major; a diverged run is not an error here (its
    .diverged_at is set).
    """
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    scenarios = [os.fspath(s) for s in scenarios]
    if isinstance(controllers, str):
        controllers = (_rfptbench.controller_names(python=False)
                       if controllers == "all" else [controllers])
    names, python = [], False
    for c in controllers:
        name, is_python = _controller_name(c, copy_per_run=True)
        if name in names:
            raise ValueError(f'controller "{name}" is listed twice')
        names.append(name)
        python = python or is_python
    gains_path, gains_by_controller = "", {}
    if isinstance(gains, (str, os.PathLike)):
        gains_path = os.fspath(gains)
    elif gains is not None:
        gains_by_controller = dict(_mapping(
            gains, "gains", "a tuned-gains file or folder, or a dict "
            "{controller: {gain: value}}"))
    rows = _rfptbench.compare(
        scenarios, names, _sets(set, gains_by_controller),
        _positive_seconds(duration), _count(seed, "seed", -1, high=_INT64_MAX),
        _count(replicate, "replicate", 0, high=_INT64_MAX),
        _count(max_cycles, "max_cycles", _MAX_CYCLES, low=1, high=_INT64_MAX),
        gains_path,
        _count(jobs, "jobs", _rfptbench.default_jobs(), low=1, high=256),
        bool(trace), python)
    return [_result(r) for r in rows]


def sweep(file, db=None, jobs=None, shard=None, resume=False, max_cycles=None):
    """A sweep (method §10) into its SQLite store, as `rfptbench sweep`: file is
    a shipped sweep's name or a .toml path; db defaults to
    results/sweeps/<sweep>.sqlite; shard "K/N" or (K, N) runs the runs whose
    index ≡ K (mod N); the runs already stored are skipped (resume=True: the
    store must exist). Returns {sweep, db, runs, reused, diverged, cycles,
    wall_s, stored, sweep_runs}. Ctrl-C keeps every run stored so far. A sweep
    file's controllers = "all" means every registered controller, the Python
    ones used so far in this process included.
    """
    if shard is None:
        shard = "0/1"
    elif isinstance(shard, tuple):
        if len(shard) != 2:
            raise ValueError(f"shard: expected \"K/N\" or (K, N), got {shard!r}")
        shard = (f"{_count(shard[0], 'shard', 0, high=_INT64_MAX)}/"
                 f"{_count(shard[1], 'shard', 1, low=1, high=_INT64_MAX)}")
    return _rfptbench.sweep(
        os.fspath(file), os.fspath(db) if db is not None else "",
        _count(jobs, "jobs", _rfptbench.default_jobs(), low=1, high=256), str(shard),
        bool(resume), _count(max_cycles, "max_cycles", _MAX_CYCLES, low=1, high=_INT64_MAX))


def runs(db):
    """The runs of a sweep store as a pandas DataFrame, one row per run in
    run_index order, with the store's columns (run_id, run_index, cell,
    controller, replicate, seed, axis:<key>…, status, diverged_at, the metrics,
    wall_s, ns_per_step); NaN where the store holds NULL."""
    import pandas
    columns = _rfptbench.store_runs(os.fspath(db))
    return pandas.DataFrame(columns, columns=list(columns))


def describe():
    """The dict of `rfptbench describe --json`."""
    return json.loads(_rfptbench.describe_json())


def scenarios():
    """The shipped scenarios' names."""
    return _rfptbench.scenario_names()


def controllers_():
    """Every registered controller's name: the built-ins, the plug-ins, the
    Python controllers used so far."""
    return _rfptbench.controller_names(python=True)


controllers = controllers_


def plants():
    """The plant types' names."""
    return _rfptbench.plant_names()


def load_plugin(path):
    """Loads a plug-in library's controllers (method §12), as --plugin; returns
    their names. $RFPTBENCH_PLUGINS is loaded at import, as by the CLI."""
    return _rfptbench.load_plugin(os.fspath(path))


_rfptbench.load_plugins_from_environment()
