#!/usr/bin/python3
"""Run tools/figures.py on a results folder and check what it wrote.

  /usr/bin/python3 tests/page/test_figures.py RESULTS_DIR

  /usr/bin/python3 tests/page/test_figures.py RESULTS_DIR --chain CHAIN_DIR --arm ARM_DIR

Checks: figures.py exits 0; RESULTS_DIR/figures/ holds fig01..fig11 and overview as PNG and
SVG plus captions.json listing each with a caption naming controller and scenario; every PNG
has the PNG signature and a valid IHDR (width, height > 0, CRC), reads back with matplotlib
and is not blank (pixel variance, and some pixels far from the background); every SVG parses
as XML with an <svg> root and draws paths; the Θ figures have one panel per parameter of the
folder's plant (as many as `$RFPTBENCH describe --json` lists for it).  Also checks that figures.py fails cleanly (exit
2, one line naming the file) when a needed trace is missing.  Exits 1 on any failure.
"""
import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES_PY = os.path.join(HERE, "..", "..", "tools", "figures.py")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import rfpt_describe  # noqa: E402  (the plants' Θ sizes: $RFPTBENCH describe --json)
STEMS = [f"fig{i:02d}" for i in range(1, 12)] + ["overview"]
errors = []


def check(ok, msg):
    if not ok:
        errors.append(msg)
    return ok


def check_png(path):
    with open(path, "rb") as f:
        head = f.read(33)
    if not check(head[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: no PNG signature"):
        return
    length, kind = struct.unpack(">I4s", head[8:16])
    if not check(kind == b"IHDR" and length == 13, f"{path}: first chunk is not IHDR"):
        return
    width, height = struct.unpack(">II", head[16:24])
    crc = struct.unpack(">I", head[29:33])[0]
    check(width > 0 and height > 0, f"{path}: IHDR size {width}×{height}")
    check(zlib.crc32(head[12:29]) == crc, f"{path}: IHDR CRC mismatch")
    try:
        img = matplotlib.image.imread(path)[..., :3]  # floats in [0, 1]
    except Exception as e:
        check(False, f"{path}: matplotlib cannot read it back: {e}")
        return
    check(img.shape[:2] == (height, width), f"{path}: decoded {img.shape}, IHDR {width}×{height}")
    background = np.median(img.reshape(-1, 3), axis=0)
    inked = np.mean(np.abs(img - background).max(axis=2) > 0.25)
    check(img.var() > 1e-4 and inked > 0.005,
          f"{path}: looks blank (variance {img.var():.2g}, {inked:.2%} of pixels drawn)")


def check_svg(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        check(False, f"{path}: not well-formed XML: {e}")
        return
    check(root.tag in ("svg", "{http://www.w3.org/2000/svg}svg"), f"{path}: root is <{root.tag}>")
    paths = sum(1 for el in root.iter() if el.tag.endswith("}path") or el.tag == "path")
    check(paths > 10, f"{path}: only {paths} <path> elements")


def check_missing_trace_error(results):
    """figures.py on a copy (symlinks) of RESULTS_DIR without one trace: exit 2, one line."""
    gone = os.path.join("runs", "nominal", "rfpt-maidcr", "trace.csv")
    with tempfile.TemporaryDirectory(prefix="rfptbench-figtest-") as tmp:
        os.symlink(os.path.abspath(os.path.join(results, "summary.json")),
                   os.path.join(tmp, "summary.json"))
        for dirpath, _, files in os.walk(os.path.join(results, "runs")):
            rel = os.path.relpath(dirpath, results)
            os.makedirs(os.path.join(tmp, rel), exist_ok=True)
            for name in files:
                if os.path.join(rel, name) != gone:
                    os.symlink(os.path.abspath(os.path.join(dirpath, name)),
                               os.path.join(tmp, rel, name))
        r = subprocess.run([sys.executable, FIGURES_PY, tmp], capture_output=True, text=True,
                           timeout=120)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2 and len(lines) == 1 and gone in lines[0],
              f"figures.py without {gone}: exit {r.returncode}, stderr {r.stderr.strip()!r}"
              " (expected exit 2 and one line naming the file)")


def count_axes(svg_path):
    """Panels drawn in a matplotlib SVG (each axes is a <g id="axes_N">)."""
    root = ET.parse(svg_path).getroot()
    return sum(1 for el in root.iter() if el.get("id", "").startswith("axes_"))


def check_folder(results, desc):
    """figures.py on one results folder of one plant: every figure as PNG and SVG, captions
    naming controller, scenario and plant, one Θ panel per parameter (describe --json's)."""
    with open(os.path.join(results, "summary.json")) as f:
        plant = json.load(f)["plants"][0]["name"]
    params = len(rfpt_describe.plant(desc, plant)["parameters"])
    start = time.monotonic()
    r = subprocess.run([sys.executable, FIGURES_PY, results], capture_output=True, text=True,
                       timeout=300)
    seconds = time.monotonic() - start
    if not check(r.returncode == 0, f"figures.py {results} exited {r.returncode}: "
                 f"{r.stderr.strip()}"):
        return
    print(f"test_figures: figures.py on {plant} took {seconds:.1f} s")
    out = os.path.join(results, "figures")
    stems = STEMS + (["robustness"] if os.path.exists(
        os.path.join(results, "robustness", "summary.json")) else [])
    for stem in stems:
        for ext, checker in (("png", check_png), ("svg", check_svg)):
            path = os.path.join(out, f"{stem}.{ext}")
            if check(os.path.isfile(path), f"{path}: missing"):
                checker(path)
    try:
        with open(os.path.join(out, "captions.json")) as f:
            figs = {fig["file"]: fig for fig in json.load(f)["figures"]}
        for stem in stems:
            fig = figs.get(stem)
            if check(fig is not None, f"captions.json lacks {stem}") and stem not in (
                    "overview", "robustness"):
                check(fig["controller"] in fig["caption"] and fig["scenario"] in fig["caption"]
                      and plant in fig["caption"],
                      f"captions.json {stem}: caption does not name controller, scenario "
                      f"and {plant}")
    except (OSError, ValueError, KeyError, TypeError) as e:
        check(False, f"{out}/captions.json unreadable: {e}")
    for stem in ("fig02", "fig05", "fig08", "fig11"):
        path = os.path.join(out, f"{stem}.svg")
        if os.path.isfile(path):
            n = count_axes(path)
            check(n == params, f"{path}: {n} parameter panels, expected {params} ({plant})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir", metavar="RESULTS_DIR",
                    help="written by rfptbench compare on the default scenarios")
    ap.add_argument("--chain", metavar="CHAIN_DIR",
                    help="also check a compare folder of chain3-nominal,chain3-disturbed")
    ap.add_argument("--arm", metavar="ARM_DIR",
                    help="also check a compare folder of arm-nominal,arm-disturbed")
    args = ap.parse_args()
    desc = rfpt_describe.load()
    check_folder(args.results_dir, desc)
    check_missing_trace_error(args.results_dir)
    if args.chain:
        check_folder(args.chain, desc)
    if args.arm:
        check_folder(args.arm, desc)

    for e in errors:
        print(f"test_figures: FAIL: {e}", file=sys.stderr)
    if errors:
        return 1
    print(f"test_figures: OK, {len(STEMS)} figures × PNG + SVG per folder")
    return 0


if __name__ == "__main__":
    sys.exit(main())
