"""Every error path raises, with the CLI's one-line message where the CLI has one."""
import _thread
import os
import signal
import threading
import time

import numpy as np
import pytest

import rfptbench
from conftest import cli_error
from test_python_controller import PythonPD


@pytest.mark.parametrize("cli_args,call", [
    (["run", "-s", "no-such-scenario", "-c", "pd"],
     lambda: rfptbench.run("no-such-scenario", "pd")),
    (["run", "-s", "nominal", "-c", "no-such-controller"],
     lambda: rfptbench.run("nominal", "no-such-controller")),
    (["run", "-s", "nominal", "-c", "pd", "--set", "no_such_key=1"],
     lambda: rfptbench.run("nominal", "pd", set={"no_such_key": 1})),
    (["run", "-s", "nominal", "-c", "pd", "--set", "gains.pd.lambda=-1"],
     lambda: rfptbench.run("nominal", "pd", gains={"lambda": -1})),
    (["run", "-s", "nominal", "-c", "pd", "--set", "gains.pd.no_such_gain=1"],
     lambda: rfptbench.run("nominal", "pd", gains={"no_such_gain": 1})),
    (["run", "-s", "nominal", "-c", "pd", "--duration", "30"],
     lambda: rfptbench.run("nominal", "pd", duration=30)),
    (["compare", "-s", "nominal,nominal", "-c", "pd"],
     lambda: rfptbench.compare(["nominal", "nominal"], ["pd"])),
    (["sweep", "noise-qd-quick", "--db", "/proc/no/such/dir/s.sqlite"],
     lambda: rfptbench.sweep("noise-qd-quick", db="/proc/no/such/dir/s.sqlite")),
    (["sweep", "noise-qd-quick", "--shard", "3/2"],
     lambda: rfptbench.sweep("noise-qd-quick", shard="3/2")),
])
def test_bad_input_is_value_error_with_the_cli_message(cli, tmp_path, cli_args, call):
    status, _, err = cli(*cli_args)
    assert status == 2, err
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value) == cli_error(err)


def test_bad_arguments():
    with pytest.raises(ValueError, match="duration"):
        rfptbench.run("nominal", "pd", duration=-1)
    with pytest.raises(ValueError, match="seed"):
        rfptbench.run("nominal", "pd", seed=-3)
    with pytest.raises(ValueError, match="jobs"):
        rfptbench.compare("nominal", ["pd"], jobs=0)
    with pytest.raises(ValueError, match="listed twice"):
        rfptbench.compare("nominal", ["pd", "pd"])
    with pytest.raises(ValueError, match="no such sweep store"):
        rfptbench.runs("/nonexistent/store.sqlite")
    with pytest.raises(ValueError):
        rfptbench.runs(os.path.abspath(__file__))  # not a store


def test_arguments_of_the_wrong_type_or_size():
    # Each a ValueError naming the argument, not an AttributeError from inside
    # the module or pybind11's "incompatible function arguments".
    for call, says in [
            (lambda: rfptbench.run("nominal", "pd", set="gains.lambda=3"), "set: expected a dict"),
            (lambda: rfptbench.run("nominal", "pd", set=[("gains.lambda", 3)]), "set: expected"),
            (lambda: rfptbench.run("nominal", "pd", gains=[1, 2]), "gains of pd: expected a dict"),
            (lambda: rfptbench.compare("nominal", ["pd"], gains={"pd": 3}),
             "gains of pd: expected a dict"),
            (lambda: rfptbench.compare("nominal", ["pd"], gains=[1, 2]),
             "gains: expected a tuned-gains file"),
            (lambda: rfptbench.run("nominal", "pd", seed=2**64), "seed: expected an integer"),
            (lambda: rfptbench.run("nominal", "pd", replicate=2**63), "replicate: expected"),
            (lambda: rfptbench.compare("nominal", ["pd"], max_cycles=2**63), "max_cycles"),
            (lambda: rfptbench.sweep("noise-qd-quick", shard=(1,)), "shard: expected"),
            (lambda: rfptbench.sweep("noise-qd-quick", shard=(0, 2**64)), "shard: expected")]:
        with pytest.raises(ValueError, match=says):
            call()
    # the largest seed the library holds is a seed
    r = rfptbench.run("nominal", "pd", duration=0.001, seed=2**63 - 1, trace=False)
    assert r.summary["seed"] == 2**63 - 1


def test_python_controller_gain_declarations_are_checked():
    # A gain field of the wrong type is a ValueError naming controller, gain
    # and field (it was pybind11's RuntimeError "Unable to cast"), and a gain's
    # name is letters, digits, '-' and '_': "gains.<controller>.<gain>" must
    # reach it (a dotted name could not be set at all).
    class Declared(rfptbench.Controller):
        def reset(self, plant, gains):
            self.gains_seen = dict(gains)

        def compute(self, obs, out):
            out.force[:] = 0

    for k, (gain, says) in enumerate([
            ({"name": "k", "default_value": "1"}, 'gain "k": default_value must be a number, not str'),
            ({"name": "k", "default_value": None}, "default_value must be a number, not NoneType"),
            ({"name": "k", "default_value": 1, "max": "2"}, "max must be a number"),
            ({"name": "k", "default_value": 1, "tunable": "no"}, "tunable must be True or False"),
            ({"name": "k", "default_value": 1, "unit": 3}, "unit must be a str, not int"),
            ({"name": 5, "default_value": 1}, "a gain's name must be a str, not int"),
            ({"name": "k.p", "default_value": 1}, 'gain "k.p": its name must be letters'),
            ({"name": "k p", "default_value": 1}, "letters, digits"),
            ({"name": "", "default_value": 1}, "letters, digits")]):
        Declared.name = f"py-declared-{k}"
        Declared.gains = [gain]
        with pytest.raises(ValueError, match=says):
            rfptbench.run("nominal", Declared(), duration=0.01)
    for gains in (5, {"name": "k", "default_value": 1}, "k"):
        Declared.name = "py-declared-not-a-list"
        Declared.gains = gains
        with pytest.raises(ValueError, match="gains must be a list of dicts"):
            rfptbench.run("nominal", Declared(), duration=0.01)
    # NumPy's numbers and bools are numbers and flags
    Declared.name = "py-declared-numpy"
    Declared.gains = [{"name": "k", "default_value": np.float64(2), "min": np.int64(0),
                       "min_exclusive": np.bool_(True)}]
    c = Declared()
    rfptbench.run("nominal", c, duration=0.01, gains={"k": 3})
    assert c.gains_seen == {"k": 3.0}


def test_python_controller_definitions_are_checked():
    class Bad(PythonPD):
        name = "pd"  # a built-in's

    with pytest.raises(ValueError, match="built-in"):
        rfptbench.run("nominal", Bad(), duration=0.01)
    Bad.name = "has space"
    with pytest.raises(ValueError, match="letters, digits"):
        rfptbench.run("nominal", Bad(), duration=0.01)
    Bad.name = "py-bad-gain"
    Bad.gains = [{"name": "k", "default_value": -1, "min": 0}]
    with pytest.raises(ValueError, match='gain "k"'):
        rfptbench.run("nominal", Bad(), duration=0.01)
    Bad.name = "py-bad-field"
    Bad.gains = [{"name": "k", "default_value": 1, "maximum": 3}]
    with pytest.raises(ValueError, match='unknown gain field "maximum"'):
        rfptbench.run("nominal", Bad(), duration=0.01)
    with pytest.raises(ValueError, match="rfptbench.Controller"):
        rfptbench.run("nominal", object())


def test_a_python_exception_names_controller_and_cycle():
    class Raising(PythonPD):
        name = "py-raising"

        def compute(self, obs, out):
            if obs.cycle == 123:
                1 / 0
            super().compute(obs, out)

    with pytest.raises(rfptbench.ControllerError) as info:
        rfptbench.run("nominal", Raising(), duration=0.1)
    e = info.value
    assert isinstance(e, ValueError)
    assert str(e) == ('controller "py-raising" failed at cycle 123 (t = 0.0123 s): '
                      "ZeroDivisionError: division by zero")
    assert isinstance(e.__cause__, ZeroDivisionError)
    # in compare too, on a worker thread
    with pytest.raises(rfptbench.ControllerError, match="cycle 123"):
        rfptbench.compare(["nominal", "disturbed"], [Raising()], jobs=2, duration=0.1)


def test_exceptions_in_reset_and_advance():
    class ResetRaises(PythonPD):
        name = "py-reset-raises"

        def reset(self, plant, gains):
            raise RuntimeError("no plant for me")

    with pytest.raises(rfptbench.ControllerError) as info:
        rfptbench.run("nominal", ResetRaises(), duration=0.01)
    assert 'controller "py-reset-raises" raised in reset(): RuntimeError: no plant for me' \
        == str(info.value)
    assert isinstance(info.value.__cause__, RuntimeError)

    class AdvanceRaises(PythonPD):
        name = "py-advance-raises"

        def advance(self):
            raise KeyError("k")

    with pytest.raises(rfptbench.ControllerError, match=r"advance\(\) at cycle 0: KeyError"):
        rfptbench.run("nominal", AdvanceRaises(), duration=0.01)


def test_nan_force_is_a_divergence_with_t():
    class GoesNaN(PythonPD):
        name = "py-nan"

        def compute(self, obs, out):
            super().compute(obs, out)
            if obs.cycle >= 250:
                out.force[0] = np.nan

    with pytest.raises(rfptbench.Diverged) as info:
        rfptbench.run("nominal", GoesNaN(), duration=0.1)
    assert info.value.t == pytest.approx(250 * 1e-4, abs=1e-12)
    assert info.value.result.summary["cycles_run"] == 250
    # compare keeps it as a result
    [r] = rfptbench.compare("nominal", [GoesNaN()], duration=0.1)
    assert r.diverged_at == pytest.approx(0.025, abs=1e-12)


class Interrupting(PythonPD):
    """Interrupts itself at cycle `at` by `how`; remembers the last cycle computed."""
    name = "py-interrupting"

    def __init__(self, at, how):
        self.at, self.how, self.last = at, how, None

    def compute(self, obs, out):
        self.last = obs.cycle
        if obs.cycle == self.at:
            self.how()
        super().compute(obs, out)


@pytest.mark.parametrize("how", [lambda: signal.raise_signal(signal.SIGINT),
                                 _thread.interrupt_main])
def test_keyboard_interrupt_stops_a_run_within_0_1_s_of_simulated_work(how):
    c = Interrupting(1000, how)
    with pytest.raises(KeyboardInterrupt):
        rfptbench.run("disturbed", c, trace=False)  # 20 s: 200 000 cycles
    assert 1000 <= c.last <= 1000 + 1000  # 0.1 s at h = 1e-4 s
    # Python's own handler is back, and the next run is not interrupted.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    rfptbench.run("nominal", "pd", duration=0.01)


def test_keyboard_interrupt_stops_a_builtin_run_and_a_sweep(tmp_path):
    # A signal from another thread while the C++ loop runs without the GIL.
    def interrupt_soon():
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()

    interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        rfptbench.run("disturbed", "rfpt-maidcr", set={"duration": 2000}, trace=False)
    file = tmp_path / "long.toml"
    file.write_text('description = "long"\nscenario = "disturbed"\n'
                    'controllers = ["rfpt-maidcr"]\nreplicates = 100\nseed = 0\n'
                    'duration = 2.0\n[[axis]]\nkey = "gains.lambda"\nvalues = [10]\n')
    db = tmp_path / "s.sqlite"

    def interrupt_once_the_store_exists():  # made inside the call, before any run
        while not db.exists():
            time.sleep(0.005)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt_once_the_store_exists).start()
    with pytest.raises(KeyboardInterrupt):
        rfptbench.sweep(file, db=db, jobs=1)
    kept = rfptbench.runs(db)
    assert len(kept) < 100 and set(kept["status"]) <= {"finished"}
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_trace_beyond_the_memory_at_hand_is_refused_before_the_run():
    # The trace arrays are made whole before a run; a trace larger than the
    # memory available was allocated column by column (each within what the
    # kernel lends) and the run then died of the out-of-memory killer. Here
    # twice the physical memory, which is refused before any array is made.
    ram = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    cycles = 2 * ram // 8
    with pytest.raises(MemoryError, match=r"the trace of this run would take .* GB of "
                       r"memory, more than .* available; pass trace=False"):
        rfptbench.run("nominal", "pd", set={"duration": cycles * 1e-4, "trace_every": 1},
                      max_cycles=10 * cycles)
    with pytest.raises(MemoryError, match="the traces of these runs"):
        rfptbench.compare("nominal", ["pd", "ct"], max_cycles=10 * cycles,
                          set={"duration": cycles * 1e-4 / 2, "trace_every": 1})
