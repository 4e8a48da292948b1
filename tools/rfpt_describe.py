"""`rfptbench describe --json`, for the tools: the one source of controller, gain, metric,
scenario-key and trace-column names, so that no tool retypes them.

A tool adds the options with add_arguments(parser) and reads the description with
load(args): from the file of --describe when given, else by running --rfptbench BIN, else
$RFPTBENCH, else the rfptbench that belongs to these tools (build/bin/ of this source tree,
or bin/ of the installed prefix), else the one on PATH.
"""
import json
import os
import shutil
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))


class DescribeError(Exception):
    pass


def add_arguments(parser):
    parser.add_argument("--describe", metavar="JSON",
                        help="the output of `rfptbench describe --json` (default: run it)")
    parser.add_argument("--rfptbench", metavar="BIN",
                        help="the rfptbench to run for it (default: $RFPTBENCH, this tree's "
                             "build/bin/rfptbench, the installed one, or PATH's)")


def binary(given=None):
    candidates = [given, os.environ.get("RFPTBENCH"),
                  os.path.join(HERE, "..", "build", "bin", "rfptbench"),  # source tree
                  os.path.join(HERE, "..", "..", "..", "bin", "rfptbench"),  # installed
                  shutil.which("rfptbench")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    if given:
        raise DescribeError(f"{given} is not an executable")
    raise DescribeError("no rfptbench found (pass --rfptbench BIN or --describe JSON)")


def load(args=None, describe=None, rfptbench=None):
    """The parsed description, from args (add_arguments) or the keywords."""
    describe = describe or (getattr(args, "describe", None) if args else None)
    rfptbench = rfptbench or (getattr(args, "rfptbench", None) if args else None)
    try:
        if describe:
            with open(describe, encoding="utf-8") as f:
                return json.load(f)
        bin_ = binary(rfptbench)
        r = subprocess.run([bin_, "describe", "--json"], capture_output=True, text=True)
        if r.returncode != 0:
            raise DescribeError(f"{bin_} describe --json exited {r.returncode}: "
                                f"{r.stderr.strip()}")
        return json.loads(r.stdout)
    except (OSError, ValueError) as e:
        raise DescribeError(f"cannot read the description: {e}")


def controllers(desc):
    """The controllers' names in registry order."""
    return [c["name"] for c in desc["controllers"]]


def metrics(desc):
    return list(desc["metrics"])


def plant(desc, name):
    for p in desc["plants"]:
        if p["name"] == name:
            return p
    raise DescribeError(f"describe --json has no plant {name!r} "
                        f"(has {', '.join(p['name'] for p in desc['plants'])})")
