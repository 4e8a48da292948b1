#!/usr/bin/python3
"""The plug-in SDK as an outsider uses it (method §12).

`cmake --install BUILD --prefix P` into a temporary folder; then a copy of
examples/controllers/sliding_mode/ is configured and built against P alone
(CMAKE_PREFIX_PATH=P, the package registries off, -Werror), and the installed
P/bin/rfptbench runs the plug-in it made: `list` through RFPTBENCH_PLUGINS,
`describe --json`, `compare` with --plugin before the subcommand, a small sweep
whose file names the plug-in in `plugins = [...]` (relative to the file) and
its report, and a short `tune` with --plugin after the subcommand. As root with
unshare, every step runs with the source tree and the build tree hidden behind
an empty mount, so nothing can come from them; in any case the example's compile
commands must take the headers from P/include and from nowhere in the tree.

Usage: tests/install/test_sdk_install.py BUILD_DIR SOURCE_DIR
Exits 0 on success, 1 naming the first failure.
"""
import filecmp
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

PLUGIN_NAME = "sliding-mode"
PLUGIN_GAINS = {"lambda", "sm_k", "sm_phi"}


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


class Runner:
    """Runs commands with the given trees hidden (as root with unshare) or plainly."""

    def __init__(self, hide, empty):
        # A tree inside another is hidden with it.
        hide = [d for d in hide if os.path.isdir(d)]
        self.hide = [d for d in hide
                     if not any(d != o and d.startswith(o + os.sep) for o in hide)]
        self.empty = empty
        self.hidden = False
        if self.hide and os.geteuid() == 0 and shutil.which("unshare"):
            probe = subprocess.run(["unshare", "--mount", "true"], capture_output=True)
            self.hidden = probe.returncode == 0

    def __call__(self, cmd, log, cwd=None, env=None):
        full = [str(c) for c in cmd]
        if self.hidden:
            binds = " && ".join(f'mount --bind "$0" "{d}"' for d in self.hide)
            full = ["unshare", "--mount", "sh", "-c", f'{binds} && exec "$@"',
                    self.empty] + full
        with open(log, "w") as out:
            proc = subprocess.run(full, cwd=cwd, env=env, stdout=out,
                                  stderr=subprocess.STDOUT)
        if proc.returncode != 0:
            with open(log) as f:
                tail = f.read().strip().splitlines()[-5:]
            raise Failure(f"{' '.join(str(c) for c in cmd)} exited {proc.returncode}:\n  "
                          + "\n  ".join(tail))
        with open(log) as f:
            return f.read()


def load_json(path):
    check(os.path.isfile(path), f"{path} was not written")
    with open(path) as f:
        return json.load(f)


def install_and_build(build, source, work, run):
    prefix = os.path.join(work, "prefix")
    subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True,
                   stdout=subprocess.DEVNULL)
    for name in ("plugin.h", "plugin.hpp"):
        installed = os.path.join(prefix, "include", "rfptbench", name)
        check(os.path.isfile(installed), f"{installed} was not installed")
        check(filecmp.cmp(installed, os.path.join(source, "include", "rfptbench", name),
                          shallow=False), f"{installed} differs from the source's")
    package = os.path.join(prefix, "share", "cmake", "rfptbench")
    for name in ("rfptbenchConfig.cmake", "rfptbenchConfigVersion.cmake",
                 "rfptbenchTargets.cmake"):
        check(os.path.isfile(os.path.join(package, name)), f"{package}/{name} missing")

    example = os.path.join(work, "sliding_mode")
    shutil.copytree(os.path.join(source, "examples", "controllers", "sliding_mode"),
                    example, ignore=shutil.ignore_patterns("build"))
    out = os.path.join(example, "build")
    run(["cmake", "-S", example, "-B", out, "-DCMAKE_BUILD_TYPE=Release",
         f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
         "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF",
         "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON", "-DCMAKE_CXX_FLAGS=-Werror"],
        os.path.join(work, "configure.log"))
    with open(os.path.join(out, "CMakeCache.txt")) as f:
        found = [line.strip().split("=", 1)[1] for line in f
                 if line.startswith("rfptbench_DIR:")]
    check(found and os.path.realpath(found[0]) == os.path.realpath(package),
          f"find_package(rfptbench) found {found}, not {package}")
    run(["cmake", "--build", out, "-j2"], os.path.join(work, "build.log"))

    # The headers came from the prefix, never from the tree.
    commands = " ".join(c["command"] for c in load_json(
        os.path.join(out, "compile_commands.json")))
    check(os.path.join(prefix, "include") in commands,
          f"the example was not compiled with {prefix}/include: {commands}")
    for tree in {source, build, os.path.realpath(source), os.path.realpath(build)}:
        check(tree not in commands, f"the example's compile command names {tree}: {commands}")

    plugin = os.path.join(out, "libsliding_mode.so")
    check(os.path.isfile(plugin), f"{plugin} was not built")
    if shutil.which("nm"):
        symbols = subprocess.run(["nm", "-D", "--defined-only", plugin], check=True,
                                 capture_output=True, text=True).stdout
        check("rfpt_plugin_controllers" in symbols,
              f"{plugin} does not export rfpt_plugin_controllers")
    return prefix, plugin


def run_plugin(prefix, plugin, work, run):
    bin_ = os.path.join(prefix, "bin", "rfptbench")
    env = {k: v for k, v in os.environ.items()
           if k not in ("RFPTBENCH_DATA_DIR", "RFPTBENCH_PLUGINS")}

    # describe --json gives its gains; RFPTBENCH_PLUGINS alone puts it in list.
    described = run([bin_, "--plugin", plugin, "describe", "--json"],
                    os.path.join(work, "describe.json"), cwd=work, env=env)
    check(PLUGIN_NAME in described and all(g in described for g in PLUGIN_GAINS),
          f"describe --json lacks {PLUGIN_NAME} or one of its gains {sorted(PLUGIN_GAINS)}")
    listed = run([bin_, "list"], os.path.join(work, "list.log"), cwd=work,
                 env=dict(env, RFPTBENCH_PLUGINS=plugin))
    check(PLUGIN_NAME in listed, f"`list` with RFPTBENCH_PLUGINS lacks {PLUGIN_NAME}")

    # compare, --plugin before the subcommand.
    cmp = os.path.join(work, "cmp")
    run([bin_, "--plugin", plugin, "compare", "-c", f"{PLUGIN_NAME},ct", "-s", "nominal",
         "--duration", "1", "--jobs", "2", "--out", cmp],
        os.path.join(work, "compare.log"), cwd=work, env=env)
    runs = {r["controller"]: r for r in load_json(os.path.join(cmp, "summary.json"))["runs"]}
    check(set(runs) == {PLUGIN_NAME, "ct"}, f"compare ran {sorted(runs)}")
    mine = runs[PLUGIN_NAME]
    check(mine["diverged_at"] is None, f"{PLUGIN_NAME} diverged at {mine['diverged_at']}")
    check(mine["cycles_run"] == mine["cycles"] == 10000,
          f"{PLUGIN_NAME} ran {mine['cycles_run']} of {mine['cycles']} cycles, not 10000")
    for metric in ("rms_e", "max_e", "rms_F", "effort", "tv_F", "iae"):
        check(finite(mine[metric]), f"{PLUGIN_NAME}'s {metric} is {mine[metric]}")
    # It leaves theta_hat NaN (nothing learned): the metric on Θ̂ is null.
    check(mine["theta_err"] is None, f"{PLUGIN_NAME}'s theta_err is {mine['theta_err']}")
    check(os.path.isfile(os.path.join(cmp, "runs", "nominal", PLUGIN_NAME, "trace.csv")),
          f"no trace for {PLUGIN_NAME}")
    # Sliding mode on the wrong model still tracks better than computed torque on it.
    check(mine["rms_e"] < runs["ct"]["rms_e"],
          f"{PLUGIN_NAME}'s rms_e {mine['rms_e']} is not below ct's {runs['ct']['rms_e']}")

    # A sweep whose file names the plug-in, relative to the file; run from elsewhere.
    sweep_dir = os.path.join(work, "sweep")
    os.makedirs(sweep_dir)
    relative = os.path.relpath(plugin, sweep_dir)
    with open(os.path.join(sweep_dir, "sdk.toml"), "w") as f:
        f.write(f'description = "the plug-in SDK test: {PLUGIN_NAME} and ct, 2 replicates"\n'
                f'plugins = ["{relative}"]\n'
                'scenario = "nominal"\n'
                f'controllers = ["{PLUGIN_NAME}", "ct"]\n'
                'replicates = 2\n'
                'duration = 0.5\n')
    db = os.path.join(sweep_dir, "sdk.sqlite")
    run([bin_, "sweep", os.path.join(sweep_dir, "sdk.toml"), "--jobs", "2", "--db", db],
        os.path.join(work, "sweep.log"), cwd=work, env=env)
    report_dir = os.path.join(sweep_dir, "report")
    run([bin_, "sweep-report", db, "--out", report_dir, "--baseline", "ct"],
        os.path.join(work, "sweep-report.log"), cwd=work, env=env)
    report = load_json(os.path.join(report_dir, "report.json"))
    check(report["runs_found"] == report["runs_expected"] == 4,
          f"the sweep stored {report['runs_found']} of {report['runs_expected']} runs, not 4")
    groups = [g for g in report["groups"] if g["controller"] == PLUGIN_NAME]
    check(len(groups) == 1 and groups[0]["runs"] == 2 and groups[0]["diverged"] == 0,
          f"the sweep's {PLUGIN_NAME} groups: {groups}")
    for metric in ("rms_e", "max_e", "effort"):
        m = groups[0]["metrics"][metric]
        check(m["n"] == 2 and finite(m["mean"]) and finite(m["median"]),
              f"the sweep's {PLUGIN_NAME} {metric}: {m}")

    # A short tune, --plugin after the subcommand: the plug-in's three gains searched.
    tune = os.path.join(work, "tune")
    run([bin_, "tune", "--plugin", plugin, "-c", PLUGIN_NAME, "-s", "nominal", "--budget",
         "4", "--replicates", "1", "--held-out", "1", "--evaluate", "none", "--duration",
         "0.3", "--jobs", "2", "--out", tune],
        os.path.join(work, "tune.log"), cwd=work, env=env)
    check(os.path.isfile(os.path.join(tune, f"{PLUGIN_NAME}.toml")),
          f"tune wrote no {PLUGIN_NAME}.toml")
    entries = [c for c in load_json(os.path.join(tune, "report.json"))["controllers"]
               if c["controller"] == PLUGIN_NAME]
    check(len(entries) == 1, f"tune's report has {len(entries)} entries of {PLUGIN_NAME}")
    entry = entries[0]
    check({g["name"] for g in entry["gains"]} == PLUGIN_GAINS,
          f"tune searched {[g['name'] for g in entry['gains']]}, not {sorted(PLUGIN_GAINS)}")
    check(all(finite(g["tuned"]) for g in entry["gains"]), f"tuned gains: {entry['gains']}")
    objective = entry["train_objective"]
    check(finite(objective["default"]) and finite(objective["tuned"]) and
          objective["tuned"] <= objective["default"], f"tune's objective: {objective}")
    check(len(entry["best_so_far"]) == 4, f"tune spent {len(entry['best_so_far'])} of 4")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, source = os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="rfptbench-sdk.")
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    run = Runner([source, build], empty)
    try:
        prefix, plugin = install_and_build(build, source, work, run)
        print(f"test_sdk_install: installed, example built against {prefix} only")
        run_plugin(prefix, plugin, work, run)
    except (Failure, subprocess.CalledProcessError) as e:
        print(f"test_sdk_install: FAIL: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"test_sdk_install: PASS (source and build trees hidden: "
          f"{'yes' if run.hidden else 'no'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
