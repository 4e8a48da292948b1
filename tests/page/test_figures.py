#!/usr/bin/python3
"""Run tools/figures.py on a results folder and check what it wrote.

  /usr/bin/python3 tests/page/test_figures.py RESULTS_DIR

  /usr/bin/python3 tests/page/test_figures.py RESULTS_DIR --chain CHAIN_DIR --arm ARM_DIR
      --rigid PREFIX


Checks: figures.py exits 0; RESULTS_DIR/figures/ holds fig01..fig11 and overview as PNG and
SVG plus captions.json listing each with a caption naming controller and scenario; every PNG
has the PNG signature and a valid IHDR (width, height > 0, CRC), reads back with matplotlib
and is not blank (pixel variance, and some pixels far from the background); every SVG parses
as XML with an <svg> root and draws paths; the Θ figures have one panel per parameter of the
folder's plant (as many as `$RFPTBENCH describe --json` lists for it; for a generic model,
which describe cannot know, as many as summary.json lists).  Also checks that figures.py
fails cleanly (exit 2, one line naming the file) when a needed trace is missing, and draws
them all from a summary.json written before it had trace_column_groups.  With
--rigid PREFIX (tests/page/make_results.sh's generic-model folders, method §13): PREFIX-rigid
(one model: the unprefixed fig01..fig11), PREFIX-rigid-pair (arm6 and spatial_arm3, both of
type "rigid", nominal only: arm6-fig01..05 and spatial_arm3-fig01..05), PREFIX-rigid-stem/
results (two copies a/arm.xml, b/arm.xml under one stem, maidcr only: a-arm-fig04, 05 and
b-arm-fig04, 05) and PREFIX-rigid-overview (no paper controller: the overview only, exit 0),
each folder's figures/ holding exactly the expected files, and make_page.py on the pair
naming both models.  Exits 1 on any failure.
"""
import argparse
import json
import os
import shutil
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
PAPER = [f"fig{i:02d}" for i in range(1, 12)]
STEMS = PAPER + ["overview"]
MAKE_PAGE_PY = os.path.join(HERE, "..", "..", "tools", "make_page.py")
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


def check_old_summary(results):
    """figures.py on a copy (symlinked traces) of RESULTS_DIR whose summary.json lacks the
    plants' trace_column_groups, as rfptbench wrote it before them: the columns come from
    describe --json, every figure is drawn."""
    with open(os.path.join(results, "summary.json")) as f:
        doc = json.load(f)
    for p in doc["plants"]:
        del p["trace_column_groups"]
    with tempfile.TemporaryDirectory(prefix="rfptbench-figtest-") as tmp:
        with open(os.path.join(tmp, "summary.json"), "w") as f:
            json.dump(doc, f)
        os.symlink(os.path.abspath(os.path.join(results, "runs")), os.path.join(tmp, "runs"))
        r = subprocess.run([sys.executable, FIGURES_PY, tmp], capture_output=True, text=True,
                           timeout=300)
        drawn = sorted(os.listdir(os.path.join(tmp, "figures"))) if r.returncode == 0 else []
        check(r.returncode == 0 and drawn == sorted(
            ["captions.json"] + [f"{s}.{e}" for s in STEMS for e in ("png", "svg")]),
              f"figures.py on a summary.json without trace_column_groups: exit "
              f"{r.returncode}, {r.stderr.strip()!r}, wrote {drawn}")


def count_axes(svg_path):
    """Panels drawn in a matplotlib SVG (each axes is a <g id="axes_N">)."""
    root = ET.parse(svg_path).getroot()
    return sum(1 for el in root.iter() if el.get("id", "").startswith("axes_"))


def model_stem(plant):
    return os.path.splitext(os.path.basename(plant["model"]))[0]


def check_folder(results, desc, figures=None):
    """figures.py on one results folder: every figure as PNG and SVG (and nothing else in
    figures/), captions naming controller, scenario and plant, one Θ panel per parameter.
    figures: {stem prefix: (model file, [paper stems])}; default: the folder's one plant,
    unprefixed, fig01..fig11."""
    with open(os.path.join(results, "summary.json")) as f:
        plants = json.load(f)["plants"]
    if figures is None:
        figures = {"": (plants[0]["model"], PAPER)}
    by_model = {p["model"]: p for p in plants}
    out = os.path.join(results, "figures")
    shutil.rmtree(out, ignore_errors=True)  # only what this run writes
    start = time.monotonic()
    r = subprocess.run([sys.executable, FIGURES_PY, results], capture_output=True, text=True,
                       timeout=300)
    seconds = time.monotonic() - start
    if not check(r.returncode == 0, f"figures.py {results} exited {r.returncode}: "
                 f"{r.stderr.strip()}"):
        return
    print(f"test_figures: figures.py on {results} took {seconds:.1f} s")
    paper = {prefix + stem: by_model[model] for prefix, (model, stems) in figures.items()
             for stem in stems}
    stems = list(paper) + ["overview"] + (["robustness"] if os.path.exists(
        os.path.join(results, "robustness", "summary.json")) else [])
    written = sorted(f for f in os.listdir(out) if f != "captions.json")
    check(written == sorted(f"{s}.{ext}" for s in stems for ext in ("png", "svg")),
          f"{out}: holds {written}, expected {sorted(stems)} as PNG and SVG")
    for stem in stems:
        for ext, checker in (("png", check_png), ("svg", check_svg)):
            path = os.path.join(out, f"{stem}.{ext}")
            if check(os.path.isfile(path), f"{path}: missing"):
                checker(path)
    try:
        with open(os.path.join(out, "captions.json")) as f:
            figs = {fig["file"]: fig for fig in json.load(f)["figures"]}
        check(sorted(figs) == sorted(stems),
              f"captions.json lists {sorted(figs)}, expected {sorted(stems)}")
        for stem in stems:
            fig = figs.get(stem)
            if check(fig is not None, f"captions.json lacks {stem}") and stem in paper:
                plant = paper[stem]
                names = [plant["name"]] + ([model_stem(plant)] if plant["name"] == "rigid"
                                           else [])
                check(fig["controller"] in fig["caption"] and fig["scenario"] in fig["caption"]
                      and all(n in fig["caption"] for n in names),
                      f"captions.json {stem}: caption does not name controller, scenario "
                      f"and {', '.join(names)}: {fig['caption']!r}")
    except (OSError, ValueError, KeyError, TypeError) as e:
        check(False, f"{out}/captions.json unreadable: {e}")
    for stem, plant in paper.items():
        if stem[-5:] not in ("fig02", "fig05", "fig08", "fig11"):
            continue
        # describe knows the fixed plant types; a generic model's Θ only its summary.json
        params = len((plant if plant["name"] == "rigid"
                      else rfpt_describe.plant(desc, plant["name"]))["parameters"])
        path = os.path.join(out, f"{stem}.svg")
        if os.path.isfile(path):
            n = count_axes(path)
            check(n == params, f"{path}: {n} parameter panels, expected {params} "
                  f"({plant['name']}, {model_stem(plant)})")


def check_rigid(prefix, desc):
    """The generic-model folders of make_results.sh (see the module's docstring)."""
    check_folder(f"{prefix}-rigid", desc)
    pair = f"{prefix}-rigid-pair"
    with open(os.path.join(pair, "summary.json")) as f:
        models = {model_stem(p): p["model"] for p in json.load(f)["plants"]}
    if check(sorted(models) == ["arm6", "spatial_arm3"], f"{pair}: plants {sorted(models)}"):
        check_folder(pair, desc, {f"{m}-": (models[m], PAPER[:5]) for m in models})
        r = subprocess.run([sys.executable, MAKE_PAGE_PY, pair], capture_output=True,
                           text=True, timeout=120)
        if check(r.returncode == 0, f"make_page.py {pair} exited {r.returncode}: "
                 f"{r.stderr.strip()}"):
            with open(os.path.join(pair, "index.html"), encoding="utf-8") as f:
                page = f.read()
            check("rigid: arm6" in page and "rigid: spatial_arm3" in page,
                  f"{pair}/index.html does not name the models arm6 and spatial_arm3")
    same = os.path.join(f"{prefix}-rigid-stem", "results")
    with open(os.path.join(same, "summary.json")) as f:
        models = {os.path.basename(os.path.dirname(p["model"])): p["model"]
                  for p in json.load(f)["plants"]}
    if check(sorted(models) == ["a", "b"], f"{same}: plants {sorted(models.values())}"):
        check_folder(same, desc, {f"{d}-arm-": (models[d], ["fig04", "fig05"]) for d in models})
    overview = f"{prefix}-rigid-overview"
    check_folder(overview, desc, {})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results_dir", metavar="RESULTS_DIR",
                    help="written by rfptbench compare on the default scenarios")
    ap.add_argument("--chain", metavar="CHAIN_DIR",
                    help="also check a compare folder of chain3-nominal,chain3-disturbed")
    ap.add_argument("--arm", metavar="ARM_DIR",
                    help="also check a compare folder of arm-nominal,arm-disturbed")
    ap.add_argument("--rigid", metavar="PREFIX",
                    help="also check make_results.sh's generic-model folders PREFIX-rigid*")
    args = ap.parse_args()
    desc = rfpt_describe.load()
    check_folder(args.results_dir, desc)
    check_missing_trace_error(args.results_dir)
    check_old_summary(args.results_dir)
    if args.chain:
        check_folder(args.chain, desc)
    if args.arm:
        check_folder(args.arm, desc)
    if args.rigid:
        check_rigid(args.rigid, desc)

    for e in errors:
        print(f"test_figures: FAIL: {e}", file=sys.stderr)
    if errors:
        return 1
    print("test_figures: OK, every folder's figures as PNG + SVG")
    return 0


if __name__ == "__main__":
    sys.exit(main())
